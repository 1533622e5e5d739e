#include "systems/policy/gait_policy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gait/bezier.h"
#include "gait/gait_library.h"
#include "learning/linear_interpolator.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<std::string> Alpha() {
  const auto names = gait::AlphaNames();
  return {names.begin(), names.end()};
}

std::shared_ptr<learning::Regressor> SpeedPolicy() {
  auto li = std::make_shared<learning::LinearInterpolator>("commanded_speed", Alpha());
  Eigen::MatrixXd x(2, 1), y(2, 30);
  x << -1.0, 1.0;
  y.row(0).setConstant(-1.0);
  y.row(1).setConstant(1.0);
  li->Fit(x, y);
  return li;
}

TEST(GaitPolicyTest, RegulatesSpeedThroughTheCommandedSpeedFeature) {
  GaitPolicyConfig config;
  config.speed_regulation_gain = 0.5;
  GaitPolicy policy(SpeedPolicy(), config);
  auto context = policy.CreateDefaultContext();
  ControlState state;
  state.step_index = 3;  // a step has been measured
  state.previous_step_speed = 0.2;
  state.previous_step_speed_known = true;
  policy.GetInputPort("control_state").FixValue(context.get(), state);
  policy.GetInputPort("command").FixValue(context.get(), OperatorCommand{0.6, false});
  // Feature 0.2 + 0.5 (0.6 - 0.2) = 0.4, interpolated linearly.
  EXPECT_NEAR(policy.GetOutputPort("alpha").Eval(*context)[7], 0.4, 1e-12);
  EXPECT_FALSE(policy.GetOutputPort("policy_status").Eval<PolicyStatus>(*context).clamped);
  // Before the first touchdown, unless the estimator was told the speed it
  // starts in, the walk counts as on the commanded gait.
  state.step_index = 0;
  state.previous_step_speed_known = false;
  policy.GetInputPort("control_state").FixValue(context.get(), state);
  EXPECT_NEAR(policy.GetOutputPort("alpha").Eval(*context)[7], 0.6, 1e-12);
}

TEST(GaitPolicyTest, LimitsTheSpeedChangePerStep) {
  GaitPolicyConfig config;
  config.max_speedup = 0.2;
  config.max_slowdown = 0.5;
  GaitPolicy policy(SpeedPolicy(), config);
  auto context = policy.CreateDefaultContext();
  ControlState state;
  state.step_index = 3;
  state.previous_step_speed = 0.6;
  state.previous_step_speed_known = true;
  policy.GetInputPort("control_state").FixValue(context.get(), state);
  const auto feature_for = [&](double target) {
    policy.GetInputPort("command").FixValue(context.get(), OperatorCommand{target, false});
    return policy.GetOutputPort("alpha").Eval(*context)[7];  // linear in the feature
  };
  EXPECT_NEAR(feature_for(1.0), 0.8, 1e-12);                    // speeding up: 0.6 + 0.2
  EXPECT_NEAR(feature_for(-0.9), 0.1, 1e-12);                   // slowing down: 0.6 - 0.5
  EXPECT_NEAR(feature_for(0.3), 0.3, 1e-12);                    // within the limit: followed
  EXPECT_NEAR(policy.RegulatedSpeed(-0.1, -1.0), -0.3, 1e-12);  // speeding up backwards
  EXPECT_NEAR(policy.RegulatedSpeed(0.1, -1.0), -0.1, 1e-12);   // through zero: faster
  config.max_speedup = 0;
  EXPECT_THAT([&] { GaitPolicy p(SpeedPolicy(), config); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("max_speedup and max_slowdown must be positive (m/s per step)")));
}

TEST(GaitPolicyTest, ClampsFeaturesOutsideTheTrainedRangeAndSaysSo) {
  GaitPolicy policy(SpeedPolicy());
  auto context = policy.CreateDefaultContext();
  policy.GetInputPort("control_state").FixValue(context.get(), ControlState{});
  policy.GetInputPort("command").FixValue(context.get(), OperatorCommand{3.0, false});
  const PolicyStatus& status = policy.GetOutputPort("policy_status").Eval<PolicyStatus>(*context);
  EXPECT_TRUE(status.clamped);
  EXPECT_EQ(status.clamped_features, "commanded_speed");
  EXPECT_EQ(status.features[0], 1.0);
  EXPECT_EQ(policy.GetOutputPort("alpha").Eval(*context)[0], 1.0);
}

// A speed policy over [lo, hi] whose every alpha element equals `value`.
std::shared_ptr<learning::Regressor> ConstantPolicy(double lo, double hi, double value) {
  auto li = std::make_shared<learning::LinearInterpolator>("commanded_speed", Alpha());
  Eigen::MatrixXd x(2, 1), y = Eigen::MatrixXd::Constant(2, 30, value);
  x << lo, hi;
  li->Fit(x, y);
  return li;
}

TEST(GaitPolicyTest, TheFallbackChoosesWhereThePrimaryWouldClamp) {
  // The primary knows -0.4 .. 0.6 m/s, the fallback -1.2 .. 1.2.
  GaitPolicy policy(ConstantPolicy(-0.4, 0.6, 7.0), {}, "policy", ConstantPolicy(-1.2, 1.2, 9.0));
  ASSERT_NE(policy.fallback(), nullptr);
  auto context = policy.CreateDefaultContext();
  ControlState state;
  state.step_index = 3;
  state.previous_step_speed_known = true;
  const auto step = [&](double previous_speed, double target) {
    state.previous_step_speed = previous_speed;
    policy.GetInputPort("control_state").FixValue(context.get(), state);
    policy.GetInputPort("command").FixValue(context.get(), OperatorCommand{target, false});
    return policy.GetOutputPort("policy_status").Eval<PolicyStatus>(*context);
  };
  PolicyStatus status = step(0.4, 0.5);  // inside: the primary
  EXPECT_FALSE(status.clamped);
  EXPECT_FALSE(status.fallback);
  EXPECT_EQ(policy.GetOutputPort("alpha").Eval(*context)[11], 7.0);
  status = step(0.9, 0.9);  // a walk at 0.9 m/s: outside the primary's range
  EXPECT_TRUE(status.clamped);
  EXPECT_EQ(status.clamped_features, "commanded_speed");
  EXPECT_TRUE(status.fallback);
  EXPECT_EQ(status.features[0], 0.9);  // the fallback's own feature, not clamped
  EXPECT_EQ(policy.GetOutputPort("alpha").Eval(*context)[11], 9.0);
  // Without a fallback the same step is clamped to the primary's edge.
  GaitPolicy alone(ConstantPolicy(-0.4, 0.6, 7.0));
  EXPECT_EQ(alone.fallback(), nullptr);
  auto alone_context = alone.CreateDefaultContext();
  alone.GetInputPort("control_state").FixValue(alone_context.get(), state);
  alone.GetInputPort("command").FixValue(alone_context.get(), OperatorCommand{0.9, false});
  const PolicyStatus& clamped =
      alone.GetOutputPort("policy_status").Eval<PolicyStatus>(*alone_context);
  EXPECT_TRUE(clamped.clamped);
  EXPECT_FALSE(clamped.fallback);
  EXPECT_EQ(clamped.features[0], 0.6);
}

TEST(GaitPolicyTest, RefusesRegressorsOfTheWrongShape) {
  auto wrong_outputs = std::make_shared<learning::LinearInterpolator>(
      "commanded_speed", std::vector<std::string>{"a", "b"});
  EXPECT_THAT([&] { GaitPolicy p(wrong_outputs); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("2 outputs are not the 30 alpha coefficients")));
  auto wrong_feature = std::make_shared<learning::LinearInterpolator>("wind_speed", Alpha());
  EXPECT_THAT([&] { GaitPolicy p(wrong_feature); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown feature 'wind_speed'")));
  // A fallback is held to the same shape, and the message says which one failed.
  EXPECT_THAT([&] { GaitPolicy p(SpeedPolicy(), {}, "policy", wrong_outputs); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "GaitPolicy 'policy': the fallback regressor's 2 outputs are not the 30 alpha")));
  EXPECT_THAT([&] { GaitPolicy p(SpeedPolicy(), {}, "policy", wrong_feature); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the fallback regressor has an unknown feature 'wind_speed'")));
}

TEST(GaitPolicyTest, InterpolatesTheShippedLibrary) {
  const std::filesystem::path library =
      std::filesystem::path(MARLO_SOURCE_DIR) / "models/gaits/train_periodic.jsonl";
  auto regressor = LoadGaitPolicy(library);
  EXPECT_EQ(regressor->kind(), "bilinear_interpolation");
  EXPECT_EQ(regressor->feature_names(),
            (std::vector<std::string>{"commanded_speed", "terrain_height"}));
  // At a grid point the policy returns that gait's alpha exactly.
  const gait::GaitLibrary gaits = gait::LoadGaitLibrary(library);
  const gait::GaitRecord& record = gaits.records.front();
  const Eigen::VectorXd alpha = regressor->Predict(
      Eigen::Vector2d(record.features.commanded_speed, record.features.terrain_height));
  EXPECT_LT((alpha - Eigen::VectorXd(record.alpha)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THAT([] { LoadGaitPolicy("/nonexistent/policy.json"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent/policy.json")));
}

}  // namespace
}  // namespace marlo::systems
