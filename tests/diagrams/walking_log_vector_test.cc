#include "diagrams/walking_log_vector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "diagrams/walking_simulation.h"
#include "systems/controllers/gait_supervisor.h"
#include "systems/estimators/control_state.h"

namespace marlo::diagrams {
namespace {

int Column(const std::string& name) {
  const auto columns = WalkingLogColumns();
  return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin());
}

// The policy columns say which policy chose the step, and are NaN where the
// diagram has no policy status to log.
TEST(WalkingLogVectorTest, LogsWhetherThePolicyClampedOrFellBack) {
  WalkingLogVector row(std::make_shared<const plants::Terrain>(plants::Terrain::Flat()), 0.35);
  auto context = row.CreateDefaultContext();
  row.GetInputPort("control_state").FixValue(context.get(), systems::ControlState{});
  row.GetInputPort("motor_torque").FixValue(context.get(), Eigen::VectorXd::Zero(6));
  row.GetInputPort("command").FixValue(context.get(), systems::OperatorCommand{0.5, false});
  const int clamped = Column("policy_clamped"), fallback = Column("policy_fallback");
  ASSERT_LT(fallback, static_cast<int>(WalkingLogColumns().size()));
  EXPECT_TRUE(std::isnan(row.get_output_port(0).Eval(*context)[clamped]));
  EXPECT_TRUE(std::isnan(row.get_output_port(0).Eval(*context)[fallback]));
  systems::SupervisorStatus status;
  status.policy_clamped = true;
  status.policy_fallback = true;
  row.GetInputPort("supervisor_status").FixValue(context.get(), status);
  EXPECT_EQ(row.get_output_port(0).Eval(*context)[clamped], 1.0);
  EXPECT_EQ(row.get_output_port(0).Eval(*context)[fallback], 1.0);
  status.policy_fallback = false;
  row.GetInputPort("supervisor_status").FixValue(context.get(), status);
  EXPECT_EQ(row.get_output_port(0).Eval(*context)[fallback], 0.0);
}

TEST(WalkingLogVectorTest, LogsTheCommandedHeadingAndTheEstimatedYaw) {
  WalkingLogVector row(std::make_shared<const plants::Terrain>(plants::Terrain::Flat()), 0.35);
  auto context = row.CreateDefaultContext();
  systems::ControlState state;
  state.torso_yaw = -0.2;
  row.GetInputPort("control_state").FixValue(context.get(), state);
  row.GetInputPort("motor_torque").FixValue(context.get(), Eigen::VectorXd::Zero(6));
  systems::OperatorCommand command;
  command.target_heading = 0.4;
  row.GetInputPort("command").FixValue(context.get(), command);
  EXPECT_EQ(row.get_output_port(0).Eval(*context)[Column("heading_cmd")], 0.4);
  EXPECT_EQ(row.get_output_port(0).Eval(*context)[Column("yaw")], -0.2);
}

}  // namespace
}  // namespace marlo::diagrams
