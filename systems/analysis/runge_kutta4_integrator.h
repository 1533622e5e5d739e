#pragma once
// The classical fixed-step fourth-order Runge-Kutta method.

#include "systems/analysis/integrator.h"

namespace marlo::systems {

class RungeKutta4Integrator final : public Integrator {
 public:
  explicit RungeKutta4Integrator(double step_size);
  std::string name() const override { return "rk4"; }
  double Step(const DerivativeFunction& f, double t, Eigen::VectorXd* x, double max_dt) override;
  double step_size() const { return step_size_; }

 private:
  double step_size_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace marlo::systems
