#pragma once
// How a RobotDescription becomes a multibody system: what holds the root,
// which joints are frozen, how loops close and whether rotors spin. Plain data,
// no Simbody.

#include <string>
#include <vector>

namespace marlo::plants {

// How the root link is attached to the world.
enum class RootMobility {
  kWelded,          // fixed to the world (a pendulum's base)
  kFloating,        // six degrees of freedom: quaternion + position
  kSagittalPlanar,  // x, z and pitch about world +y only (the planar MARLO)
};

// How a <loop> closure is enforced. Both are exact; they differ in cost.
enum class LoopClosureModel {
  // A point of link2 kept on the line through link1's point along the loop
  // axis: two point-in-plane equations per loop. Right for planar loops, where
  // a ball joint would be redundant.
  kPointInPlane,
  // Three equations (a ball joint); only for loops that are not planar.
  kBall,
  // For a loop that is a planar parallelogram (two hinge pairs hanging from
  // one body, all axes parallel, opposite sides equal; MARLO's legs): the
  // exact linear relations between its hinge angles (e.g. four-bar hinge =
  // q_B - q_A), two equations per loop on joint coordinates, which Simbody
  // evaluates far more cheaply than point-in-plane equations. The builder
  // checks the parallelogram numerically and throws if the loop is not one.
  // The relations are enforced on the speeds (which keeps them on the
  // angles, docs/plant.md), so the initial angles must already satisfy them
  // (MarloMultibody::SetPose does it in closed form; the Assembler cannot).
  kParallelogramCouplers,
};

struct MultibodyOptions {
  RootMobility root = RootMobility::kWelded;
  // Joints held at exactly zero: built as welds, so they cost nothing.
  std::vector<std::string> locked_joints;
  LoopClosureModel loops = LoopClosureModel::kPointInPlane;
  // Spin the rotor of every <actuator> with rotor_inertia > 0 as a body of
  // its own (kinetic energy 1/2 J_m (w_housing + N qdot)^2, exact).
  bool rotor_inertia = true;
  double gravity = 9.81;  // m/s^2, along world -z
  // Joint range limits as stiff one-sided springs (Hunt-Crossley-like stops).
  bool joint_limits = true;
  double joint_limit_stiffness = 2e4;    // N m/rad
  double joint_limit_dissipation = 1.0;  // s/rad

  // Throws std::invalid_argument naming the field for a value out of range.
  void Validate() const;
};

}  // namespace marlo::plants
