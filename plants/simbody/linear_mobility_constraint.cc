#include "plants/simbody/internal/linear_mobility_constraint.h"

#include <stdexcept>

namespace marlo::plants::simbody_internal {

using SimTK::Array_;
using SimTK::ConstrainedBodyIndex;
using SimTK::ConstrainedQIndex;
using SimTK::ConstrainedUIndex;
using SimTK::Real;
using SimTK::SpatialVec;

LinearMobilityConstraint::LinearMobilityConstraint(
    SimTK::SimbodyMatterSubsystem& matter, Level level,
    const std::vector<SimTK::MobilizedBodyIndex>& mobilizers,
    std::vector<LinearMobilityEquation> equations)
    : Implementation(matter, level == Level::kPosition ? static_cast<int>(equations.size()) : 0,
                     level == Level::kVelocity ? static_cast<int>(equations.size()) : 0, 0),
      equations_(std::move(equations)) {
  // Constrained mobilizer k gets ConstrainedQIndex/ConstrainedUIndex k: each
  // has exactly one coordinate and one speed.
  for (SimTK::MobilizedBodyIndex m : mobilizers) {
    const SimTK::MobilizedBody& body = matter.getMobilizedBody(m);
    addConstrainedMobilizer(body);
  }
}

void LinearMobilityConstraint::calcPositionErrors(
    const SimTK::State&, const Array_<SimTK::Transform, ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& q, Array_<Real>& perr) const {
  Evaluate(q, perr);
}
void LinearMobilityConstraint::calcPositionDotErrors(
    const SimTK::State&, const Array_<SpatialVec, ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& qdot, Array_<Real>& pverr) const {
  Evaluate(qdot, pverr);
}
void LinearMobilityConstraint::calcPositionDotDotErrors(
    const SimTK::State&, const Array_<SpatialVec, ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedQIndex>& qdotdot, Array_<Real>& paerr) const {
  Evaluate(qdotdot, paerr);
}
void LinearMobilityConstraint::addInPositionConstraintForces(
    const SimTK::State&, const Array_<Real>& multipliers, Array_<SpatialVec, ConstrainedBodyIndex>&,
    Array_<Real, ConstrainedQIndex>& q_forces) const {
  AddForces(multipliers, q_forces);
}
void LinearMobilityConstraint::calcVelocityErrors(const SimTK::State&,
                                                  const Array_<SpatialVec, ConstrainedBodyIndex>&,
                                                  const Array_<Real, ConstrainedUIndex>& u,
                                                  Array_<Real>& verr) const {
  Evaluate(u, verr);
}
void LinearMobilityConstraint::calcVelocityDotErrors(
    const SimTK::State&, const Array_<SpatialVec, ConstrainedBodyIndex>&,
    const Array_<Real, ConstrainedUIndex>& udot, Array_<Real>& vaerr) const {
  Evaluate(udot, vaerr);
}
void LinearMobilityConstraint::addInVelocityConstraintForces(
    const SimTK::State&, const Array_<Real>& multipliers, Array_<SpatialVec, ConstrainedBodyIndex>&,
    Array_<Real, ConstrainedUIndex>& mobility_forces) const {
  AddForces(multipliers, mobility_forces);
}

}  // namespace marlo::plants::simbody_internal
