#pragma once
// Every number that shapes the simulated MARLO: plant period, integrator,
// terrain contact. Plain data, no Simbody; Validate() rejects what the plant
// cannot run with and says which field and why.

#include <string>

#include "plants/model/multibody_options.h"

namespace marlo::plants {

enum class ContactModel {
  // A force element of the plant's own: Hunt-Crossley normal force of each
  // foot sphere against Terrain::Height/Normal, Coulomb friction with true
  // sticking (an elastic anchor that slips at mu N). Any terrain.
  kPenaltyTerrain,
  // Simbody's CompliantContactSubsystem, sphere on half-space (Hunt-Crossley
  // and Simbody's Stribeck friction). Only for flat or uniformly sloped
  // terrain; kept for comparison (docs/plant.md).
  kSimbodyHalfSpace,
};

struct ContactParameters {
  ContactModel model = ContactModel::kPenaltyTerrain;
  // Hunt-Crossley: f_n = k d^1.5 (1 + 1.5 c ddot). k = 2e6 N/m^1.5 sinks a
  // foot carrying half of MARLO's weight (about 260 N) by 2.5 mm.
  double stiffness = 2e6;    // N/m^1.5
  double dissipation = 1.5;  // s/m
  double friction = 0.6;     // Coulomb coefficient (static = dynamic)
  // Below this sliding speed friction is a smooth function of velocity (the
  // regularization used when a contact starts, and Simbody's Stribeck curve).
  double transition_velocity = 0.05;  // m/s
  // The sticking anchor of kPenaltyTerrain: a tangential spring-damper that
  // holds a planted foot and slips once it would exceed mu f_n.
  double tangential_stiffness = 5e4;  // N/m
  double tangential_damping = 2e3;    // N s/m
  // kPenaltyTerrain: the torsional (spin) friction of the sphere's contact
  // patch, a Hertz circle of radius a = sqrt(R d) under a pressure
  // p ~ sqrt(1 - r^2/a^2): Coulomb friction on it resists spinning about the
  // normal with at most (3 pi / 16) mu f_n a. Without it the contact is a
  // point that lets the robot turn freely about a stance foot
  // (docs/plant.md). Below spin_transition_rate the torque is a smooth
  // function of the spin rate, as the tangential force of a new contact is.
  bool spin_friction = true;
  double spin_transition_rate = 0.05;  // rad/s
};

enum class IntegratorKind {
  kSemiExplicitEuler2,  // Simbody's error-controlled semi-explicit Euler
  kRungeKutta3,
  kRungeKuttaMerson,   // 4th order, error controlled: the accurate reference
  kCPodes,             // BDF with Newton iterations (implicit)
  kExplicitEuler,      // fixed step = max_step (for measurements only)
  kSemiExplicitEuler,  // fixed step = max_step, first order, symplectic (default)
  kRungeKutta4,        // fixed step = max_step, classical 4th order (joint-space engine only)
};

// Which dynamics code computes the plant (docs/plant.md). Both build the same
// model from the same description and options, share the contact law and
// agree to rounding (tests/plants/simbody/joint_space_engine_test.cc).
enum class PlantEngine {
  // Simbody: the tree plus constraints for the loops and the rotors; every
  // integrator and both contact models. The reference.
  kSimbody,
  // The project's own joint-space dynamics (plants/tree/tree_multibody.h):
  // loops and rotors eliminated, so no constraints; fixed-step integrators
  // (kSemiExplicitEuler, kRungeKutta4), the penalty contact and parallelogram
  // loops only. About 20 times faster than Simbody here (default).
  kJointSpace,
};

struct MarloPlantOptions {
  bool planar = false;  // sagittal plane; roll, yaw, lateral position, hip abduction at 0
  PlantEngine engine = PlantEngine::kJointSpace;
  double period = 1e-3;  // s, the sampled plant's update period (0.5 or 1 ms)
  IntegratorKind integrator = IntegratorKind::kSemiExplicitEuler;
  double accuracy = 1e-3;              // integrator relative accuracy
  double constraint_tolerance = 1e-9;  // loop closure, m
  double max_step = 0;                 // s; 0 = the period
  ContactParameters contact;
  bool contact_enabled = true;  // false: no terrain (free flight, energy tests)
  bool joint_limits = true;
  bool rotor_inertia = true;
  // Both exact; the couplers are cheaper (docs/plant.md).
  LoopClosureModel loops = LoopClosureModel::kParallelogramCouplers;
  double gravity = 9.81;
  // Test fixture: holds the torso upright (its axes the world's) by torque
  // alone, never force: Simbody's ConstantOrientation (pitch held at zero in
  // the planar plant); the joint-space engine's root then only translates.
  // A pose's torso orientation is ignored (Simbody projects it away).
  bool torso_orientation_fixture = false;

  // Throws std::invalid_argument naming the field, the value and what is
  // allowed.
  void Validate() const;
};

std::string ToString(IntegratorKind kind);
std::string ToString(ContactModel model);
std::string ToString(PlantEngine engine);

}  // namespace marlo::plants
