#include "gait/gait_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marlo::gait {
namespace {

// Scales that bring each constraint to O(1) for the optimizer.
constexpr double kForceScale = 300.0;  // N
constexpr double kLengthScale = 0.1;   // m
constexpr double kRateScale = 1.0;     // m/s

const StepSample& MidStepSample(const std::vector<StepSample>& samples, double step_duration) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (std::abs(samples[k].t - 0.5 * step_duration) <
        std::abs(samples[best].t - 0.5 * step_duration)) {
      best = k;
    }
  }
  return samples[best];
}

}  // namespace

double TerrainUnderSwingFoot(double t, double step_duration, double terrain_height) {
  // At an edge the foot is over the edge's corner, the higher tread: with the
  // optimizer's nodes on the edges this keeps the foot from cutting the
  // corner between two nodes.
  const double edge_tolerance = 1e-9 * step_duration;
  if (std::abs(t - 0.25 * step_duration) < edge_tolerance) return std::max(-terrain_height, 0.0);
  if (std::abs(t - 0.75 * step_duration) < edge_tolerance) return std::max(0.0, terrain_height);
  if (t < 0.25 * step_duration) return -terrain_height;
  if (t < 0.75 * step_duration) return 0.0;
  return terrain_height;
}

ConstraintMargins EvaluateMargins(const std::vector<StepSample>& samples,
                                  const plants::ImpactResult& impact, double step_duration,
                                  const StepTargets& targets, const GaitLimits& limits) {
  ConstraintMargins m;
  m.fill(std::numeric_limits<double>::infinity());
  const double h = targets.terrain_height;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const StepSample& s = samples[k];
    m[kMarginTorque] = std::min(m[kMarginTorque], limits.motor_torque - s.u.cwiseAbs().maxCoeff());
    const double fn = s.ground_force.y();
    const double ratio =
        fn > 0 ? std::abs(s.ground_force.x()) / fn : std::numeric_limits<double>::infinity();
    m[kMarginFriction] = std::min(m[kMarginFriction], limits.friction_coefficient - ratio);
    m[kMarginNormalForce] = std::min(m[kMarginNormalForce], fn - limits.min_normal_force);
    for (int knee : {kStanceKneeAngle, kSwingKneeAngle}) {
      m[kMarginKnee] = std::min(m[kMarginKnee],
                                std::min(s.q[knee] - limits.knee_min, limits.knee_max - s.q[knee]));
    }
    m[kMarginTorsoPitch] =
        std::min(m[kMarginTorsoPitch], limits.torso_pitch_max - std::abs(s.q[kTheta]));
    if (k > 0 && k + 1 < samples.size()) {
      m[kMarginSwingFootTerrain] =
          std::min(m[kMarginSwingFootTerrain],
                   s.swing_foot.y() - TerrainUnderSwingFoot(s.t, step_duration, h));
    }
  }
  m[kMarginClearance] = MidStepSample(samples, step_duration).swing_foot.y() - std::max(0.0, h) -
                        limits.min_clearance;
  m[kMarginImpactImpulse] = limits.max_impact_impulse - impact.impulse.norm();
  m[kMarginImpactFriction] =
      impact.impulse.y() > 0
          ? limits.friction_coefficient - std::abs(impact.impulse.x()) / impact.impulse.y()
          : -std::numeric_limits<double>::infinity();
  m[kMarginLiftOff] = impact.lift_off_velocity.y();
  const Eigen::Vector2d landing = samples.back().swing_foot;
  m[kMarginSpeed] =
      std::isnan(targets.speed)
          ? limits.equality_tolerance
          : limits.equality_tolerance - std::abs(landing.x() / step_duration - targets.speed);
  m[kMarginStepHeight] = limits.equality_tolerance - std::abs(landing.y() - h);
  if (targets.has_state) {
    const double residual = std::max((impact.q - targets.q_target).cwiseAbs().maxCoeff(),
                                     (impact.dq - targets.dq_target).cwiseAbs().maxCoeff());
    m[kMarginPeriodicity] = limits.equality_tolerance - residual;
  } else {
    m[kMarginPeriodicity] = limits.equality_tolerance;
  }
  // A NaN or an infinitely violated margin (a pulling ground force or
  // impulse: no friction cone holds) becomes the most negative finite
  // number, so that the failure log (JSON, no infinities) can hold the record.
  for (double& v : m) {
    if (std::isnan(v) || v == -std::numeric_limits<double>::infinity()) {
      v = std::numeric_limits<double>::lowest();
    }
  }
  return m;
}

namespace {
constexpr int kPerSample = 11;        // torques (8), friction cone (2), normal force
constexpr int kPerConfiguration = 6;  // knee bounds (4), torso pitch (2)
constexpr int kImpactCount = 4;       // impulse, impact friction cone (2), lift-off
}  // namespace

int InequalityCount(int sample_count, const InequalitySelection& selection) {
  const int configurations =
      sample_count - !selection.first_configuration - !selection.last_configuration;
  return sample_count * kPerSample + configurations * kPerConfiguration + (sample_count - 2) + 1 +
         (selection.impact ? kImpactCount : 0);
}

void AppendInequalities(const std::vector<StepSample>& samples, const plants::ImpactResult& impact,
                        double step_duration, double terrain_height, const GaitLimits& limits,
                        double backoff, std::vector<double>& g,
                        const InequalitySelection& selection) {
  const double torque = limits.motor_torque * (1 - backoff);
  const double mu = limits.friction_coefficient * (1 - backoff);
  const double fn_min = limits.min_normal_force * (1 + backoff);
  const double knee_pad = backoff * (limits.knee_max - limits.knee_min);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const StepSample& s = samples[k];
    for (int j = 0; j < 4; ++j) {
      g.push_back((s.u[j] - torque) / limits.motor_torque);
      g.push_back((-s.u[j] - torque) / limits.motor_torque);
    }
    const double ft = s.ground_force.x(), fn = s.ground_force.y();
    g.push_back((ft - mu * fn) / kForceScale);
    g.push_back((-ft - mu * fn) / kForceScale);
    g.push_back((fn_min - fn) / kForceScale);
    if ((k == 0 && !selection.first_configuration) ||
        (k + 1 == samples.size() && !selection.last_configuration)) {
      continue;
    }
    for (int knee : {kStanceKneeAngle, kSwingKneeAngle}) {
      g.push_back(limits.knee_min + knee_pad - s.q[knee]);
      g.push_back(s.q[knee] - (limits.knee_max - knee_pad));
    }
    const double pitch = limits.torso_pitch_max * (1 - backoff);
    g.push_back(s.q[kTheta] - pitch);
    g.push_back(-s.q[kTheta] - pitch);
  }
  for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
    const StepSample& s = samples[k];
    // backoff * 0.1 m (1 mm at 1 %): room for the swing foot's motion between
    // the nodes.
    g.push_back((TerrainUnderSwingFoot(s.t, step_duration, terrain_height) + backoff * 0.1 -
                 s.swing_foot.y()) /
                kLengthScale);
  }
  const StepSample& mid = MidStepSample(samples, step_duration);
  g.push_back(
      (std::max(0.0, terrain_height) + limits.min_clearance * (1 + backoff) - mid.swing_foot.y()) /
      kLengthScale);
  if (!selection.impact) return;
  g.push_back((impact.impulse.norm() - limits.max_impact_impulse * (1 - backoff)) /
              limits.max_impact_impulse);
  g.push_back((impact.impulse.x() - mu * impact.impulse.y()) / limits.max_impact_impulse);
  g.push_back((-impact.impulse.x() - mu * impact.impulse.y()) / limits.max_impact_impulse);
  g.push_back((backoff * 0.1 - impact.lift_off_velocity.y()) / kRateScale);
}

}  // namespace marlo::gait
