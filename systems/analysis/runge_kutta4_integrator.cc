#include "systems/analysis/runge_kutta4_integrator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace marlo::systems {

RungeKutta4Integrator::RungeKutta4Integrator(double step_size) : step_size_(step_size) {
  if (!(step_size > 0) || !std::isfinite(step_size)) {
    throw std::invalid_argument("RungeKutta4Integrator: step size must be positive, got " +
                                std::to_string(step_size));
  }
}

double RungeKutta4Integrator::Step(const DerivativeFunction& f, double t, Eigen::VectorXd* x,
                                   double max_dt) {
  const double h = std::min(step_size_, max_dt);
  f(t, *x, &k1_);
  tmp_ = *x + 0.5 * h * k1_;
  f(t + 0.5 * h, tmp_, &k2_);
  tmp_ = *x + 0.5 * h * k2_;
  f(t + 0.5 * h, tmp_, &k3_);
  tmp_ = *x + h * k3_;
  f(t + h, tmp_, &k4_);
  *x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  return h;
}

}  // namespace marlo::systems
