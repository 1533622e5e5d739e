#pragma once
// MARLO by name and in closed form: the link, joint, loop, actuator and
// contact names of models/marlo/marlo.urdf, and the parallelogram leg's
// kinematics (docs/model.md has the figure and conventions).
//
//   hip hinge ──┬── link A "shin" (motor A, 0.4 m) ── four-bar link (0.5 m) ─┐
//               └── link B "thigh" (motor B, 0.5 m) ── lower leg (0.5 m) ────┴── foot
//
// A motor angle is the link's angle about +y from straight down (positive
// swings the link backward); the lower leg stays parallel to A and the
// four-bar link to B, so with e(q) = (-sin q, 0, -cos q)
//   foot = hip hinge + l_B e(q_B) + l_lower e(q_A),
// knee angle q_KA = q_B - q_A, and with 0.5 m segments the leg length is
// cos(q_KA / 2) m and the leg direction q_LA = (q_A + q_B) / 2.

#include <Eigen/Core>
#include <map>
#include <string>

#include "plants/model/robot_description.h"

namespace marlo::plants {

enum class Side { kLeft, kRight };

// Relative to the project's source root, and to the models folder
// (plants/model/models_folder.h).
inline constexpr char kMarloUrdfRelativePath[] = "models/marlo/marlo.urdf";
inline constexpr char kMarloUrdfInModels[] = "marlo/marlo.urdf";
inline constexpr char kMarloTorsoLink[] = "torso";

struct MarloLegNames {
  const char* hip_link;
  const char* shin_link;   // link A
  const char* thigh_link;  // link B
  const char* four_bar_link;
  const char* lower_leg_link;
  const char* hip_abduction_joint;
  const char* motor_a_joint;
  const char* motor_b_joint;
  const char* four_bar_hinge_joint;   // shin -> four-bar link, angle q_B - q_A
  const char* lower_leg_hinge_joint;  // thigh -> lower leg, angle q_A - q_B
  const char* four_bar_loop;
  const char* foot_contact;
  const char* hip_actuator;
  const char* motor_a_actuator;
  const char* motor_b_actuator;
};

inline constexpr MarloLegNames kMarloRightLeg{
    .hip_link = "right_hip",
    .shin_link = "right_shin",
    .thigh_link = "right_thigh",
    .four_bar_link = "right_four_bar",
    .lower_leg_link = "right_lower_leg",
    .hip_abduction_joint = "right_hip_abduction",
    .motor_a_joint = "right_motor_a",
    .motor_b_joint = "right_motor_b",
    .four_bar_hinge_joint = "right_four_bar_hinge",
    .lower_leg_hinge_joint = "right_lower_leg_hinge",
    .four_bar_loop = "right_four_bar_loop",
    .foot_contact = "right_foot",
    .hip_actuator = "right_hip_motor",
    .motor_a_actuator = "right_leg_a_motor",
    .motor_b_actuator = "right_leg_b_motor",
};
inline constexpr MarloLegNames kMarloLeftLeg{
    .hip_link = "left_hip",
    .shin_link = "left_shin",
    .thigh_link = "left_thigh",
    .four_bar_link = "left_four_bar",
    .lower_leg_link = "left_lower_leg",
    .hip_abduction_joint = "left_hip_abduction",
    .motor_a_joint = "left_motor_a",
    .motor_b_joint = "left_motor_b",
    .four_bar_hinge_joint = "left_four_bar_hinge",
    .lower_leg_hinge_joint = "left_lower_leg_hinge",
    .four_bar_loop = "left_four_bar_loop",
    .foot_contact = "left_foot",
    .hip_actuator = "left_hip_motor",
    .motor_a_actuator = "left_leg_a_motor",
    .motor_b_actuator = "left_leg_b_motor",
};

const MarloLegNames& MarloLeg(Side side);

// The angles of one leg's three actuated joints (rad, joint side).
struct MarloLegAngles {
  double motor_a = 0;
  double motor_b = 0;
  double hip = 0;  // abduction about +x; for the right leg negative moves the foot outward
};

struct MarloMotorAngles {
  double motor_a = 0;
  double motor_b = 0;
};

// The lengths the closed forms use; the defaults are the URDF's.
struct MarloLegGeometry {
  double shin_length = 0.4;          // link A, hip hinge to four-bar hinge
  double thigh_length = 0.5;         // link B, hip hinge to lower-leg hinge
  double lower_leg_length = 0.5;     // lower-leg hinge to foot (contact sphere centre)
  double leg_plane_offset = 0.1831;  // lateral distance of each leg plane from the torso origin
};

// Reads the lengths from a description and checks that it is MARLO's shape:
// the named links and joints exist, the hip abduction joints sit at the torso
// origin, the legs are parallelograms (four-bar link as long as B, closing on
// the lower leg at A's length) and the foot contact sits on the lower leg's
// axis. Throws std::invalid_argument naming what differs.
MarloLegGeometry MarloLegGeometryFrom(const RobotDescription& robot);

double KneeAngle(const MarloLegAngles& leg);  // q_B - q_A

// Foot (contact sphere centre) relative to the leg's hip hinge, in the hip
// link's axes; y is 0 (the leg moves in its plane).
Eigen::Vector3d FootRelativeToHipHinge(double motor_a, double motor_b,
                                       const MarloLegGeometry& geometry = {});
// Distance hip hinge to foot, m.
double LegLength(double motor_a, double motor_b, const MarloLegGeometry& geometry = {});
// Angle of the hinge-to-foot line about +y from straight down, rad; equals
// (q_A + q_B) / 2 when B and the lower leg are equally long.
double LegDirection(double motor_a, double motor_b, const MarloLegGeometry& geometry = {});

// Inverses, with the knee bent the robot's way (q_B > q_A). Throw
// std::domain_error when the length is out of reach and std::invalid_argument
// for non-finite input.
MarloMotorAngles MotorAnglesFromLeg(double length, double direction,
                                    const MarloLegGeometry& geometry = {});
// Uses x and z of `foot` (relative to the hip hinge, hip link axes); y must be ~0.
MarloMotorAngles MotorAnglesFromFoot(const Eigen::Vector3d& foot,
                                     const MarloLegGeometry& geometry = {});

// The hip hinge point and the foot in the torso frame, hip abduction included.
Eigen::Vector3d HipHingeInTorso(Side side, double hip_angle, const MarloLegGeometry& geometry = {});
Eigen::Vector3d FootInTorso(Side side, const MarloLegAngles& leg,
                            const MarloLegGeometry& geometry = {});
// Inverse of FootInTorso; picks the hip abduction nearest zero. Throws like
// MotorAnglesFromLeg (also when the foot is closer to the abduction axis than
// the leg plane offset).
MarloLegAngles LegAnglesFromFootInTorso(Side side, const Eigen::Vector3d& foot,
                                        const MarloLegGeometry& geometry = {});

// The angle of every tree joint of the URDF (hips, motors and both passive
// hinges) with the four-bar loops closed: four-bar hinge = q_B - q_A,
// lower-leg hinge = q_A - q_B.
std::map<std::string, double> TreeJointAngles(const MarloLegAngles& left,
                                              const MarloLegAngles& right);
// Reads one leg's actuated angles back; throws std::out_of_range naming a
// missing joint.
MarloLegAngles LegAnglesFromTree(const std::map<std::string, double>& tree_angles, Side side);

}  // namespace marlo::plants
