#include "plants/model/urdf_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Geometry>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace marlo::plants {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::filesystem::path kSourceDir = MARLO_SOURCE_DIR;

// A folder of its own per test binary run, removed at the end.
class TempUrdfs : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("urdf_loader_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  // Loads `text` from a file and returns the UrdfError's message, checking
  // that it starts with the file's path.
  std::string LoadError(const std::string& text) {
    const std::filesystem::path path = Write("robot.urdf", text);
    try {
      LoadRobotDescription(path);
    } catch (const UrdfError& e) {
      EXPECT_THAT(e.what(), StartsWith(path.string() + ": "));
      return e.what();
    }
    ADD_FAILURE() << "no UrdfError for:\n" << text;
    return "";
  }

  std::filesystem::path dir_;
};

// A valid two-link robot; tests swap parts of it to make it invalid.
std::string Robot(const std::string& links_and_joints, const std::string& extensions = "") {
  return R"(<?xml version="1.0"?>
<robot name="probe">
)" + links_and_joints +
         extensions + "\n</robot>\n";
}

std::string LinkXml(const std::string& name, const std::string& inertial_body =
                                                 R"(<mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)") {
  return "  <link name=\"" + name + "\">\n    <inertial>\n      " + inertial_body +
         "\n    </inertial>\n  </link>\n";
}

std::string PinJoint(const std::string& name, const std::string& parent, const std::string& child) {
  return "  <joint name=\"" + name + "\" type=\"continuous\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child +
         "\"/>\n    <origin xyz=\"0 0 -1\"/>\n    <axis xyz=\"0 1 0\"/>\n  </joint>\n";
}

const std::string kTwoLinks = LinkXml("base") + LinkXml("arm") + PinJoint("pin", "base", "arm");

TEST(UrdfLoaderTest, LoadsTheDoublePendulum) {
  const RobotDescription robot =
      LoadRobotDescription(kSourceDir / "models/test/double_pendulum.urdf");
  EXPECT_EQ(robot.name, "double_pendulum");
  EXPECT_EQ(robot.root_link, "base");
  ASSERT_EQ(robot.links.size(), 3u);
  EXPECT_EQ(robot.links[0].name, "base");
  EXPECT_FALSE(robot.links[0].has_inertial);
  EXPECT_EQ(robot.links[0].inertial.mass, 0.0);
  ASSERT_EQ(robot.joints.size(), 2u);
  EXPECT_EQ(robot.joints[0].name, "shoulder");
  EXPECT_EQ(robot.joints[1].name, "elbow");

  const Joint& elbow = robot.joint("elbow");
  EXPECT_EQ(elbow.type, Joint::Type::kContinuous);
  EXPECT_EQ(elbow.parent, "upper");
  EXPECT_EQ(elbow.child, "lower");
  EXPECT_TRUE(elbow.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(elbow.origin.translation().isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(elbow.origin.linear().isApprox(Eigen::Matrix3d::Identity()));

  const Link& lower = robot.link("lower");
  EXPECT_TRUE(lower.has_inertial);
  EXPECT_DOUBLE_EQ(lower.inertial.mass, 0.5);
  EXPECT_TRUE(lower.inertial.com.isApprox(Eigen::Vector3d(0, 0, -0.4)));
  const double across = 0.5 * 0.8 * 0.8 / 12;
  EXPECT_NEAR(lower.inertial.inertia_about_com(0, 0), across, 1e-12);
  EXPECT_NEAR(lower.inertial.inertia_about_com(1, 1), across, 1e-12);
  EXPECT_NEAR(lower.inertial.inertia_about_com(2, 2), 1e-4, 1e-15);
  ASSERT_EQ(lower.visuals.size(), 1u);
  EXPECT_EQ(lower.visuals[0].kind, VisualShape::Kind::kCylinder);
  EXPECT_TRUE(lower.visuals[0].size.isApprox(Eigen::Vector3d(0.02, 0.8, 0)));
  // urdfdom stores colours as float.
  EXPECT_TRUE(lower.visuals[0].rgba.isApprox(Eigen::Vector4d(0.8, 0.2, 0.2, 1), 1e-6));

  EXPECT_DOUBLE_EQ(robot.total_mass(), 1.5);
  ASSERT_EQ(robot.contacts.size(), 1u);
  EXPECT_EQ(robot.contact("tip").link, "lower");
  EXPECT_DOUBLE_EQ(robot.contact("tip").radius, 0.01);
  EXPECT_EQ(robot.parent_joint_index("lower"), 1u);
  EXPECT_EQ(robot.parent_joint_index("base"), std::nullopt);
  EXPECT_EQ(robot.actuator_for_joint("elbow"), nullptr);
}

TEST(UrdfLoaderTest, LookUpsNameWhatIsMissing) {
  const RobotDescription robot =
      LoadRobotDescription(kSourceDir / "models/test/double_pendulum.urdf");
  try {
    robot.joint("knee");
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("no joint named 'knee'"));
    EXPECT_THAT(e.what(), HasSubstr("shoulder, elbow"));
  }
  EXPECT_THROW(robot.link("hand"), std::out_of_range);
  EXPECT_THROW(robot.actuator("motor"), std::out_of_range);
  EXPECT_THROW(robot.loop("loop"), std::out_of_range);
  EXPECT_THROW(robot.parent_joint_index("hand"), std::out_of_range);
}

TEST_F(TempUrdfs, RotatesTheInertialFrameIntoLinkAxes) {
  // Inertial frame turned by rpy; the tensor in link axes is R I R^T.
  const double roll = 0.3, pitch = -0.7, yaw = 1.1;
  const std::string inertial = "<origin xyz=\"0.1 -0.2 0.3\" rpy=\"" + std::to_string(roll) + " " +
                               std::to_string(pitch) + " " + std::to_string(yaw) +
                               "\"/>\n<mass value=\"2\"/>\n"
                               "<inertia ixx=\"0.3\" ixy=\"0.01\" ixz=\"-0.02\" iyy=\"0.4\" "
                               "iyz=\"0.03\" izz=\"0.5\"/>";
  const std::filesystem::path path =
      Write("rotated.urdf",
            Robot(LinkXml("base") + LinkXml("arm", inertial) + PinJoint("pin", "base", "arm")));
  const RobotDescription robot = LoadRobotDescription(path);
  const Link& arm = robot.link("arm");
  EXPECT_TRUE(arm.inertial.com.isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll), as std::to_string printed them.
  const double r = std::stod(std::to_string(roll)), p = std::stod(std::to_string(pitch)),
               y = std::stod(std::to_string(yaw));
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  Eigen::Matrix3d in_inertial_frame;
  in_inertial_frame << 0.3, 0.01, -0.02, 0.01, 0.4, 0.03, -0.02, 0.03, 0.5;
  const Eigen::Matrix3d expected = rotation * in_inertial_frame * rotation.transpose();
  EXPECT_LT((arm.inertial.inertia_about_com - expected).norm(), 1e-9);
  // Invariants survive the rotation.
  EXPECT_NEAR(arm.inertial.inertia_about_com.trace(), 1.2, 1e-12);
}

TEST_F(TempUrdfs, OrdersJointsParentsFirstWhateverTheFileOrder) {
  const std::string text =
      Robot(LinkXml("base") + LinkXml("upper") + LinkXml("lower") +
            PinJoint("elbow", "upper", "lower") + PinJoint("shoulder", "base", "upper"));
  const RobotDescription robot = LoadRobotDescription(Write("order.urdf", text));
  ASSERT_EQ(robot.joints.size(), 2u);
  EXPECT_EQ(robot.joints[0].name, "shoulder");
  EXPECT_EQ(robot.joints[1].name, "elbow");
  EXPECT_EQ(robot.links[0].name, "base");
  EXPECT_EQ(robot.links[1].name, "upper");
  EXPECT_EQ(robot.links[2].name, "lower");
}

std::string MeshLink(const std::string& name, const std::string& file) {
  return "  <link name=\"" + name + "\">\n    <visual>\n      <geometry><mesh filename=\"" + file +
         "\" scale=\"1 2 3\"/></geometry>\n    </visual>\n  </link>\n";
}

TEST_F(TempUrdfs, ResolvesRelativeMeshPathsAgainstTheUrdfFolder) {
  std::filesystem::create_directories(dir_ / "meshes");
  Write("meshes/a.stl", "solid a\nendsolid a\n");
  const RobotDescription robot =
      LoadRobotDescription(Write("mesh.urdf", Robot(MeshLink("base", "meshes/a.stl"))));
  ASSERT_EQ(robot.links[0].visuals.size(), 1u);
  EXPECT_EQ(robot.links[0].visuals[0].kind, VisualShape::Kind::kMesh);
  EXPECT_EQ(robot.links[0].visuals[0].mesh_file,
            (dir_ / "meshes/a.stl").lexically_normal().string());
  EXPECT_FALSE(robot.links[0].visuals[0].mesh_missing);
  EXPECT_TRUE(robot.links[0].visuals[0].size.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(robot.warnings.empty());
}

// A visual mesh that cannot be found (a relative path that does not exist, an
// unknown package, a scheme the loader does not fetch) loads with a warning
// naming the link and the file: the dynamics do not need visuals.
TEST_F(TempUrdfs, AMissingVisualMeshLoadsWithAWarning) {
  ::unsetenv("ROS_PACKAGE_PATH");
  const RobotDescription robot = LoadRobotDescription(Write(
      "missing.urdf",
      Robot(LinkXml("base") + MeshLink("arm", "meshes/absent.stl") +
            PinJoint("pin", "base", "arm") + MeshLink("hand", "package://nowhere/hand.dae") +
            PinJoint("wrist", "arm", "hand") + MeshLink("tip", "https://example.com/tip.stl") +
            PinJoint("tip_pin", "hand", "tip"))));
  ASSERT_EQ(robot.warnings.size(), 3u);
  EXPECT_THAT(robot.warnings[0],
              HasSubstr("link 'arm': visual mesh \"meshes/absent.stl\" not found"));
  EXPECT_THAT(robot.warnings[0],
              HasSubstr("no such file " + (dir_ / "meshes/absent.stl").string()));
  EXPECT_THAT(robot.warnings[1],
              HasSubstr("link 'hand': visual mesh \"package://nowhere/hand.dae\""));
  EXPECT_THAT(robot.warnings[1], HasSubstr("no package path to look in"));
  EXPECT_THAT(robot.warnings[2], HasSubstr("link 'tip'"));
  EXPECT_THAT(robot.warnings[2], HasSubstr("rendering draws a placeholder"));
  EXPECT_TRUE(robot.link("arm").visuals[0].mesh_missing);
  EXPECT_EQ(robot.link("hand").visuals[0].mesh_file, "package://nowhere/hand.dae");
}

// package://NAME/PATH: through the loader's package path (a folder holding
// the package, or the package's own folder), then ROS_PACKAGE_PATH.
TEST_F(TempUrdfs, ResolvesPackageMeshesThroughTheSearchPath) {
  std::filesystem::create_directories(dir_ / "share/arm_description/meshes");
  const std::filesystem::path mesh =
      Write("share/arm_description/meshes/arm.stl", "solid a\nendsolid a\n");
  const std::filesystem::path urdf =
      Write("package.urdf", Robot(MeshLink("base", "package://arm_description/meshes/arm.stl")));
  ::unsetenv("ROS_PACKAGE_PATH");
  for (const std::filesystem::path& folder :
       {dir_ / "share", dir_ / "share/arm_description", dir_ / "share/arm_description/"}) {
    const RobotDescription robot =
        LoadRobotDescription(urdf, {.package_path = {dir_ / "elsewhere", folder}});
    EXPECT_EQ(robot.links[0].visuals[0].mesh_file, mesh.string()) << folder;
    EXPECT_TRUE(robot.warnings.empty()) << folder;
  }
  ::setenv("ROS_PACKAGE_PATH", (dir_.string() + "/elsewhere::" + (dir_ / "share").string()).c_str(),
           1);
  const RobotDescription from_ros = LoadRobotDescription(urdf);
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(from_ros.links[0].visuals[0].mesh_file, mesh.string());
  const RobotDescription not_found =
      LoadRobotDescription(urdf, {.package_path = {dir_ / "elsewhere"}});
  ASSERT_EQ(not_found.warnings.size(), 1u);
  EXPECT_THAT(
      not_found.warnings[0],
      HasSubstr("not found as " + (dir_ / "elsewhere/arm_description/meshes/arm.stl").string()));
}

TEST_F(TempUrdfs, MissingFile) {
  const std::filesystem::path path = dir_ / "absent.urdf";
  try {
    LoadRobotDescription(path);
    FAIL() << "no exception";
  } catch (const UrdfError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot read the URDF: no such file");
  }
}

TEST_F(TempUrdfs, MalformedXml) {
  const std::string message = LoadError("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_THAT(message, HasSubstr("malformed XML"));
  EXPECT_THAT(message, HasSubstr("line"));
}

TEST_F(TempUrdfs, RootElementMustBeRobot) {
  EXPECT_THAT(LoadError("<machine name=\"x\"/>"), HasSubstr("expected <robot>, found <machine>"));
}

TEST_F(TempUrdfs, JointNamingAnUnknownLink) {
  const std::string message =
      LoadError(Robot(LinkXml("base") + LinkXml("arm") + PinJoint("pin", "base", "hand")));
  EXPECT_THAT(message, HasSubstr("<joint name=\"pin\">"));
  EXPECT_THAT(message, HasSubstr("<child> names link 'hand', which is not defined"));
  EXPECT_THAT(LoadError(Robot(LinkXml("base") + LinkXml("arm") + PinJoint("pin", "torso", "arm"))),
              HasSubstr("<parent> names link 'torso', which is not defined"));
}

TEST_F(TempUrdfs, JointWithoutChildElement) {
  const std::string text = Robot(LinkXml("base") + LinkXml("arm") +
                                 "  <joint name=\"pin\" type=\"fixed\">\n    <parent "
                                 "link=\"base\"/>\n  </joint>\n");
  EXPECT_THAT(LoadError(text), HasSubstr("<joint name=\"pin\"> (line"));
  EXPECT_THAT(LoadError(text), HasSubstr("missing child element <child>"));
}

TEST_F(TempUrdfs, DuplicateNames) {
  EXPECT_THAT(LoadError(Robot(LinkXml("base") + LinkXml("base"))),
              HasSubstr("duplicate link name 'base' (first defined at line 3)"));
  EXPECT_THAT(LoadError(Robot(LinkXml("base") + LinkXml("arm") + LinkXml("hand") +
                              PinJoint("pin", "base", "arm") + PinJoint("pin", "arm", "hand"))),
              HasSubstr("duplicate joint name 'pin'"));
}

TEST_F(TempUrdfs, NotATree) {
  EXPECT_THAT(LoadError(Robot(LinkXml("base") + LinkXml("a") + LinkXml("b") +
                              PinJoint("j1", "base", "b") + PinJoint("j2", "a", "b"))),
              HasSubstr("link 'b' is already the child of joint 'j1'"));
  EXPECT_THAT(
      LoadError(Robot(LinkXml("base") + LinkXml("a") + LinkXml("b") + PinJoint("j1", "base", "a"))),
      HasSubstr("more than one root link ('base', 'b')"));
  EXPECT_THAT(LoadError(Robot(LinkXml("a") + LinkXml("b") + PinJoint("j1", "a", "b") +
                              PinJoint("j2", "b", "a"))),
              HasSubstr("no root link"));
  EXPECT_THAT(LoadError(Robot(LinkXml("base") + LinkXml("a") + LinkXml("b") +
                              PinJoint("j1", "a", "b") + PinJoint("j2", "b", "a"))),
              HasSubstr("links 'a', 'b' are not connected to the root link 'base'"));
}

TEST_F(TempUrdfs, NonPositiveMass) {
  const std::string zero = LoadError(Robot(LinkXml("base") + LinkXml("arm", R"(<mass value="0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)") +
                                           PinJoint("pin", "base", "arm")));
  EXPECT_THAT(zero, HasSubstr("<link name=\"arm\"> (line"));
  EXPECT_THAT(zero, HasSubstr("<inertial>: mass must be > 0, found 0"));
  EXPECT_THAT(LoadError(Robot(LinkXml("base", R"(<mass value="-2.5"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)"))),
              HasSubstr("mass must be > 0, found -2.5"));
}

// A zero mass with a zero inertia is a massless frame (tool0, a foot frame),
// as if the link had no <inertial>; a zero mass with an inertia is not.
TEST_F(TempUrdfs, AZeroMassWithZeroInertiaIsAMasslessFrame) {
  const std::string zero_inertial = R"(<origin xyz="0 0 0.1"/>
      <mass value="0.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.0"/>)";
  const RobotDescription robot = LoadRobotDescription(Write(
      "frames.urdf", Robot(LinkXml("base") + LinkXml("tool0", zero_inertial) +
                           "  <joint name=\"flange\" type=\"fixed\">\n    <parent link=\"base\"/>\n"
                           "    <child link=\"tool0\"/>\n  </joint>\n")));
  EXPECT_FALSE(robot.link("tool0").has_inertial);
  EXPECT_EQ(robot.link("tool0").inertial.mass, 0);
  EXPECT_DOUBLE_EQ(robot.total_mass(), 1.0);
  EXPECT_THAT(LoadError(Robot(LinkXml("base", R"(<mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="1e-6"/>)"))),
              HasSubstr("mass must be > 0, found 0"));
}

// urdfdom logs a bad number inside <inertial> and zeroes the inertial; its
// message is the error, not "mass must be > 0" (nor, for a zeroed inertial,
// a massless frame).
TEST_F(TempUrdfs, ABadInertialNumberIsReportedWithUrdfdomsMessage) {
  const std::string nan_mass = LoadError(Robot(LinkXml("base", R"(<mass value="nan"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)")));
  EXPECT_THAT(nan_mass, HasSubstr("<link name=\"base\"> (line"));
  EXPECT_THAT(nan_mass, HasSubstr("Inertial: mass [nan] is not a float"));
  EXPECT_THAT(nan_mass, Not(HasSubstr("mass must be > 0")));
  const std::string bad_inertia = LoadError(Robot(LinkXml("base", R"(<mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="zero" izz="0"/>)")));
  EXPECT_THAT(bad_inertia, HasSubstr("inertia element iyz is not a valid double"));
}

// Neither engine models Coulomb joint friction: a non-zero friction is
// refused rather than silently ignored; 0 (what ROS files write) loads.
TEST_F(TempUrdfs, JointFrictionIsRefused) {
  auto with_dynamics = [](const std::string& dynamics) {
    return Robot(LinkXml("base") + LinkXml("arm") +
                 "  <joint name=\"pin\" type=\"continuous\">\n    <parent link=\"base\"/>\n"
                 "    <child link=\"arm\"/>\n    <axis xyz=\"0 1 0\"/>\n    " +
                 dynamics + "\n  </joint>\n");
  };
  const std::string message =
      LoadError(with_dynamics(R"(<dynamics damping="0.1" friction="0.5"/>)"));
  EXPECT_THAT(message, HasSubstr("<joint name=\"pin\"> (line"));
  EXPECT_THAT(message, HasSubstr("<dynamics>: friction 0.5 is not modelled"));
  const RobotDescription robot = LoadRobotDescription(
      Write("damped.urdf", with_dynamics(R"(<dynamics damping="0.1" friction="0.0"/>)")));
  EXPECT_DOUBLE_EQ(robot.joint("pin").damping, 0.1);
  EXPECT_THAT(LoadError(with_dynamics(R"(<dynamics damping="-1"/>)")),
              HasSubstr("damping must be a finite number >= 0, found -1"));
}

TEST_F(TempUrdfs, InertiaNotPositiveDefinite) {
  const std::string message = LoadError(Robot(LinkXml("base", R"(<mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="-0.1" iyz="0" izz="0.1"/>)")));
  EXPECT_THAT(message, HasSubstr("<link name=\"base\">"));
  EXPECT_THAT(message,
              HasSubstr("inertia is not positive definite: principal moments (-0.1, 0.1, 0.1)"));
  // Positive diagonal, but a large product makes one principal moment negative.
  EXPECT_THAT(LoadError(Robot(LinkXml("base", R"(<mass value="1"/>
      <inertia ixx="0.1" ixy="0.2" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)"))),
              HasSubstr("not positive definite"));
}

TEST_F(TempUrdfs, InertiaViolatingTheTriangleInequality) {
  const std::string message = LoadError(Robot(LinkXml("base", R"(<mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/>)")));
  EXPECT_THAT(message, HasSubstr("violates the triangle inequality"));
  EXPECT_THAT(message, HasSubstr("0.1 + 0.1 < 0.5"));
}

TEST_F(TempUrdfs, UrdfdomErrorsAreWrapped) {
  // A revolute joint needs <limit>; urdfdom's own message goes into ours.
  const std::string text = Robot(LinkXml("base") + LinkXml("arm") +
                                 "  <joint name=\"pin\" type=\"revolute\">\n    <parent "
                                 "link=\"base\"/>\n    <child link=\"arm\"/>\n  </joint>\n");
  const std::string message = LoadError(text);
  EXPECT_THAT(message, HasSubstr("URDF parser: "));
  EXPECT_THAT(message, HasSubstr("pin"));
}

TEST_F(TempUrdfs, LoopNamingAnUnknownLink) {
  const std::string message = LoadError(Robot(
      kTwoLinks,
      R"(<loop name="closure"><link1 link="arm" xyz="0 0 -1"/><link2 link="hand"/><axis xyz="0 1 0"/></loop>)"));
  EXPECT_THAT(message, HasSubstr("<loop name=\"closure\"> (line"));
  EXPECT_THAT(message, HasSubstr("<link2> names link 'hand', which is not defined"));
}

TEST_F(TempUrdfs, LoopElementsAreChecked) {
  EXPECT_THAT(LoadError(Robot(kTwoLinks,
                              R"(<loop name="c"><link1 link="arm"/><link2 link="base"/></loop>)")),
              HasSubstr("missing child element <axis>"));
  EXPECT_THAT(
      LoadError(Robot(
          kTwoLinks,
          R"(<loop name="c"><link1 link="arm"/><link2 link="base"/><axis xyz="0 0 0"/></loop>)")),
      HasSubstr("axis must be non-zero"));
  EXPECT_THAT(
      LoadError(Robot(
          kTwoLinks,
          R"(<loop name="c"><link1 link="arm" xyz="0 0 x"/><link2 link="base"/><axis xyz="0 1 0"/></loop>)")),
      HasSubstr("attribute 'xyz': expected three finite numbers, found \"0 0 x\""));
  EXPECT_THAT(
      LoadError(Robot(
          kTwoLinks,
          R"(<loop name="c"><link1 link="arm"/><link2 link="arm"/><axis xyz="0 1 0"/></loop>)")),
      HasSubstr("<link1> and <link2> are the same link 'arm'"));
}

TEST_F(TempUrdfs, ActuatorNamingAnUnknownOrFixedJoint) {
  const std::string unknown =
      LoadError(Robot(kTwoLinks, R"(<actuator name="m" joint="elbow" gear_ratio="10"/>)"));
  EXPECT_THAT(unknown, HasSubstr("<actuator name=\"m\">"));
  EXPECT_THAT(unknown, HasSubstr("names joint 'elbow', which is not defined"));
  const std::string fixed =
      LoadError(Robot(LinkXml("base") + LinkXml("arm") +
                          "  <joint name=\"weld\" type=\"fixed\"><parent link=\"base\"/><child "
                          "link=\"arm\"/></joint>\n",
                      R"(<actuator name="m" joint="weld"/>)"));
  EXPECT_THAT(fixed, HasSubstr("joint 'weld' cannot be driven"));
}

TEST_F(TempUrdfs, ActuatorNumbersAreChecked) {
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<actuator name="m" joint="pin" gear_ratio="-5"/>)")),
              HasSubstr("gear_ratio must be > 0, found -5"));
  EXPECT_THAT(
      LoadError(Robot(kTwoLinks, R"(<actuator name="m" joint="pin" rotor_inertia="nan"/>)")),
      HasSubstr("attribute 'rotor_inertia': expected a finite number, found \"nan\""));
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<actuator name="m" joint="pin" gear-ratio="5"/>)")),
              HasSubstr("unknown attribute 'gear-ratio'"));
  EXPECT_THAT(
      LoadError(
          Robot(kTwoLinks, R"(<actuator name="m" joint="pin"/><actuator name="n" joint="pin"/>)")),
      HasSubstr("joint 'pin' is already driven by actuator 'm'"));
}

TEST_F(TempUrdfs, ContactNamingAnUnknownLinkOrBadRadius) {
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<contact name="foot" link="shin" radius="0.02"/>)")),
              HasSubstr("<contact name=\"foot\"> (line"));
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<contact name="foot" link="shin" radius="0.02"/>)")),
              HasSubstr("'link' names link 'shin', which is not defined"));
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<contact name="foot" link="arm" radius="0"/>)")),
              HasSubstr("radius must be > 0, found 0"));
  EXPECT_THAT(LoadError(Robot(kTwoLinks, R"(<contact name="foot" link="arm"/>)")),
              HasSubstr("missing attribute 'radius'"));
  EXPECT_THAT(
      LoadError(Robot(
          kTwoLinks,
          R"(<contact name="f" link="arm" radius="1"/><contact name="f" link="arm" radius="1"/>)")),
      HasSubstr("duplicate name 'f'"));
}

TEST(UrdfLoaderTest, ParsesTextWithASourceName) {
  const RobotDescription robot = ParseRobotDescription(Robot(kTwoLinks), "inline robot");
  EXPECT_EQ(robot.source_file, "inline robot");
  EXPECT_EQ(robot.joints.size(), 1u);
  try {
    ParseRobotDescription("<robot", "inline robot");
    FAIL() << "no exception";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(), StartsWith("inline robot: malformed XML"));
  }
}

}  // namespace
}  // namespace marlo::plants
