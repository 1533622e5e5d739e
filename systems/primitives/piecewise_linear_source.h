#pragma once
#include <Eigen/Core>
#include <vector>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +-----------------------+
//        | PiecewiseLinearSource | --> y(t)
//        +-----------------------+
// Linear interpolation between breakpoints (times strictly increasing);
// held constant before the first and after the last. `hold` = true makes it
// piecewise constant (each value held until the next breakpoint), the shape
// of a commanded-speed profile.
class PiecewiseLinearSource final : public LeafSystem {
 public:
  PiecewiseLinearSource(std::string name, std::vector<double> times,
                        std::vector<Eigen::VectorXd> values, bool hold = false);
  Eigen::VectorXd ValueAt(double t) const;

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> values_;
  bool hold_;
};

}  // namespace marlo::systems
