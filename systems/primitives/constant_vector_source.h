#pragma once
#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//            +-----------------+
//            | ConstantVector  |--> y (size of value)
//            |     Source      |
//            +-----------------+
// Outputs a constant; the value is a numeric parameter, so a context can
// change it without rebuilding the diagram.
class ConstantVectorSource final : public LeafSystem {
 public:
  ConstantVectorSource(std::string name, const Eigen::VectorXd& value,
                       std::vector<std::string> element_names = {});
  void SetValue(Context* context, const Eigen::VectorXd& value) const;

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace marlo::systems
