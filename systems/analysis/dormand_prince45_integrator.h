#pragma once
// Dormand-Prince 5(4): an explicit Runge-Kutta pair with error control.
// `accuracy` is both the relative and the absolute tolerance of each state
// element per step: err_i / (accuracy * (1 + |x_i|)) <= 1.

#include "systems/analysis/integrator.h"

namespace marlo::systems {

class DormandPrince45Integrator final : public Integrator {
 public:
  explicit DormandPrince45Integrator(double accuracy = 1e-6, double max_step_size = 0.1);
  std::string name() const override { return "dopri45"; }
  double Step(const DerivativeFunction& f, double t, Eigen::VectorXd* x, double max_dt) override;
  void Reset() override { next_step_ = 0; }
  double accuracy() const { return accuracy_; }

 private:
  double accuracy_;
  double max_step_size_;
  double next_step_ = 0;  // suggestion from the last accepted step; 0 = none
  Eigen::VectorXd k_[7], tmp_, x5_, err_;
};

}  // namespace marlo::systems
