#pragma once
// Internal to plants/simbody: linear constraints among one-coordinate
// mobilizers (pins, sliders), sum_j c_ij x_j = 0 per equation i, with x the
// coordinates q (holonomic) or the speeds u (nonholonomic). One Simbody
// constraint object carries all equations of its kind: Simbody's cost per
// acceleration grows with the number of constraint objects times the number
// of equations (it forms G M^-1 G^T column by column, evaluating every
// constraint each time), and its generic couplers go through a Function of
// a Vector per evaluation; this writes the few nonzero entries directly.

#include <Simbody.h>

#include <vector>

namespace marlo::plants::simbody_internal {

struct LinearMobilityEquation {
  std::vector<int> mobilizer;  // indices into the constraint's mobilizer list
  std::vector<double> coefficient;
};

class LinearMobilityConstraint : public SimTK::Constraint::Custom::Implementation {
 public:
  enum class Level { kPosition, kVelocity };
  LinearMobilityConstraint(SimTK::SimbodyMatterSubsystem& matter, Level level,
                           const std::vector<SimTK::MobilizedBodyIndex>& mobilizers,
                           std::vector<LinearMobilityEquation> equations);
  Implementation* clone() const override { return new LinearMobilityConstraint(*this); }

  // Holonomic (Level::kPosition).
  void calcPositionErrors(const SimTK::State&,
                          const SimTK::Array_<SimTK::Transform, SimTK::ConstrainedBodyIndex>&,
                          const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& q,
                          SimTK::Array_<SimTK::Real>& perr) const override;
  void calcPositionDotErrors(const SimTK::State&,
                             const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                             const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& qdot,
                             SimTK::Array_<SimTK::Real>& pverr) const override;
  void calcPositionDotDotErrors(
      const SimTK::State&, const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
      const SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& qdotdot,
      SimTK::Array_<SimTK::Real>& paerr) const override;
  void addInPositionConstraintForces(
      const SimTK::State&, const SimTK::Array_<SimTK::Real>& multipliers,
      SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
      SimTK::Array_<SimTK::Real, SimTK::ConstrainedQIndex>& q_forces) const override;

  // Nonholonomic (Level::kVelocity).
  void calcVelocityErrors(const SimTK::State&,
                          const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                          const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& u,
                          SimTK::Array_<SimTK::Real>& verr) const override;
  void calcVelocityDotErrors(const SimTK::State&,
                             const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                             const SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& udot,
                             SimTK::Array_<SimTK::Real>& vaerr) const override;
  void addInVelocityConstraintForces(
      const SimTK::State&, const SimTK::Array_<SimTK::Real>& multipliers,
      SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
      SimTK::Array_<SimTK::Real, SimTK::ConstrainedUIndex>& mobility_forces) const override;

 private:
  template <class Array>
  void Evaluate(const Array& x, SimTK::Array_<SimTK::Real>& err) const {
    for (std::size_t i = 0; i < equations_.size(); ++i) {
      double sum = 0;
      const LinearMobilityEquation& e = equations_[i];
      for (std::size_t k = 0; k < e.mobilizer.size(); ++k)
        sum += e.coefficient[k] * x[typename Array::index_type(e.mobilizer[k])];
      err[static_cast<unsigned>(i)] = sum;
    }
  }
  template <class Array>
  void AddForces(const SimTK::Array_<SimTK::Real>& multipliers, Array& forces) const {
    for (std::size_t i = 0; i < equations_.size(); ++i) {
      const LinearMobilityEquation& e = equations_[i];
      for (std::size_t k = 0; k < e.mobilizer.size(); ++k)
        forces[typename Array::index_type(e.mobilizer[k])] +=
            e.coefficient[k] * multipliers[static_cast<unsigned>(i)];
    }
  }

  std::vector<LinearMobilityEquation> equations_;
};

}  // namespace marlo::plants::simbody_internal
