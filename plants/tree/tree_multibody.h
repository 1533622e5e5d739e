#pragma once
// TreeMultibody: the rigid-body dynamics of a RobotDescription in its
// independent joint coordinates, with no physics engine behind it. The second
// dynamics code path of the MARLO plant (MarloPlantOptions::engine,
// docs/plant.md): the same model the Simbody builder makes
// (plants/simbody/internal/simbody_model.h) from the same description and
// MultibodyOptions, with its loops eliminated instead of constrained.
//
//   TreeMultibody tree(description, {options});
//   tree.SetState(q, u);                       // kinematics of (q, u)
//   tree.AddBodyForce(body, point, force);     // contact, pushes (world)
//   tree.AddGeneralizedForce(index, tau);      // motor torques
//   const Eigen::VectorXd& udot = tree.Accelerations();
//
// The model:
// - Links joined by fixed or locked joints are one body; each rotor of a
//   geared actuator is a body of its own spinning on its housing at N qdot
//   (kinetic energy 1/2 J (w_housing . axis + N qdot)^2), its mass and axial
//   inertia carved out of the housing as Simbody's builder does.
// - A parallelogram <loop> (plants/model/parallelogram_loop.h) makes its two
//   lower hinges linear functions of the two upper ones: those hinges are not
//   coordinates here, so the loop closes exactly (no constraint, no drift).
// - Every tree velocity is then a constant linear map T of the independent
//   ones, so M = T^T M_tree T and the bias is T^T of the tree's: M_tree by
//   the composite-rigid-body algorithm, the bias (Coriolis, gravity, applied
//   body forces) by recursive Newton-Euler, both over spatial vectors in body
//   coordinates (Featherstone, Rigid Body Dynamics Algorithms, 2008).
// - Joint range limits and damping as Simbody's MobilityLinearStop and
//   MobilityLinearDamper (same law, same MultibodyOptions numbers).
//
// Coordinates, root first, then the independent joints in description order:
//   floating root:  q = (position (3), quaternion w x y z (4), joints)
//                   u = (angular velocity (3), origin velocity (3), joints),
//                   both in world axes (Simbody's Free mobilizer's u)
//   sagittal root:  q = (x, z, pitch about +y, joints), u = their rates
//   welded root:    q = joints, u = their rates
// With `root_orientation_fixed` the root's rotational coordinates are left
// out: the root only translates, keeping the orientation set by
// SetFixedRootOrientation (a torque-only fixture: it applies no force).
//
// Not supported (the constructor throws, naming the element): loops that are
// not parallelograms, LoopClosureModel other than kParallelogramCouplers,
// floating or planar joints below the root.
//
// A stateful evaluator: SetState computes positions and velocities once;
// the queries read them. Nothing allocates after construction.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "plants/model/multibody_options.h"
#include "plants/model/robot_description.h"

namespace marlo::plants {

struct TreeMultibodyOptions {
  MultibodyOptions multibody;
  bool root_orientation_fixed = false;
};

class TreeMultibody {
 public:
  // Throws std::invalid_argument naming the element it cannot represent.
  TreeMultibody(const RobotDescription& robot, const TreeMultibodyOptions& options);

  int num_positions() const { return nq_; }
  int num_velocities() const { return nu_; }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  // Coordinates of the root (see the header comment), before the joints'.
  int root_positions() const { return root_nq_; }
  int root_velocities() const { return root_nu_; }
  bool floating_root() const { return floating_; }

  // Whether `joint` is one of the coordinates (mobile, not locked, not made
  // dependent by a loop), and its index in q and u.
  bool IsCoordinate(const std::string& joint) const;
  int PositionIndex(const std::string& joint) const;  // throws std::out_of_range
  int VelocityIndex(const std::string& joint) const;

  // The body a link belongs to and the link frame's pose in that body.
  int BodyOfLink(const std::string& link) const;  // throws std::out_of_range
  const Eigen::Isometry3d& LinkInBody(const std::string& link) const;
  double BodyMass(int body) const { return bodies_[body].mass; }
  // The centre of mass of a body in its frame.
  Eigen::Vector3d BodyCenterOfMass(int body) const;
  double TotalMass() const { return total_mass_; }

  // With root_orientation_fixed: the orientation the root keeps.
  void SetFixedRootOrientation(const Eigen::Matrix3d& world_from_root);

  // Positions and velocities of every body for (q, u); clears the applied
  // forces. q's quaternion is used as given (normalize it first). Loading the
  // state it already holds costs nothing (the mass matrix and its
  // factorization are kept while q stays).
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& u);

  // Queries on the current state (world frame).
  const Eigen::Matrix3d& BodyRotation(int body) const { return cache_[body].R; }
  const Eigen::Vector3d& BodyOrigin(int body) const { return cache_[body].p; }
  Eigen::Vector3d PointPosition(int body, const Eigen::Vector3d& station) const;
  Eigen::Vector3d PointVelocity(int body, const Eigen::Vector3d& station) const;
  Eigen::Vector3d AngularVelocity(int body) const;
  Eigen::Vector3d CenterOfMass() const;
  Eigen::Vector3d CenterOfMassVelocity() const;
  double KineticEnergy() const;
  // Gravity (zero at z = 0) plus the joint-limit springs.
  double PotentialEnergy() const;

  // Forces for the next Accelerations(), cleared by SetState: a force and a
  // torque on a body, the force acting at a world point; a generalized force
  // on coordinate `index` of u.
  void AddBodyForce(int body, const Eigen::Vector3d& point, const Eigen::Vector3d& force,
                    const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());
  void AddGeneralizedForce(int index, double force) { applied_(index) += force; }

  // udot under gravity, joint limits and damping and the applied forces, in
  // u's convention (the floating root's rates are world-axis derivatives).
  const Eigen::VectorXd& Accelerations();
  // After Accelerations(): a point's acceleration in the world (m/s^2).
  Eigen::Vector3d PointAcceleration(int body, const Eigen::Vector3d& station) const;

  // The independent joints' mass matrix (u's convention for the joints; the
  // floating root's rows in body axes) at the current state.
  const Eigen::MatrixXd& MassMatrix();

  // The time derivative of q for the velocities u at positions q.
  void PositionDerivative(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                          Eigen::VectorXd* qdot) const;

 private:
  enum class Kind { kFloating, kRevolute, kPrismatic };
  struct Body {
    int parent = -1;  // -1: the world
    Kind kind = Kind::kRevolute;
    Eigen::Matrix3d R_pj = Eigen::Matrix3d::Identity();  // joint frame in the parent body
    Eigen::Vector3d p_pj = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the joint (= child) frame
    double mass = 0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // m c, body frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the body origin
    int tree_index = 0;  // its velocity in the tree vector (floating: first of 6)
    bool rotor = false;  // its angle plays no role (it is round): held at zero
  };
  struct Spatial {
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  };
  struct Cache {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // world from body
    Eigen::Vector3d p = Eigen::Vector3d::Zero();      // body origin, world
    Eigen::Matrix3d E = Eigen::Matrix3d::Identity();  // body from parent
    Eigen::Vector3d r = Eigen::Vector3d::Zero();      // body origin in the parent, parent axes
    Spatial velocity;                                 // body axes, at the origin
    Spatial acceleration;                             // body axes, at the origin
    Spatial force;                                    // (moment, force) body axes
    Spatial external;                                 // applied (moment, force), body axes
    double m = 0;                                     // composite inertia (CRBA)
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  };
  struct Limit {
    double lower = 0, upper = 0;
    bool has_range = false;
    double damping = 0;
    int tree_index = 0;
  };

  void Build(const RobotDescription& robot);
  void ForwardPass(bool with_gravity, const Eigen::VectorXd* tree_acceleration);
  void Bias();
  void CompositeInertia();

  TreeMultibodyOptions options_;
  std::vector<Body> bodies_;
  std::vector<Limit> limits_;
  std::vector<std::pair<std::string, int>> link_body_;  // link name -> body
  std::vector<Eigen::Isometry3d> link_in_body_;
  std::vector<std::pair<std::string, int>> coordinate_;  // joint name -> index in u (joints part)
  double total_mass_ = 0;
  bool floating_ = false;
  int root_nq_ = 0, root_nu_ = 0;
  int nq_ = 0, nu_ = 0, nt_ = 0;
  int root_body_ = -1;  // the body of the root link (-1 when welded)
  // Tree velocities = T * (u with the floating root in body axes), T's
  // sparse rows: (column, coefficient). Rows of rotors carry their gear
  // ratio; q's joints map with the same rows.
  std::vector<std::vector<std::pair<int, double>>> T_rows_;

  // Working storage.
  std::vector<Cache> cache_;
  Eigen::VectorXd qt_, ut_;     // tree positions (1-dof bodies) and velocities
  Eigen::VectorXd u_body_;      // u with the floating root in body axes
  Eigen::VectorXd applied_;     // generalized forces on u
  Eigen::VectorXd tree_force_;  // joint limits, damping (tree)
  Eigen::VectorXd bias_tree_;   // C(q, u) - external, tree
  Eigen::VectorXd rhs_;         // reduced
  Eigen::VectorXd udot_body_, udot_, utdot_;
  Eigen::MatrixXd M_tree_, MT_, M_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  // The last state's kinematics and mass matrix stay valid until q or u
  // change.
  Eigen::VectorXd q_last_, u_last_;
  bool mass_valid_ = false;
  double gravity_ = 9.81;
};

}  // namespace marlo::plants
