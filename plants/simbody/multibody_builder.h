#pragma once
// MultibodyModel: any tree RobotDescription plus its loop closures as a
// Simbody multibody system, with one working state. Not MARLO-specific: the
// tests load a double pendulum through it, and the MARLO plant is built by the
// same builder (plants/simbody/internal/simbody_model.h).
//
// Coordinates are addressed by URDF joint name; a revolute joint's angle is
// the URDF joint angle (right-handed about its axis, zero at the URDF pose).
// Rotor bodies and loop constraints are part of the dynamics but not of the
// joint list.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plants/model/multibody_options.h"
#include "plants/model/robot_description.h"

namespace marlo::plants {

namespace simbody_internal {
struct SimbodyModel;
}

class MultibodyModel {
 public:
  explicit MultibodyModel(const RobotDescription& robot, const MultibodyOptions& options = {});
  ~MultibodyModel();
  MultibodyModel(MultibodyModel&&) noexcept;
  MultibodyModel& operator=(MultibodyModel&&) noexcept;

  // Mobile joints (not fixed, not locked), in description order.
  const std::vector<std::string>& joint_names() const;
  int num_positions() const;   // all of the system's q, incl. root and rotors
  int num_velocities() const;  // all of the system's u
  int num_loop_equations() const;

  void SetJointPosition(const std::string& joint, double q);
  void SetJointVelocity(const std::string& joint, double u);
  double JointPosition(const std::string& joint) const;
  double JointVelocity(const std::string& joint) const;
  // Index of the joint's u in the system's velocity vector.
  int VelocityIndex(const std::string& joint) const;
  // Root link pose in the world (floating or planar root; throws otherwise).
  void SetRootPose(const Eigen::Isometry3d& world_from_root);
  // Root velocity: angular and the linear velocity of the root frame's
  // origin, both in world axes (floating root; a planar root keeps only its
  // in-plane part).
  void SetRootVelocity(const Eigen::Vector3d& angular, const Eigen::Vector3d& linear);

  // Adjusts the coordinates not listed in `keep` (and not the root) so the
  // loop constraints hold to `tolerance`, then the velocities; returns the
  // remaining constraint error (m). Throws std::runtime_error if it fails,
  // std::logic_error with LoopClosureModel::kParallelogramCouplers.
  double AssembleLoops(const std::vector<std::string>& keep, double tolerance = 1e-10);
  double LoopConstraintError() const;

  // The system mass matrix (num_velocities square, constraints not applied).
  Eigen::MatrixXd MassMatrix() const;
  // Generalized accelerations udot under gravity, the constraints and the
  // given generalized forces (by joint name, N m or N; others zero).
  Eigen::VectorXd Accelerations(const std::map<std::string, double>& joint_forces = {}) const;

  double TotalMass() const;
  Eigen::Vector3d CenterOfMass() const;  // world frame
  double KineticEnergy() const;
  double PotentialEnergy() const;  // gravity (+ joint-limit springs), zero at z = 0
  Eigen::Isometry3d LinkPose(const std::string& link) const;  // world from link
  Eigen::Vector3d PointPosition(const std::string& link, const Eigen::Vector3d& point) const;

  // For the other .cc files of plants/simbody only.
  simbody_internal::SimbodyModel& internal();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marlo::plants
