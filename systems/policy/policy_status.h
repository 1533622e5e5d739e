#pragma once
// What a GaitPolicy decided for a step, beside its alpha: the features it fed
// its regressor and whether they were inside the trained range. The
// GaitSupervisor latches it with the step's alpha (SupervisorStatus).

#include <Eigen/Core>
#include <string>

namespace marlo::systems {

struct PolicyStatus {
  Eigen::VectorXd features;      // as fed to the regressor that chose (after clamping)
  bool clamped = false;          // some feature was outside the primary's trained range
  std::string clamped_features;  // their names
  bool fallback = false;         // so the fallback regressor chose alpha
};

}  // namespace marlo::systems
