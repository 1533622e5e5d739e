#pragma once
#include <vector>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//  u0 --> +-------------+
//  u1 --> | Multiplexer | --> y = [u0; u1; ...]
//  ...    +-------------+
class Multiplexer final : public LeafSystem {
 public:
  Multiplexer(std::string name, std::vector<int> input_sizes,
              std::vector<std::string> element_names = {});

 private:
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;
};

//        +---------------+ --> y0
//  u --> | Demultiplexer | --> y1   (consecutive slices of u)
//        +---------------+ --> ...
class Demultiplexer final : public LeafSystem {
 public:
  Demultiplexer(std::string name, std::vector<int> output_sizes);

 private:
  std::vector<int> offsets_;
};

}  // namespace marlo::systems
