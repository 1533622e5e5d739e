#pragma once
#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace marlo::systems {

//                 +--------------+
//  state [2n] --> |              |
//  (q, v)         | PdController | --> effort [n] = saturate(kp (q_d - q) + kd (v_d - v))
//  desired [2n]-->|  (period h)  |
//  (q_d, v_d)     +--------------+
// A joint-space PD law sampled every `period` seconds and held in between
// (the effort is discrete state, so the block has no direct feedthrough, as
// a real controller one tick behind its sensors). |effort| <= limit.
class PdController final : public LeafSystem {
 public:
  PdController(std::string name, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
               const Eigen::VectorXd& effort_limit, double period);

 private:
  void Update(const Context& context, DiscreteValues* next) const;
  void CalcEffort(const Context& context, Eigen::VectorXd* effort) const;
  Eigen::VectorXd kp_, kd_, limit_;
};

}  // namespace marlo::systems
