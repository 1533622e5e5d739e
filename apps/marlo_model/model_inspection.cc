#include "apps/marlo_model/model_inspection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "plants/simbody/multibody_builder.h"
#include "plants/tree/tree_multibody.h"

namespace marlo::apps {
namespace {

using plants::Joint;
using plants::RootMobility;

std::string Format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string TypeName(Joint::Type type) {
  switch (type) {
    case Joint::Type::kRevolute:
      return "revolute";
    case Joint::Type::kContinuous:
      return "continuous";
    case Joint::Type::kPrismatic:
      return "prismatic";
    case Joint::Type::kFixed:
      return "fixed";
    case Joint::Type::kFloating:
      return "floating";
    case Joint::Type::kPlanar:
      return "planar";
  }
  return "unknown";
}

double MaxAbs(const Eigen::MatrixXd& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

// One random state both engines load: the root's pose and velocity (world
// axes) and each mobile joint's angle (within its range) and rate.
struct RandomState {
  Eigen::Isometry3d root_pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d root_angular = Eigen::Vector3d::Zero(), root_linear = Eigen::Vector3d::Zero();
  std::map<std::string, double> q, u, force;
};

RandomState DrawState(const plants::RobotDescription& robot, bool floating, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomState state;
  if (floating) {
    Eigen::Quaterniond rotation(unit(random), unit(random), unit(random), unit(random));
    rotation.normalize();
    state.root_pose.linear() = rotation.toRotationMatrix();
    state.root_pose.translation() = Eigen::Vector3d(unit(random), unit(random), 1 + unit(random));
    state.root_angular = 2 * Eigen::Vector3d(unit(random), unit(random), unit(random));
    state.root_linear = Eigen::Vector3d(unit(random), unit(random), unit(random));
  }
  for (const Joint& joint : robot.joints) {
    if (joint.type == Joint::Type::kFixed) continue;
    const bool bounded =
        (joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kPrismatic) &&
        joint.lower < joint.upper;
    const double middle = bounded ? (joint.lower + joint.upper) / 2 : 0;
    const double half = bounded ? (joint.upper - joint.lower) / 2 : std::numbers::pi;
    state.q[joint.name] = middle + half * unit(random);
    state.u[joint.name] = 2 * unit(random);
    state.force[joint.name] = 5 * unit(random);
  }
  return state;
}

}  // namespace

ModelInspection InspectModel(const std::filesystem::path& urdf, const InspectionOptions& options) {
  if (options.root != RootMobility::kWelded && options.root != RootMobility::kFloating)
    throw std::invalid_argument("InspectionOptions::root: expected welded or floating");
  if (options.states < 1)
    throw std::invalid_argument("InspectionOptions::states must be >= 1, found " +
                                std::to_string(options.states));
  ModelInspection result;
  result.robot = plants::LoadRobotDescription(urdf, options.load);
  result.root = options.root;
  for (const Joint& joint : result.robot.joints)
    (joint.type == Joint::Type::kFixed ? result.fixed_joints : result.mobile_joints) += 1;
  result.total_mass = result.robot.total_mass();

  // The open tree: both engines build it alike (the joint-space engine closes
  // only parallelogram loops, Simbody any loop by constraints).
  plants::RobotDescription open_tree = result.robot;
  open_tree.loops.clear();
  plants::MultibodyOptions multibody;
  multibody.root = options.root;
  multibody.rotor_inertia = false;
  multibody.joint_limits = false;
  plants::MultibodyModel simbody(open_tree, multibody);
  plants::TreeMultibodyOptions tree_options;
  tree_options.multibody = multibody;
  plants::TreeMultibody tree(open_tree, tree_options);
  const bool floating = options.root == RootMobility::kFloating;
  result.degrees_of_freedom = tree.num_velocities();
  if (simbody.num_velocities() != tree.num_velocities())
    throw std::logic_error("the engines disagree on the number of velocities: Simbody " +
                           std::to_string(simbody.num_velocities()) + ", joint-space " +
                           std::to_string(tree.num_velocities()));
  result.center_of_mass = simbody.CenterOfMass();

  // Tree index -> Simbody index: the root's six first in both (angular, then
  // linear, world axes), then each joint by name.
  const int n = tree.num_velocities();
  const int root_nu = tree.root_velocities();
  std::vector<int> simbody_index(n);
  for (int i = 0; i < root_nu; ++i) simbody_index[i] = i;
  for (const std::string& name : simbody.joint_names())
    simbody_index[tree.VelocityIndex(name)] = simbody.VelocityIndex(name);

  std::mt19937 random(options.seed);
  double mass_scale = 0, mass_error = 0, acceleration_scale = 0, acceleration_error = 0;
  for (int k = 0; k < options.states; ++k) {
    const RandomState state = DrawState(open_tree, floating, random);
    if (floating) {
      simbody.SetRootPose(state.root_pose);
      simbody.SetRootVelocity(state.root_angular, state.root_linear);
    }
    for (const auto& [name, q] : state.q) simbody.SetJointPosition(name, q);
    for (const auto& [name, u] : state.u) simbody.SetJointVelocity(name, u);

    Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_positions());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    if (floating) {
      const Eigen::Quaterniond rotation(state.root_pose.linear());
      q.head<3>() = state.root_pose.translation();
      q.segment<4>(3) << rotation.w(), rotation.x(), rotation.y(), rotation.z();
      u.head<3>() = state.root_angular;
      u.segment<3>(3) = state.root_linear;
    }
    for (const auto& [name, value] : state.q) q[tree.PositionIndex(name)] = value;
    for (const auto& [name, value] : state.u) u[tree.VelocityIndex(name)] = value;
    tree.SetState(q, u);

    // Simbody's mass matrix in the tree's order; the tree's floating root
    // rows are in body axes, Simbody's in world axes: M_world = B^T M B with
    // u_body = B u_world.
    const Eigen::MatrixXd M_simbody_all = simbody.MassMatrix();
    Eigen::MatrixXd M_simbody(n, n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        M_simbody(r, c) = M_simbody_all(simbody_index[r], simbody_index[c]);
    Eigen::MatrixXd B = Eigen::MatrixXd::Identity(n, n);
    if (floating) {
      const Eigen::Matrix3d Rt = state.root_pose.linear().transpose();
      B.block<3, 3>(0, 0) = Rt;
      B.block<3, 3>(3, 3) = Rt;
    }
    const Eigen::MatrixXd M_tree = B.transpose() * tree.MassMatrix() * B;
    mass_scale = std::max(mass_scale, MaxAbs(M_simbody));
    mass_error = std::max(mass_error, MaxAbs(M_simbody - M_tree));

    for (const auto& [name, f] : state.force) tree.AddGeneralizedForce(tree.VelocityIndex(name), f);
    const Eigen::VectorXd a_tree = tree.Accelerations();
    const Eigen::VectorXd a_simbody_all = simbody.Accelerations(state.force);
    Eigen::VectorXd a_simbody(n);
    for (int i = 0; i < n; ++i) a_simbody[i] = a_simbody_all[simbody_index[i]];
    acceleration_scale = std::max(acceleration_scale, MaxAbs(a_simbody));
    acceleration_error = std::max(acceleration_error, MaxAbs(a_simbody - a_tree));
  }
  result.states = options.states;
  result.mass_matrix_difference = mass_scale > 0 ? mass_error / mass_scale : mass_error;
  result.acceleration_difference =
      acceleration_scale > 0 ? acceleration_error / acceleration_scale : acceleration_error;
  return result;
}

std::string FormatInspection(const ModelInspection& m) {
  const plants::RobotDescription& robot = m.robot;
  std::ostringstream out;
  out << "robot '" << robot.name << "' (" << robot.source_file << "), root link '"
      << robot.root_link << "'\n";
  out << "links: " << robot.links.size() << "\n";
  for (const plants::Link& link : robot.links) {
    out << "  " << link.name << ": ";
    if (link.has_inertial)
      out << Format(link.inertial.mass) << " kg";
    else
      out << "massless";
    out << ", " << link.visuals.size() << " visual" << (link.visuals.size() == 1 ? "" : "s")
        << "\n";
  }
  out << "joints: " << robot.joints.size() << " (" << m.mobile_joints << " mobile, "
      << m.fixed_joints << " fixed)\n";
  for (const Joint& joint : robot.joints) {
    out << "  " << joint.name << ": " << TypeName(joint.type) << ", " << joint.parent << " -> "
        << joint.child;
    if (joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kPrismatic)
      out << ", range [" << Format(joint.lower) << ", " << Format(joint.upper) << "]";
    if (joint.damping > 0) out << ", damping " << Format(joint.damping);
    out << "\n";
  }
  const int root_dof = m.root == RootMobility::kFloating ? 6 : 0;
  out << "degrees of freedom: " << m.degrees_of_freedom << " (root "
      << (m.root == RootMobility::kFloating ? "floating" : "welded") << ": " << root_dof
      << ", joints: " << m.degrees_of_freedom - root_dof << "; before the loops' constraints)\n";
  out << "total mass: " << Format(m.total_mass) << " kg\n";
  out << "centre of mass (every coordinate 0, root at the world origin): ("
      << Format(m.center_of_mass.x()) << ", " << Format(m.center_of_mass.y()) << ", "
      << Format(m.center_of_mass.z()) << ") m\n";
  out << "loops: " << robot.loops.size() << "\n";
  for (const plants::LoopClosure& loop : robot.loops)
    out << "  " << loop.name << ": " << loop.link1 << " - " << loop.link2 << "\n";
  out << "actuators: " << robot.actuators.size() << "\n";
  for (const plants::Actuator& actuator : robot.actuators)
    out << "  " << actuator.name << ": joint " << actuator.joint << ", gear ratio "
        << Format(actuator.gear_ratio) << "\n";
  out << "contacts: " << robot.contacts.size() << "\n";
  out << "warnings: " << robot.warnings.size() << "\n";
  for (const std::string& warning : robot.warnings) out << "  " << warning << "\n";
  out << "engines (Simbody against the joint-space engine, on the open tree: loops cut, rotors "
         "and joint stops off; "
      << m.states << " random states):\n";
  out << "  mass matrix: largest difference " << Format(m.mass_matrix_difference)
      << " of its largest entry\n";
  out << "  accelerations: largest difference " << Format(m.acceleration_difference)
      << " of the largest\n";
  return out.str();
}

}  // namespace marlo::apps
