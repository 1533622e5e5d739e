#include "systems/analysis/integrator.h"

namespace marlo::systems {

void Integrator::IntegrateTo(const DerivativeFunction& f, double t, Eigen::VectorXd* x,
                             double t_end) {
  while (t < t_end) {
    const double remaining = t_end - t;
    const double taken = Step(f, t, x, remaining);
    // Land exactly on t_end rather than a rounding error short of it.
    t = (taken >= remaining) ? t_end : t + taken;
  }
}

}  // namespace marlo::systems
