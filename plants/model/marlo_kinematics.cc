#include "plants/model/marlo_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace marlo::plants {
namespace {

constexpr double kGeometryTolerance = 1e-9;

std::string Format(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string Format(const Eigen::Vector3d& v) {
  return "(" + Format(v.x()) + ", " + Format(v.y()) + ", " + Format(v.z()) + ")";
}

void RequireFinite(std::initializer_list<double> values, const char* what) {
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": non-finite input");
  }
}

// Direction of a leg link at angle q about +y from straight down.
Eigen::Vector3d LinkDirection(double q) { return {-std::sin(q), 0.0, -std::cos(q)}; }

double LateralSign(Side side) { return side == Side::kRight ? -1.0 : 1.0; }

double WrapToPi(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

void ExpectNear(const Eigen::Vector3d& found, const Eigen::Vector3d& expected,
                const std::string& what) {
  if ((found - expected).norm() > kGeometryTolerance) {
    throw std::invalid_argument("not MARLO's leg geometry: " + what + " is " + Format(found) +
                                ", expected " + Format(expected));
  }
}

const Joint& ExpectJoint(const RobotDescription& robot, const char* name, const char* parent,
                         const char* child, const Eigen::Vector3d& axis) {
  const Joint& joint = robot.joint(name);
  if (joint.parent != parent || joint.child != child) {
    throw std::invalid_argument("not MARLO's leg geometry: joint '" + std::string(name) +
                                "' connects '" + joint.parent + "' -> '" + joint.child +
                                "', expected '" + parent + "' -> '" + child + "'");
  }
  ExpectNear(joint.axis, axis, "the axis of joint '" + std::string(name) + "'");
  if (!joint.origin.linear().isApprox(Eigen::Matrix3d::Identity(), kGeometryTolerance)) {
    throw std::invalid_argument("not MARLO's leg geometry: joint '" + std::string(name) +
                                "' has a rotated origin; the closed forms assume none");
  }
  return joint;
}

}  // namespace

const MarloLegNames& MarloLeg(Side side) {
  return side == Side::kRight ? kMarloRightLeg : kMarloLeftLeg;
}

// The checks; MarloLegGeometryFrom puts the URDF's path in front of their messages.
static MarloLegGeometry CheckedLegGeometry(const RobotDescription& robot) {
  MarloLegGeometry geometry;
  bool first = true;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const MarloLegNames& n = MarloLeg(side);
    const Joint& hip = ExpectJoint(robot, n.hip_abduction_joint, kMarloTorsoLink, n.hip_link,
                                   Eigen::Vector3d::UnitX());
    ExpectNear(hip.origin.translation(), Eigen::Vector3d::Zero(),
               "the origin of joint '" + std::string(n.hip_abduction_joint) + "'");
    const Joint& a =
        ExpectJoint(robot, n.motor_a_joint, n.hip_link, n.shin_link, Eigen::Vector3d::UnitY());
    const Joint& b =
        ExpectJoint(robot, n.motor_b_joint, n.hip_link, n.thigh_link, Eigen::Vector3d::UnitY());
    const Joint& four_bar = ExpectJoint(robot, n.four_bar_hinge_joint, n.shin_link, n.four_bar_link,
                                        Eigen::Vector3d::UnitY());
    const Joint& lower = ExpectJoint(robot, n.lower_leg_hinge_joint, n.thigh_link, n.lower_leg_link,
                                     Eigen::Vector3d::UnitY());
    const double offset = std::abs(a.origin.translation().y());
    const double shin = -four_bar.origin.translation().z();
    const double thigh = -lower.origin.translation().z();
    const ContactSphere& foot = robot.contact(n.foot_contact);
    if (foot.link != n.lower_leg_link) {
      throw std::invalid_argument("not MARLO's leg geometry: contact '" + foot.name +
                                  "' is on link '" + foot.link + "', expected '" +
                                  n.lower_leg_link + "'");
    }
    const double lower_length = -foot.center.z();
    const Eigen::Vector3d hinge(0, LateralSign(side) * offset, 0);
    ExpectNear(a.origin.translation(), hinge,
               "the origin of joint '" + std::string(n.motor_a_joint) + "'");
    ExpectNear(b.origin.translation(), hinge,
               "the origin of joint '" + std::string(n.motor_b_joint) + "'");
    ExpectNear(four_bar.origin.translation(), Eigen::Vector3d(0, 0, -shin),
               "the origin of joint '" + std::string(n.four_bar_hinge_joint) + "'");
    ExpectNear(lower.origin.translation(), Eigen::Vector3d(0, 0, -thigh),
               "the origin of joint '" + std::string(n.lower_leg_hinge_joint) + "'");
    ExpectNear(foot.center, Eigen::Vector3d(0, 0, -lower_length),
               "the centre of contact '" + foot.name + "'");
    // A parallelogram: the four-bar link as long as B, meeting the lower leg
    // at A's length below its hinge.
    const LoopClosure& loop = robot.loop(n.four_bar_loop);
    if (loop.link1 != n.four_bar_link || loop.link2 != n.lower_leg_link) {
      throw std::invalid_argument("not MARLO's leg geometry: loop '" + loop.name + "' joins '" +
                                  loop.link1 + "' and '" + loop.link2 + "', expected '" +
                                  n.four_bar_link + "' and '" + n.lower_leg_link + "'");
    }
    ExpectNear(loop.point1, Eigen::Vector3d(0, 0, -thigh),
               "point 1 of loop '" + loop.name + "' (the four-bar link must be as long as B)");
    ExpectNear(loop.point2, Eigen::Vector3d(0, 0, -shin),
               "point 2 of loop '" + loop.name + "' (it must sit at A's length on the lower leg)");
    ExpectNear(loop.axis, Eigen::Vector3d::UnitY(), "the axis of loop '" + loop.name + "'");
    const MarloLegGeometry found{shin, thigh, lower_length, offset};
    if (first) {
      geometry = found;
      first = false;
    } else if (std::abs(found.shin_length - geometry.shin_length) > kGeometryTolerance ||
               std::abs(found.thigh_length - geometry.thigh_length) > kGeometryTolerance ||
               std::abs(found.lower_leg_length - geometry.lower_leg_length) > kGeometryTolerance ||
               std::abs(found.leg_plane_offset - geometry.leg_plane_offset) > kGeometryTolerance) {
      throw std::invalid_argument("not MARLO's leg geometry: the left and right legs differ");
    }
  }
  return geometry;
}

MarloLegGeometry MarloLegGeometryFrom(const RobotDescription& robot) {
  try {
    return CheckedLegGeometry(robot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        (robot.source_file.empty() ? std::string() : robot.source_file + ": ") + e.what());
  }
}

double KneeAngle(const MarloLegAngles& leg) { return leg.motor_b - leg.motor_a; }

Eigen::Vector3d FootRelativeToHipHinge(double motor_a, double motor_b,
                                       const MarloLegGeometry& geometry) {
  return geometry.thigh_length * LinkDirection(motor_b) +
         geometry.lower_leg_length * LinkDirection(motor_a);
}

double LegLength(double motor_a, double motor_b, const MarloLegGeometry& geometry) {
  return FootRelativeToHipHinge(motor_a, motor_b, geometry).norm();
}

double LegDirection(double motor_a, double motor_b, const MarloLegGeometry& geometry) {
  const Eigen::Vector3d foot = FootRelativeToHipHinge(motor_a, motor_b, geometry);
  return std::atan2(-foot.x(), -foot.z());
}

MarloMotorAngles MotorAnglesFromLeg(double length, double direction,
                                    const MarloLegGeometry& geometry) {
  RequireFinite({length, direction}, "MotorAnglesFromLeg");
  const double b = geometry.thigh_length;
  const double l = geometry.lower_leg_length;
  const double shortest = std::abs(b - l);
  const double longest = b + l;
  // Round-off at the fully stretched leg must not turn into a domain error.
  const double slack = 1e-12 * longest;
  if (length < shortest - slack || length > longest + slack || length <= 0) {
    throw std::domain_error("leg length " + Format(length) + " m is out of reach: expected " +
                            Format(shortest) + " < length <= " + Format(longest) + " m");
  }
  const double r = std::clamp(length, std::max(shortest, 1e-15), longest);
  const double knee = std::acos(std::clamp((r * r - b * b - l * l) / (2 * b * l), -1.0, 1.0));
  // Angle at the hinge between link B and the hinge-to-foot line.
  const double beta = std::acos(std::clamp((b * b + r * r - l * l) / (2 * b * r), -1.0, 1.0));
  const double motor_b = direction + beta;
  return {motor_b - knee, motor_b};
}

MarloMotorAngles MotorAnglesFromFoot(const Eigen::Vector3d& foot,
                                     const MarloLegGeometry& geometry) {
  RequireFinite({foot.x(), foot.y(), foot.z()}, "MotorAnglesFromFoot");
  if (std::abs(foot.y()) > 1e-9) {
    throw std::domain_error(
        "MotorAnglesFromFoot: the foot must lie in the leg plane (y = 0), "
        "found y = " +
        Format(foot.y()));
  }
  const double length = std::hypot(foot.x(), foot.z());
  return MotorAnglesFromLeg(length, std::atan2(-foot.x(), -foot.z()), geometry);
}

Eigen::Vector3d HipHingeInTorso(Side side, double hip_angle, const MarloLegGeometry& geometry) {
  return Eigen::AngleAxisd(hip_angle, Eigen::Vector3d::UnitX()) *
         Eigen::Vector3d(0, LateralSign(side) * geometry.leg_plane_offset, 0);
}

Eigen::Vector3d FootInTorso(Side side, const MarloLegAngles& leg,
                            const MarloLegGeometry& geometry) {
  const Eigen::Vector3d in_hip =
      Eigen::Vector3d(0, LateralSign(side) * geometry.leg_plane_offset, 0) +
      FootRelativeToHipHinge(leg.motor_a, leg.motor_b, geometry);
  return Eigen::AngleAxisd(leg.hip, Eigen::Vector3d::UnitX()) * in_hip;
}

MarloLegAngles LegAnglesFromFootInTorso(Side side, const Eigen::Vector3d& foot,
                                        const MarloLegGeometry& geometry) {
  RequireFinite({foot.x(), foot.y(), foot.z()}, "LegAnglesFromFootInTorso");
  // After undoing the abduction theta, the foot's y must be the leg plane's:
  //   y cos(theta) + z sin(theta) = s d.
  const double d = LateralSign(side) * geometry.leg_plane_offset;
  const double rho = std::hypot(foot.y(), foot.z());
  if (rho < std::abs(d)) {
    throw std::domain_error("foot " + Format(foot) + " is closer to the hip abduction axis (" +
                            Format(rho) + " m) than the leg plane offset " + Format(std::abs(d)) +
                            " m");
  }
  const double phi = std::atan2(foot.z(), foot.y());
  const double spread = std::acos(std::clamp(d / rho, -1.0, 1.0));
  const double theta1 = WrapToPi(phi + spread);
  const double theta2 = WrapToPi(phi - spread);
  const double hip = std::abs(theta1) <= std::abs(theta2) ? theta1 : theta2;
  Eigen::Vector3d in_hip = Eigen::AngleAxisd(-hip, Eigen::Vector3d::UnitX()) * foot;
  in_hip.y() -= d;
  in_hip.y() = 0;  // zero up to round-off by construction of `hip`
  const MarloMotorAngles motors = MotorAnglesFromFoot(in_hip, geometry);
  return {motors.motor_a, motors.motor_b, hip};
}

std::map<std::string, double> TreeJointAngles(const MarloLegAngles& left,
                                              const MarloLegAngles& right) {
  std::map<std::string, double> angles;
  for (const auto& [names, leg] :
       {std::pair{&kMarloLeftLeg, left}, std::pair{&kMarloRightLeg, right}}) {
    angles[names->hip_abduction_joint] = leg.hip;
    angles[names->motor_a_joint] = leg.motor_a;
    angles[names->motor_b_joint] = leg.motor_b;
    // The four-bar link turns with B, the lower leg with A (parallelogram).
    angles[names->four_bar_hinge_joint] = leg.motor_b - leg.motor_a;
    angles[names->lower_leg_hinge_joint] = leg.motor_a - leg.motor_b;
  }
  return angles;
}

MarloLegAngles LegAnglesFromTree(const std::map<std::string, double>& tree_angles, Side side) {
  const MarloLegNames& n = MarloLeg(side);
  auto get = [&](const char* joint) {
    const auto it = tree_angles.find(joint);
    if (it == tree_angles.end()) {
      throw std::out_of_range(std::string("LegAnglesFromTree: no angle for joint '") + joint + "'");
    }
    return it->second;
  };
  return {get(n.motor_a_joint), get(n.motor_b_joint), get(n.hip_abduction_joint)};
}

}  // namespace marlo::plants
