#include "plants/simbody/marlo_plant_options.h"

#include <cmath>
#include <stdexcept>

namespace marlo::plants {
namespace {

void Require(bool ok, const std::string& field, const std::string& expected, double found) {
  if (!ok)
    throw std::invalid_argument("MarloPlantOptions." + field + ": expected " + expected +
                                ", found " + std::to_string(found));
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void MarloPlantOptions::Validate() const {
  // The plant advances one period per update, and Simbody's explicit
  // integrators need at least one step per period: longer periods would let
  // the held torques act too long, shorter ones only cost time.
  Require(Finite(period) && period >= 1e-4 && period <= 2e-3, "period",
          "a value in [1e-4, 2e-3] s (0.5 or 1 ms is usual)", period);
  Require(Finite(accuracy) && accuracy > 0 && accuracy <= 0.1, "accuracy", "a value in (0, 0.1]",
          accuracy);
  Require(Finite(constraint_tolerance) && constraint_tolerance > 0 && constraint_tolerance <= 1e-4,
          "constraint_tolerance", "a value in (0, 1e-4] m", constraint_tolerance);
  Require(Finite(max_step) && max_step >= 0 && max_step <= period, "max_step",
          "0 (= the period) or a value in (0, period]", max_step);
  Require(Finite(gravity) && gravity >= 0, "gravity", "a finite value >= 0 m/s^2", gravity);
  Require(Finite(contact.stiffness) && contact.stiffness > 0, "contact.stiffness",
          "a finite value > 0 N/m^1.5", contact.stiffness);
  Require(Finite(contact.dissipation) && contact.dissipation >= 0, "contact.dissipation",
          "a finite value >= 0 s/m", contact.dissipation);
  Require(Finite(contact.friction) && contact.friction >= 0 && contact.friction <= 5,
          "contact.friction", "a value in [0, 5]", contact.friction);
  Require(Finite(contact.transition_velocity) && contact.transition_velocity > 0,
          "contact.transition_velocity", "a finite value > 0 m/s", contact.transition_velocity);
  Require(Finite(contact.tangential_stiffness) && contact.tangential_stiffness > 0,
          "contact.tangential_stiffness", "a finite value > 0 N/m", contact.tangential_stiffness);
  Require(Finite(contact.tangential_damping) && contact.tangential_damping >= 0,
          "contact.tangential_damping", "a finite value >= 0 N s/m", contact.tangential_damping);
  if (engine == PlantEngine::kJointSpace) {
    if (integrator != IntegratorKind::kSemiExplicitEuler &&
        integrator != IntegratorKind::kRungeKutta4)
      throw std::invalid_argument(
          "MarloPlantOptions.integrator: the joint-space engine integrates with "
          "semi_explicit_euler or runge_kutta4 (fixed steps), found " +
          ToString(integrator));
    if (contact_enabled && contact.model != ContactModel::kPenaltyTerrain)
      throw std::invalid_argument(
          "MarloPlantOptions.contact.model: the joint-space engine has only the penalty terrain "
          "contact, found " +
          ToString(contact.model));
    if (loops != LoopClosureModel::kParallelogramCouplers)
      throw std::invalid_argument(
          "MarloPlantOptions.loops: the joint-space engine closes MARLO's loops as "
          "parallelograms only (kParallelogramCouplers)");
  }
  if (engine == PlantEngine::kSimbody && integrator == IntegratorKind::kRungeKutta4)
    throw std::invalid_argument(
        "MarloPlantOptions.integrator: RungeKutta4 is the joint-space engine's "
        "(engine = kJointSpace); Simbody's error-controlled integrators are the others");
  Require(Finite(contact.spin_transition_rate) && contact.spin_transition_rate > 0,
          "contact.spin_transition_rate", "a finite value > 0 rad/s", contact.spin_transition_rate);
}

std::string ToString(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kSemiExplicitEuler2:
      return "SemiExplicitEuler2";
    case IntegratorKind::kRungeKutta3:
      return "RungeKutta3";
    case IntegratorKind::kRungeKuttaMerson:
      return "RungeKuttaMerson";
    case IntegratorKind::kCPodes:
      return "CPodes";
    case IntegratorKind::kExplicitEuler:
      return "ExplicitEuler";
    case IntegratorKind::kSemiExplicitEuler:
      return "SemiExplicitEuler";
    case IntegratorKind::kRungeKutta4:
      return "RungeKutta4";
  }
  return "unknown";
}

std::string ToString(ContactModel model) {
  switch (model) {
    case ContactModel::kPenaltyTerrain:
      return "penalty_terrain";
    case ContactModel::kSimbodyHalfSpace:
      return "simbody_half_space";
  }
  return "unknown";
}

std::string ToString(PlantEngine engine) {
  switch (engine) {
    case PlantEngine::kSimbody:
      return "simbody";
    case PlantEngine::kJointSpace:
      return "joint_space";
  }
  return "unknown";
}

}  // namespace marlo::plants
