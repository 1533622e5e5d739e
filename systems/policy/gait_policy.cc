#include "systems/policy/gait_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gait/bezier.h"
#include "gait/gait_library.h"
#include "learning/bilinear_interpolator.h"
#include "learning/interpolation_knots.h"
#include "learning/linear_interpolator.h"
#include "learning/policy_file.h"

namespace marlo::systems {
namespace {

std::vector<std::string> AlphaNameList() {
  const auto names = gait::AlphaNames();
  return {names.begin(), names.end()};
}

}  // namespace

std::shared_ptr<const learning::Regressor> InterpolateGaitLibrary(
    const std::filesystem::path& library) {
  const gait::GaitLibrary gaits = gait::LoadGaitLibrary(library);
  std::vector<const gait::GaitRecord*> periodic;
  std::vector<double> heights;
  for (const auto& record : gaits.records) {
    if (record.kind == gait::GaitKind::kPeriodic && record.status == "solved") {
      periodic.push_back(&record);
      heights.push_back(record.features.terrain_height);
    }
  }
  if (periodic.empty()) {
    throw std::invalid_argument(library.string() + ": no solved periodic gaits to interpolate");
  }
  const bool bilinear = learning::DistinctKnots(heights, 1e-6).size() > 1;
  const Eigen::Index n = static_cast<Eigen::Index>(periodic.size());
  Eigen::MatrixXd features(n, bilinear ? 2 : 1), outputs(n, gait::kAlphaSize);
  for (Eigen::Index i = 0; i < n; ++i) {
    features(i, 0) = periodic[i]->features.commanded_speed;
    if (bilinear) features(i, 1) = periodic[i]->features.terrain_height;
    outputs.row(i) = periodic[i]->alpha.transpose();
  }
  std::shared_ptr<learning::Regressor> regressor;
  if (bilinear) {
    regressor = std::make_shared<learning::BilinearInterpolator>("commanded_speed",
                                                                 "terrain_height", AlphaNameList());
  } else {
    regressor = std::make_shared<learning::LinearInterpolator>("commanded_speed", AlphaNameList());
  }
  try {
    regressor->Fit(features, outputs);
  } catch (const std::exception& e) {
    throw std::invalid_argument(library.string() + ": " + e.what());
  }
  return regressor;
}

std::shared_ptr<const learning::Regressor> LoadGaitPolicy(const std::filesystem::path& path) {
  if (path.extension() != ".json") return InterpolateGaitLibrary(path);
  return learning::ReadPolicyFile(path).regressor;
}

GaitPolicy::GaitPolicy(std::shared_ptr<const learning::Regressor> regressor,
                       const GaitPolicyConfig& config, std::string name,
                       std::shared_ptr<const learning::Regressor> fallback)
    : LeafSystem(std::move(name)), config_(config) {
  if (!(config_.max_speedup > 0) || !(config_.max_slowdown > 0)) {
    throw std::invalid_argument(
        "GaitPolicy '" + get_name() +
        "': max_speedup and max_slowdown must be positive (m/s per step), found " +
        std::to_string(config_.max_speedup) + " and " + std::to_string(config_.max_slowdown));
  }
  if (!regressor) throw std::invalid_argument("GaitPolicy '" + get_name() + "': null regressor");
  primary_ = Check(std::move(regressor), "regressor");
  if (fallback) fallback_ = Check(std::move(fallback), "fallback regressor");
  DeclareAbstractInputPort<ControlState>("control_state");
  DeclareAbstractInputPort<OperatorCommand>("command");
  DeclareAbstractInputPort<TerrainEstimate>("terrain", /*optional=*/true);
  DeclareVectorOutputPort("alpha", gait::kAlphaSize, &GaitPolicy::CalcAlpha,
                          DirectFeedthrough::All(), AlphaNameList());
  DeclareAbstractOutputPort<PolicyStatus>("policy_status", PolicyStatus{}, &GaitPolicy::CalcStatus,
                                          DirectFeedthrough::All());
}

GaitPolicy::Inputs GaitPolicy::Check(std::shared_ptr<const learning::Regressor> regressor,
                                     const std::string& role) const {
  if (regressor->output_names() != AlphaNameList()) {
    throw std::invalid_argument("GaitPolicy '" + get_name() + "': the " + role + "'s " +
                                std::to_string(regressor->num_outputs()) +
                                " outputs are not the 30 alpha coefficients alpha_theta_0 .. "
                                "alpha_qKA_sw_5 in order");
  }
  Inputs inputs;
  for (const std::string& feature : regressor->feature_names()) {
    if (feature == "stance_leg_angle")
      inputs.features.push_back(Feature::kStanceLegAngle);
    else if (feature == "stance_leg_rate")
      inputs.features.push_back(Feature::kStanceLegRate);
    else if (feature == "previous_step_speed")
      inputs.features.push_back(Feature::kPreviousSpeed);
    else if (feature == "commanded_speed")
      inputs.features.push_back(Feature::kCommandedSpeed);
    else if (feature == "terrain_height")
      inputs.features.push_back(Feature::kTerrainHeight);
    else {
      throw std::invalid_argument("GaitPolicy '" + get_name() + "': the " + role +
                                  " has an unknown feature '" + feature +
                                  "' (known: stance_leg_angle, stance_leg_rate, "
                                  "previous_step_speed, commanded_speed, terrain_height)");
    }
    if (inputs.features.back() == Feature::kPreviousSpeed) inputs.sees_previous_speed = true;
  }
  inputs.regressor = std::move(regressor);
  return inputs;
}

double GaitPolicy::RegulatedSpeed(double previous_speed, double target_speed) const {
  const double widest = std::max(config_.max_speedup, config_.max_slowdown);
  const double change =
      std::clamp(config_.speed_regulation_gain * (target_speed - previous_speed), -widest, widest);
  // Speeding up: the gait would be faster than the walk (in either
  // direction, so a reversal through zero counts once past it).
  const bool speeding_up = std::abs(previous_speed + change) > std::abs(previous_speed);
  const double limit = speeding_up ? config_.max_speedup : config_.max_slowdown;
  return previous_speed + std::clamp(change, -limit, limit);
}

PolicyStatus GaitPolicy::Features(const ControlState& state, const OperatorCommand& command,
                                  const TerrainEstimate* terrain) const {
  PolicyStatus status = FeaturesFor(primary_, state, command, terrain);
  if (status.clamped && fallback_.regressor) {
    const PolicyStatus fallback = FeaturesFor(fallback_, state, command, terrain);
    status.features = fallback.features;
    status.fallback = true;
  }
  return status;
}

PolicyStatus GaitPolicy::FeaturesFor(const Inputs& inputs, const ControlState& state,
                                     const OperatorCommand& command,
                                     const TerrainEstimate* terrain) const {
  const std::vector<Feature>& features = inputs.features;
  const learning::Regressor& regressor = *inputs.regressor;
  PolicyStatus status;
  status.features.resize(static_cast<Eigen::Index>(features.size()));
  // Before the first touchdown no step has been measured: unless the
  // estimator knows the speed of the walk it starts in, the walk is taken to
  // start on the commanded speed's gait.
  const double previous_speed =
      state.previous_step_speed_known ? state.previous_step_speed : command.target_speed;
  for (std::size_t i = 0; i < features.size(); ++i) {
    double value = 0;
    switch (features[i]) {
      case Feature::kStanceLegAngle:
        value = state.stance_leg_angle_at_start;
        break;
      case Feature::kStanceLegRate:
        value = state.stance_leg_rate_at_start;
        break;
      case Feature::kPreviousSpeed:
        value = previous_speed;
        break;
      case Feature::kCommandedSpeed:
        value = inputs.sees_previous_speed ? command.target_speed
                                           : RegulatedSpeed(previous_speed, command.target_speed);
        break;
      case Feature::kTerrainHeight:
        value = terrain ? terrain->step_height : 0.0;
        break;
    }
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double lo = regressor.feature_min()[k], hi = regressor.feature_max()[k];
    if (!std::isfinite(value)) value = 0.5 * (lo + hi);
    if (value < lo || value > hi) {
      status.clamped = true;
      status.clamped_features +=
          (status.clamped_features.empty() ? "" : ",") + regressor.feature_names()[i];
      value = std::clamp(value, lo, hi);
    }
    status.features[k] = value;
  }
  return status;
}

void GaitPolicy::CalcStatus(const Context& context, PolicyStatus* status) const {
  const auto& terrain_port = GetInputPort("terrain");
  *status = Features(
      GetInputPort("control_state").Eval<ControlState>(context),
      GetInputPort("command").Eval<OperatorCommand>(context),
      terrain_port.HasValue(context) ? &terrain_port.Eval<TerrainEstimate>(context) : nullptr);
}

void GaitPolicy::CalcAlpha(const Context& context, Eigen::VectorXd* alpha) const {
  const PolicyStatus& status = GetOutputPort("policy_status").Eval<PolicyStatus>(context);
  (status.fallback ? fallback_ : primary_).regressor->Predict(status.features, *alpha);
}

}  // namespace marlo::systems
