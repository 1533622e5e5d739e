#pragma once
// Dormand-Prince 5(4): an explicit Runge-Kutta pair with error control.
// `accuracy` is both the relative and the absolute tolerance of each state
// element per step: err_i / (accuracy * (1 + |x_i|)) <= 1.

#include "systems/analysis/integrator.h"

namespace marlo::systems {

// The Butcher tableau of Dormand and Prince (1980).
namespace dormand_prince {
inline constexpr double kC[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
inline constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
inline constexpr double kB5[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784,
                                  11.0 / 84,  0};
inline constexpr double kB4[7] = {
    5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200, 187.0 / 2100, 1.0 / 40};
}  // namespace dormand_prince

// One Dormand-Prince 5(4) step of size h from (t, x) for any Eigen vector
// type (fixed-size ones stay on the stack): returns the fifth-order
// solution and, when `error` is given, its difference from the fourth-order
// one. `derivative(t, x)` returns x'.
template <class Vector, class Derivative>
Vector DormandPrinceStep(const Derivative& derivative, double t, const Vector& x, double h,
                         Vector* error = nullptr) {
  using namespace dormand_prince;
  Vector k[7];
  k[0] = derivative(t, x);
  for (int stage = 1; stage < 7; ++stage) {
    Vector xs = x;
    for (int j = 0; j < stage; ++j) {
      if (kA[stage][j] != 0) xs += (h * kA[stage][j]) * k[j];
    }
    k[stage] = derivative(t + kC[stage] * h, xs);
  }
  Vector x5 = x;
  for (int j = 0; j < 7; ++j) {
    if (kB5[j] != 0) x5 += (h * kB5[j]) * k[j];
  }
  if (error) {
    *error = Vector::Zero(x.size());
    for (int j = 0; j < 7; ++j) *error += (h * (kB5[j] - kB4[j])) * k[j];
  }
  return x5;
}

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
  Eigen::VectorXd x5_, err_;
};

}  // namespace marlo::systems
