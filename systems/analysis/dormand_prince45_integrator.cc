#include "systems/analysis/dormand_prince45_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace marlo::systems {
namespace {

// Butcher tableau of Dormand and Prince (1980).
constexpr double c[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
constexpr double a[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr double b5[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0};
constexpr double b4[7] = {5179.0 / 57600, 0,       7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
                          187.0 / 2100,   1.0 / 40};

}  // namespace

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
    f(t, *x, &k_[0]);
    for (int stage = 1; stage < 7; ++stage) {
      tmp_ = *x;
      for (int j = 0; j < stage; ++j) {
        if (a[stage][j] != 0) tmp_ += (h * a[stage][j]) * k_[j];
      }
      f(t + c[stage] * h, tmp_, &k_[stage]);
    }
    x5_ = *x;
    err_ = Eigen::VectorXd::Zero(x->size());
    for (int j = 0; j < 7; ++j) {
      if (b5[j] != 0) x5_ += (h * b5[j]) * k_[j];
      err_ += (h * (b5[j] - b4[j])) * k_[j];
    }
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
