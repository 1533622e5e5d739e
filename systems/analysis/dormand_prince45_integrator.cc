#include "systems/analysis/dormand_prince45_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace marlo::systems {

DormandPrince45Integrator::DormandPrince45Integrator(double accuracy, double max_step_size)
    : accuracy_(accuracy), max_step_size_(max_step_size) {
  if (!(accuracy > 0) || accuracy >= 1) {
    throw std::invalid_argument("DormandPrince45Integrator: accuracy must be in (0, 1), got " +
                                std::to_string(accuracy));
  }
  if (!(max_step_size > 0)) {
    throw std::invalid_argument("DormandPrince45Integrator: max step size must be positive, got " +
                                std::to_string(max_step_size));
  }
}

double DormandPrince45Integrator::Step(const DerivativeFunction& f, double t, Eigen::VectorXd* x,
                                       double max_dt) {
  double h = std::min({next_step_ > 0 ? next_step_ : 1e-3, max_step_size_, max_dt});
  for (int attempt = 0;; ++attempt) {
    x5_ = DormandPrinceStep(
        [&f](double time, const Eigen::VectorXd& state) {
          Eigen::VectorXd rate;
          f(time, state, &rate);
          return rate;
        },
        t, *x, h, &err_);
    double norm = 0;
    for (Eigen::Index i = 0; i < x->size(); ++i) {
      const double scale = accuracy_ * (1 + std::max(std::abs((*x)[i]), std::abs(x5_[i])));
      norm = std::max(norm, std::abs(err_[i]) / scale);
    }
    if (!std::isfinite(norm)) norm = 1e10;
    const double factor = norm == 0 ? 5.0 : std::clamp(0.9 * std::pow(norm, -0.2), 0.2, 5.0);
    if (norm <= 1 || h <= 1e-14) {
      *x = x5_;
      next_step_ = std::min(h * factor, max_step_size_);
      return h;
    }
    ++rejected_steps_;
    h *= factor;
    if (attempt > 200) {
      throw std::runtime_error("DormandPrince45Integrator: step size underflow at t = " +
                               std::to_string(t));
    }
  }
}

}  // namespace marlo::systems
