#include "apps/marlo_model/model_inspection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace marlo::apps {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kModels = std::filesystem::path(MARLO_SOURCE_DIR) / "models";
const std::filesystem::path kRosArmPackages = kModels / "test/ros_arm";
const std::filesystem::path kRosArm = kRosArmPackages / "ros_arm_description/urdf/ros_arm.urdf";

InspectionOptions WithPackages() {
  ::unsetenv("ROS_PACKAGE_PATH");
  InspectionOptions options;
  options.load.package_path = {kRosArmPackages};
  return options;
}

// A ROS-style arm: package:// meshes (one not shipped), zero-mass frames
// (flange, tool0, ee_link), a welded base without <inertial>, friction="0".
TEST(ModelInspectionTest, ReportsARosStyleArm) {
  const ModelInspection inspection = InspectModel(kRosArm, WithPackages());
  EXPECT_EQ(inspection.robot.links.size(), 8u);
  EXPECT_EQ(inspection.mobile_joints, 3);
  EXPECT_EQ(inspection.fixed_joints, 4);
  EXPECT_EQ(inspection.degrees_of_freedom, 3);
  EXPECT_NEAR(inspection.total_mass, 4.0 + 3.7 + 8.4 + 2.3, 1e-12);
  for (const char* frame : {"world", "flange", "tool0", "ee_link"})
    EXPECT_FALSE(inspection.robot.link(frame).has_inertial) << frame;
  ASSERT_EQ(inspection.robot.warnings.size(), 1u);
  EXPECT_THAT(inspection.robot.warnings[0],
              HasSubstr("link 'tool0': visual mesh "
                        "\"package://ros_arm_description/meshes/gripper.dae\" not found"));
  EXPECT_FALSE(inspection.robot.link("base_link").visuals[0].mesh_missing);
  // The engines agree to rounding.
  EXPECT_LT(inspection.mass_matrix_difference, 1e-14);
  EXPECT_LT(inspection.acceleration_difference, 1e-12);

  const std::string report = FormatInspection(inspection);
  EXPECT_THAT(report, HasSubstr("joints: 7 (3 mobile, 4 fixed)"));
  EXPECT_THAT(report, HasSubstr("degrees of freedom: 3 (root welded: 0, joints: 3"));
  EXPECT_THAT(report, HasSubstr("total mass: 18.4 kg"));
  EXPECT_THAT(report, HasSubstr("  tool0: massless"));
  EXPECT_THAT(report, HasSubstr("warnings: 1\n  link 'tool0'"));
  EXPECT_THAT(report, HasSubstr("mass matrix: largest difference"));
}

// Without the package path every mesh is missing, and the robot still loads.
TEST(ModelInspectionTest, LoadsWithoutItsMeshes) {
  ::unsetenv("ROS_PACKAGE_PATH");
  const ModelInspection inspection = InspectModel(kRosArm, {});
  EXPECT_EQ(inspection.robot.warnings.size(), 5u);
  EXPECT_THAT(inspection.robot.warnings[0], HasSubstr("no package path to look in"));
  EXPECT_EQ(inspection.degrees_of_freedom, 3);
}

// MARLO on a floating root: loops (cut for the comparison), actuators, and
// the engines' agreement over the floating base too.
TEST(ModelInspectionTest, ReportsMarloOnAFloatingRoot) {
  InspectionOptions options;
  options.root = plants::RootMobility::kFloating;
  const ModelInspection inspection = InspectModel(kModels / "marlo/marlo.urdf", options);
  EXPECT_EQ(inspection.robot.loops.size(), 2u);
  EXPECT_EQ(inspection.degrees_of_freedom, 6 + inspection.mobile_joints);
  EXPECT_TRUE(inspection.robot.warnings.empty());
  EXPECT_LT(inspection.mass_matrix_difference, 1e-14);
  EXPECT_LT(inspection.acceleration_difference, 1e-12);
  const std::string report = FormatInspection(inspection);
  EXPECT_THAT(report, HasSubstr("loops: 2"));
  EXPECT_THAT(report, HasSubstr("root floating: 6"));
}

TEST(ModelInspectionTest, ABadFileIsTheLoadersError) {
  EXPECT_THAT([] { InspectModel(kModels / "test/absent.urdf", {}); },
              ::testing::ThrowsMessage<plants::UrdfError>(HasSubstr("no such file")));
  InspectionOptions none;
  none.states = 0;
  EXPECT_THROW(InspectModel(kRosArm, none), std::invalid_argument);
}

}  // namespace
}  // namespace marlo::apps
