#pragma once
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//        +-------------+
//  u --> | PassThrough | --> y = u
//        +-------------+
class PassThrough final : public LeafSystem {
 public:
  PassThrough(std::string name, int size);

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

}  // namespace marlo::systems
