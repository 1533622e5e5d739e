#pragma once
// GaitPolicy: the features of the coming step -> alpha, the 30 Bezier
// coefficients of its virtual constraints (order: gait/bezier.h).
//
//                     +------------+
//  control_state ---> |            | ---> alpha [30]
//  command ---------> | GaitPolicy | ---> policy_status (PolicyStatus)
//  terrain ---------> |            |
//  (optional)         +------------+
//
// The policy is a learning::Regressor loaded from a policy file
// (marlo-gait-policy JSON) or built from a gait library (interpolation of its
// solved periodic gaits: linear in speed when the library has one terrain
// height, bilinear in speed and terrain height otherwise). A regressor whose
// outputs are not the 30 alpha names, or whose features are not among the
// known names, is refused. Features outside the trained range are clamped
// to it, and the status says so.
//
// An optional fallback regressor (say the speed policy behind a transition
// policy) chooses alpha for a step whose features lie outside the primary's
// trained range, where the primary would only extrapolate from its clamped
// edge: a 200 N push backward leaves the robot walking backward faster than
// any transition gait starts (docs/learning.md). The fallback's own features
// are computed and clamped the same way; the status says which one chose.
//
// Known feature names: stance_leg_angle, stance_leg_rate (at the step's
// start), previous_step_speed, commanded_speed, terrain_height. When the
// regressor does not see previous_step_speed (the interpolated libraries),
// speed is regulated through the commanded_speed feature:
//   commanded_speed = v_prev + clamp(k (v_cmd - v_prev), -dv, dv),
// k = speed_regulation_gain, dv = max_speedup where |commanded_speed| would
// exceed |v_prev| and max_slowdown otherwise (the change first bounded by
// the larger of the two), so the policy picks the gait
// between the present and the target speed, not far from the speed the
// robot walks at.

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "learning/regressor.h"
#include "systems/estimators/control_state.h"
#include "systems/estimators/terrain_estimator.h"
#include "systems/framework/leaf_system.h"
#include "systems/policy/policy_status.h"

namespace marlo::systems {

struct GaitPolicyConfig {
  double speed_regulation_gain = 1.0;
  // m/s per step, speeding up and slowing down (or reversing). A periodic
  // gait far from the robot's speed does not suit
  // its state: from standing, the 1.0 m/s gait puts the swing foot 0.35 m
  // ahead and the robot takes seconds to fall onto it (docs/walking-controller.md).
  double max_speedup = std::numeric_limits<double>::infinity();
  double max_slowdown = std::numeric_limits<double>::infinity();
};

// Loads a policy file (.json) or a gait library; throws naming the file.
std::shared_ptr<const learning::Regressor> LoadGaitPolicy(const std::filesystem::path& path);
// The interpolation policy of a gait library's solved periodic gaits.
std::shared_ptr<const learning::Regressor> InterpolateGaitLibrary(
    const std::filesystem::path& library);

class GaitPolicy final : public LeafSystem {
 public:
  // `fallback` may be null (no fallback: features are clamped).
  GaitPolicy(std::shared_ptr<const learning::Regressor> regressor,
             const GaitPolicyConfig& config = {}, std::string name = "policy",
             std::shared_ptr<const learning::Regressor> fallback = nullptr);
  const learning::Regressor& regressor() const { return *primary_.regressor; }
  const learning::Regressor* fallback() const { return fallback_.regressor.get(); }

  // The regressor's input for a control state, command and terrain estimate.
  PolicyStatus Features(const ControlState& state, const OperatorCommand& command,
                        const TerrainEstimate* terrain) const;
  // The speed feature of a policy that does not see the previous step's
  // speed (the regulation above).
  double RegulatedSpeed(double previous_speed, double target_speed) const;

 private:
  enum class Feature {
    kStanceLegAngle,
    kStanceLegRate,
    kPreviousSpeed,
    kCommandedSpeed,
    kTerrainHeight
  };
  // A regressor and what its features are.
  struct Inputs {
    std::shared_ptr<const learning::Regressor> regressor;
    std::vector<Feature> features;
    bool sees_previous_speed = false;
  };
  Inputs Check(std::shared_ptr<const learning::Regressor> regressor, const std::string& role) const;
  // Fills features, clamped and clamped_features for one regressor.
  PolicyStatus FeaturesFor(const Inputs& inputs, const ControlState& state,
                           const OperatorCommand& command, const TerrainEstimate* terrain) const;
  void CalcAlpha(const Context& context, Eigen::VectorXd* alpha) const;
  void CalcStatus(const Context& context, PolicyStatus* status) const;

  GaitPolicyConfig config_;
  Inputs primary_;
  Inputs fallback_;  // regressor null: none
};

}  // namespace marlo::systems
