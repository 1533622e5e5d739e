#pragma once
// Internal to plants/simbody: MARLO on a terrain with the joint-space
// dynamics of plants/tree/tree_multibody.h instead of Simbody
// (MarloPlantOptions::engine = kJointSpace). MarloMultibody validates the
// inputs and keeps the bookkeeping (revisions, message counter); this holds
// the physics: the same model, contact law (foot_contact_law.h), joint stops
// and applied forces as the Simbody engine, integrated by the fixed-step
// semi-explicit Euler Simbody's SemiExplicitEulerIntegrator takes (or a
// fixed-step classical Runge-Kutta for the energy tests). A plain C++17
// header, no Simbody.

#include <Eigen/Core>
#include <array>
#include <memory>

#include "plants/model/robot_description.h"
#include "plants/simbody/internal/foot_contact_law.h"
#include "plants/simbody/internal/terrain_surface.h"
#include "plants/simbody/marlo_multibody.h"
#include "plants/simbody/marlo_plant_options.h"
#include "plants/tree/tree_multibody.h"

namespace marlo::plants::simbody_internal {

class MarloJointSpaceEngine {
 public:
  // Everything that evolves: copied into MarloPlantState.
  struct State {
    double time = 0;
    Eigen::VectorXd q, u;
    std::array<ContactAnchor, 2> anchors{};                  // [LegIndex]
    std::array<double, systems::kNumMotors> joint_torque{};  // held, joint side
    Eigen::Vector3d push = Eigen::Vector3d::Zero();          // held, world, at the torso COM
  };

  // Throws std::invalid_argument for options this engine does not run with.
  MarloJointSpaceEngine(const RobotDescription& robot, const MarloPlantOptions& options,
                        std::shared_ptr<const TerrainSurface> terrain);

  // The pose is already checked (finite, planar where it must be); the loops
  // close by construction.
  void SetPose(const MarloPose& pose, double time);
  // Joint-side torques on the motors (already saturated and geared) and the
  // push, held over dt.
  void Advance(double dt, const std::array<double, systems::kNumMotors>& joint_torque,
               const Eigen::Vector3d& push);

  const State& state() const { return state_; }
  void set_state(const State& state);

  systems::MarloSensorMessage Sensors() const;
  MarloGroundTruth GroundTruth() const;

  long steps() const { return steps_; }
  long evaluations() const { return evaluations_; }

 private:
  struct Foot {
    int body = 0;
    Eigen::Vector3d station = Eigen::Vector3d::Zero();
    double radius = 0;
  };
  struct LinkFrame {
    int body = 0;
    Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();
  };
  LinkFrame Frame(const std::string& link) const;
  // Positions and velocities of (q, u), the contact forces and the held
  // inputs applied: ready for tree_.Accelerations().
  void Load(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
            std::array<FootContactState, 2>* contacts) const;
  const Eigen::VectorXd& Derivative(const Eigen::VectorXd& q, const Eigen::VectorXd& u) const;
  void Normalize(Eigen::VectorXd* q) const;
  void StepSemiExplicitEuler(double h);
  void StepRungeKutta4(double h);
  Eigen::Vector3d LinkPoint(const LinkFrame& frame, const Eigen::Vector3d& point) const;

  MarloPlantOptions options_;
  std::shared_ptr<const TerrainSurface> terrain_;
  mutable TreeMultibody tree_;
  State state_;
  std::array<int, systems::kNumMotors> motor_u_{};  // -1: welded (planar hips)
  std::array<int, systems::kNumMotors> motor_q_{};
  LinkFrame torso_;
  Eigen::Vector3d torso_com_ = Eigen::Vector3d::Zero();  // the torso link's, in its body
  std::array<Foot, 2> feet_{};                           // [LegIndex]
  std::array<LinkFrame, 2> shin_{};                      // hip hinge = shin frame origin
  struct LoopFrames {
    LinkFrame link1, link2;
    Eigen::Vector3d point1, point2;
  };
  std::vector<LoopFrames> loops_;
  long steps_ = 0;
  mutable long evaluations_ = 0;
  mutable Eigen::VectorXd k1_, k2_, k3_, k4_, qdot_, q_tmp_, u_tmp_;
};

}  // namespace marlo::plants::simbody_internal
