#pragma once
// Integrators of x' = f(t, x) used by the Simulator for continuous state.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace marlo::systems {

using DerivativeFunction =
    std::function<void(double t, const Eigen::VectorXd& x, Eigen::VectorXd* xdot)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // Advances (t, *x) by one step of at most `max_dt` (> 0) and returns the
  // step actually taken (> 0). Error-controlled integrators retry rejected
  // steps internally.
  virtual double Step(const DerivativeFunction& f, double t, Eigen::VectorXd* x, double max_dt) = 0;
  // Integrates from t to exactly t_end (used to localize witness crossings).
  void IntegrateTo(const DerivativeFunction& f, double t, Eigen::VectorXd* x, double t_end);
  // Forgets step-size history (after a discontinuity).
  virtual void Reset() {}
  int num_rejected_steps() const { return rejected_steps_; }

 protected:
  int rejected_steps_ = 0;
};

}  // namespace marlo::systems
