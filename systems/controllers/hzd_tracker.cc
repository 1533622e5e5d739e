#include "systems/controllers/hzd_tracker.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gait/bezier.h"

namespace marlo::systems {
namespace {

constexpr std::array<const char*, 5> kJointNames = {"theta", "qLA_st", "qLA_sw", "qKA_st",
                                                    "qKA_sw"};

}  // namespace

HzdTracker::HzdTracker(std::shared_ptr<const plants::PlanarRigidModel> model,
                       const HzdTrackerConfig& config, std::string name)
    : LeafSystem(std::move(name)), model_(std::move(model)), config_(config) {
  if (!model_) throw std::invalid_argument("HzdTracker '" + get_name() + "': null rigid model");
  if (!(config.step_duration > 0) || !(config.leg_torque_limit > 0) ||
      !(config.hip_torque_limit > 0) || !(config.leg_gear_ratio > 0) ||
      !(config.hip_gear_ratio > 0)) {
    throw std::invalid_argument("HzdTracker '" + get_name() +
                                "': step duration, torque limits and gear ratios must be positive");
  }
  // Past T these move the targets; a NaN or a negative value would turn the
  // swing leg the wrong way or make every torque NaN.
  if (!(config.swing_extension_rate >= 0) || !std::isfinite(config.swing_extension_rate) ||
      !(config.swing_retraction_rate >= 0) || !std::isfinite(config.swing_retraction_rate) ||
      !(config.swing_retraction_max >= 0)) {
    throw std::invalid_argument(
        "HzdTracker '" + get_name() +
        "': swing_extension_rate and swing_retraction_rate must be finite and >= 0 and "
        "swing_retraction_max >= 0, got " +
        std::to_string(config.swing_extension_rate) + ", " +
        std::to_string(config.swing_retraction_rate) + ", " +
        std::to_string(config.swing_retraction_max));
  }
  if (!std::isfinite(config.heading_gain) || !(config.heading_max_offset >= 0) ||
      !(config.heading_speed_gate > 0) || !std::isfinite(config.heading_max_offset)) {
    throw std::invalid_argument("HzdTracker '" + get_name() +
                                "': heading_gain must be finite, heading_max_offset finite and "
                                ">= 0 and heading_speed_gate > 0, got " +
                                std::to_string(config.heading_gain) + ", " +
                                std::to_string(config.heading_max_offset) + ", " +
                                std::to_string(config.heading_speed_gate));
  }
  if (config.free_joint < 0 || config.free_joint > 4) {
    throw std::invalid_argument("HzdTracker '" + get_name() +
                                "': free_joint must be in 0..4, got " +
                                std::to_string(config.free_joint));
  }
  std::vector<std::string> error_names;
  for (int j = 0, k = 0; j < 5; ++j) {
    if (j == config.free_joint) continue;
    enforced_[k++] = j;
    error_names.push_back(std::string("y_") + kJointNames[j]);
  }
  DeclareAbstractInputPort<ControlState>("control_state");
  DeclareAbstractInputPort<TrackerCommand>("tracker_command");
  std::vector<std::string> motor_names(kMotorNames.begin(), kMotorNames.end());
  DeclareAbstractOutputPort<LawOutput>("law", LawOutput{}, &HzdTracker::CalcLaw);
  DeclareVectorOutputPort("motor_torque", kNumMotors, &HzdTracker::CalcTorque,
                          DirectFeedthrough::All(), motor_names);
  DeclareVectorOutputPort("tracking_error", 4, &HzdTracker::CalcError, DirectFeedthrough::All(),
                          error_names);
}

double HzdTracker::HeadingOffset(const ControlState& state, const TrackerCommand& command,
                                 double speed_error) const {
  const double s = std::clamp(state.time_in_step / config_.step_duration, 0.0, 1.0);
  const gait::BezierCoefficients basis = gait::BernsteinBasis(s);
  const double left_swing = state.stance_leg == kRightLeg ? 1.0 : -1.0;
  const double error = std::remainder(state.torso_yaw - command.heading, 2 * M_PI);
  // A positive leg angle swings the foot backward: turning left (error < 0)
  // wants the left foot further ahead, i.e. a negative offset on left swing.
  const double offset = std::clamp(left_swing * config_.heading_gain * error,
                                   -config_.heading_max_offset, config_.heading_max_offset);
  const double yield = std::max(0.0, 1.0 - std::abs(speed_error) / config_.heading_speed_gate);
  return yield * offset * (basis[4] + basis[5]);
}

void HzdTracker::Compute(const ControlState& state, const TrackerCommand& command,
                         Eigen::Matrix<double, 6, 1>* torque, Eigen::Vector4d* error) const {
  torque->setZero();
  error->setZero();
  if (!state.valid || command.mode == ControllerMode::kZero) return;
  const double leg_limit = config_.leg_torque_limit, hip_limit = config_.hip_torque_limit;
  if (command.mode == ControllerMode::kDamping) {
    for (int m = 0; m < kNumMotors; ++m) {
      const bool hip = m == kRightHip || m == kLeftHip;
      (*torque)[m] = std::clamp(-config_.damping * state.motor_velocity[m],
                                hip ? -hip_limit : -leg_limit, hip ? hip_limit : leg_limit);
    }
    return;
  }

  gait::BezierGait gait;
  gait.alpha = command.alpha;
  gait.step_duration = config_.step_duration;
  gait::JointSample desired = gait.Evaluate(state.time_in_step);
  double speed_error = 0;  // hip velocity minus the nominal gait's, m/s
  if (config_.foot_placement_gain != 0 || config_.heading_gain != 0) {
    speed_error = state.hip_velocity - model_->HipVelocity(desired.q, desired.qdot).x();
  }
  if (config_.foot_placement_gain != 0) {
    const double s = std::clamp(state.time_in_step / config_.step_duration, 0.0, 1.0);
    const gait::BezierCoefficients basis = gait::BernsteinBasis(s);
    const double offset =
        std::clamp(-config_.foot_placement_gain * speed_error, -config_.foot_placement_max_offset,
                   config_.foot_placement_max_offset);
    desired.q[gait::kSwingLegAngle] += offset * (basis[4] + basis[5]);
  }
  if (config_.heading_gain != 0) {
    desired.q[gait::kSwingLegAngle] += HeadingOffset(state, command, speed_error);
  }
  const double late = state.time_in_step - config_.step_duration;
  if (config_.swing_retraction_rate != 0 && late > 0) {
    // A positive leg angle swings the foot backward (docs/rigid-model.md);
    // backward is against the hip's motion.
    const double direction = state.hip_velocity >= 0 ? 1.0 : -1.0;
    const double retraction = config_.swing_retraction_rate * late;
    if (retraction < config_.swing_retraction_max) {
      desired.q[gait::kSwingLegAngle] += direction * retraction;
      desired.qdot[gait::kSwingLegAngle] += direction * config_.swing_retraction_rate;
    } else {
      desired.q[gait::kSwingLegAngle] += direction * config_.swing_retraction_max;
    }
  }
  if (config_.swing_extension_rate != 0 && late > 0) {
    const double knee = desired.q[gait::kSwingKneeAngle] - config_.swing_extension_rate * late;
    if (knee > config_.knee_min) {
      desired.q[gait::kSwingKneeAngle] = knee;
      desired.qdot[gait::kSwingKneeAngle] = -config_.swing_extension_rate;
    } else {
      desired.q[gait::kSwingKneeAngle] =
          std::min(config_.knee_min, desired.q[gait::kSwingKneeAngle]);
    }
  }
  Eigen::Vector4d y, dy, ddq_desired;
  for (int k = 0; k < 4; ++k) {
    const int j = enforced_[k];
    y[k] = state.q[j] - desired.q[j];
    dy[k] = state.dq[j] - desired.qdot[j];
    ddq_desired[k] = desired.qddot[j];
  }
  *error = y;

  const plants::PlanarVector q = state.q, dq = state.dq;
  const plants::SingleSupportDynamics dynamics = model_->SingleSupport(q, dq);
  const plants::PlanarInputMatrix& B = model_->InputMatrix();
  plants::MotorVector u;
  if (config_.law == HzdTrackerConfig::Law::kInputOutputLinearization) {
    // M ddq + bias = B u with ddq[enforced] = v: unknowns ddq[free] and u.
    const Eigen::Vector4d v = ddq_desired - config_.kp * y - config_.kd * dy;
    Eigen::Matrix<double, 5, 5> A;
    A.col(0) = -dynamics.mass.col(config_.free_joint);
    A.rightCols<4>() = B;
    plants::PlanarVector rhs = dynamics.bias;
    for (int k = 0; k < 4; ++k) rhs += dynamics.mass.col(enforced_[k]) * v[k];
    const plants::PlanarVector x = A.partialPivLu().solve(rhs);
    u = x.tail<4>();
  } else {
    // PD on the leg coordinates plus gravity feedforward; a torso-pitch
    // error is corrected through the stance leg angle (the hip pushes the
    // torso back the opposite way).
    plants::PlanarVector error5 = plants::PlanarVector::Zero(),
                         rate5 = plants::PlanarVector::Zero();
    for (int k = 0; k < 4; ++k) {
      error5[enforced_[k]] = y[k];
      rate5[enforced_[k]] = dy[k];
    }
    Eigen::Vector4d generalized = -config_.pd_kp * error5.tail<4>() -
                                  config_.pd_kd * rate5.tail<4>() + dynamics.gravity.tail<4>();
    generalized[0] += config_.pd_kp * error5[0] + config_.pd_kd * rate5[0];
    u = B.bottomRows<4>().partialPivLu().solve(generalized);
  }
  if (!u.allFinite()) u.setZero();

  const bool right_stance = state.stance_leg == kRightLeg;
  (*torque)[right_stance ? kRightMotorA : kLeftMotorA] = u[plants::planar_motor::kStanceA];
  (*torque)[right_stance ? kRightMotorB : kLeftMotorB] = u[plants::planar_motor::kStanceB];
  (*torque)[right_stance ? kLeftMotorA : kRightMotorA] = u[plants::planar_motor::kSwingA];
  (*torque)[right_stance ? kLeftMotorB : kRightMotorB] = u[plants::planar_motor::kSwingB];
  for (int hip : {kRightHip, kLeftHip}) {
    (*torque)[hip] =
        (-config_.hip_kp * state.motor_position[hip] - config_.hip_kd * state.motor_velocity[hip]) /
        config_.hip_gear_ratio;
  }
  for (int m = 0; m < kNumMotors; ++m) {
    const double limit = (m == kRightHip || m == kLeftHip) ? hip_limit : leg_limit;
    (*torque)[m] = std::clamp((*torque)[m], -limit, limit);
  }
}

// Both outputs come from one evaluation of the law per state: the torque is
// computed once and the error kept beside it, in a memoized output.
void HzdTracker::CalcLaw(const Context& context, LawOutput* out) const {
  Compute(get_input_port(0).Eval<ControlState>(context),
          get_input_port(1).Eval<TrackerCommand>(context), &out->torque, &out->error);
}

void HzdTracker::CalcTorque(const Context& context, Eigen::VectorXd* torque) const {
  *torque = GetOutputPort("law").Eval<LawOutput>(context).torque;
}

void HzdTracker::CalcError(const Context& context, Eigen::VectorXd* error) const {
  *error = GetOutputPort("law").Eval<LawOutput>(context).error;
}

}  // namespace marlo::systems
