#include "systems/estimators/state_estimator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plants/rigid/planar_rigid_model.h"

namespace marlo::systems {
namespace {

bool AllFinite(const MarloSensorMessage& m) {
  for (double v : m.motor_position)
    if (!std::isfinite(v)) return false;
  for (double v : m.motor_velocity)
    if (!std::isfinite(v)) return false;
  for (double v : m.imu_orientation)
    if (!std::isfinite(v)) return false;
  for (double v : m.imu_angular_velocity)
    if (!std::isfinite(v)) return false;
  for (double v : m.leg_force)
    if (!std::isfinite(v)) return false;
  return std::isfinite(m.time);
}

// Leg angle and knee angle of one leg from its motor angles.
struct LegCoordinates {
  double angle, knee, angle_rate, knee_rate;
};

LegCoordinates Leg(const MarloSensorMessage& m, int leg) {
  const int a = leg == kRightLeg ? kRightMotorA : kLeftMotorA;
  const int b = leg == kRightLeg ? kRightMotorB : kLeftMotorB;
  return {
      0.5 * (m.motor_position[a] + m.motor_position[b]), m.motor_position[b] - m.motor_position[a],
      0.5 * (m.motor_velocity[a] + m.motor_velocity[b]), m.motor_velocity[b] - m.motor_velocity[a]};
}

}  // namespace

StateEstimator::StateEstimator(const StateEstimatorConfig& config, std::string name,
                               std::shared_ptr<const plants::PlanarRigidModel> impact_model)
    : LeafSystem(std::move(name)), config_(config), impact_model_(std::move(impact_model)) {
  if (config.pre_impact_ticks < 0 || config.pre_impact_ticks > kMaxPreImpactTicks) {
    throw std::invalid_argument(
        "StateEstimator '" + get_name() + "': pre_impact_ticks must be in [0, " +
        std::to_string(kMaxPreImpactTicks) + "], found " + std::to_string(config.pre_impact_ticks));
  }
  if (!(config.period > 0) || !(config.step_duration > 0) || !(config.touchdown_force > 0) ||
      config.touchdown_samples < 1 || !(config.upper_segment > 0) || !(config.lower_segment > 0)) {
    throw std::invalid_argument("StateEstimator '" + get_name() +
                                "': period, step duration, touchdown force, touchdown samples "
                                "and segment lengths must be positive");
  }
  DeclareAbstractInputPort<MarloSensorMessage>("sensors");
  DeclareAbstractState(Memory{});
  DeclareAbstractOutputPort<ControlState>("control_state", ControlState{},
                                          &StateEstimator::CalcControlState,
                                          DirectFeedthrough::None());
  DeclarePeriodicUnrestrictedUpdateEvent(config.period, 0, Bind(&StateEstimator::Update));
}

Eigen::Vector2d StateEstimator::FootRelativeToHip(double theta, double leg_angle,
                                                  double knee_angle) const {
  // Motor angles relative to the torso, then absolute; e(phi) = (-sin, -cos).
  const double a = theta + leg_angle - 0.5 * knee_angle;
  const double b = theta + leg_angle + 0.5 * knee_angle;
  return config_.upper_segment * Eigen::Vector2d(-std::sin(b), -std::cos(b)) +
         config_.lower_segment * Eigen::Vector2d(-std::sin(a), -std::cos(a));
}

void StateEstimator::Update(const Context& context, State* next) const {
  const MarloSensorMessage& m = get_input_port(0).Eval<MarloSensorMessage>(context);
  const Memory& old = context.get_abstract_state<Memory>(0);
  Memory memory = old;
  ControlState& s = memory.state;

  if (!AllFinite(m)) {
    s.valid = false;
    s.fault = "non-finite value in port 'sensors' (sequence " + std::to_string(m.sequence) + ")";
    next->get_mutable_abstract_state<Memory>(0) = std::move(memory);
    return;
  }
  const bool first = !old.seen_message;
  memory.stale_ticks = (!first && m.sequence == old.last_sequence) ? old.stale_ticks + 1 : 0;
  memory.seen_message = true;
  memory.last_sequence = m.sequence;

  // Torso attitude: remove the heading, then pitch about +y and roll about +x.
  const Eigen::Quaterniond orientation(m.imu_orientation[0], m.imu_orientation[1],
                                       m.imu_orientation[2], m.imu_orientation[3]);
  const Eigen::Matrix3d R = orientation.normalized().toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector3d up = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * R.col(2);
  const double pitch = std::atan2(up.x(), up.z());
  const double roll = std::atan2(-up.y(), std::hypot(up.x(), up.z()));

  const LegCoordinates legs[2] = {Leg(m, kRightLeg), Leg(m, kLeftLeg)};
  if (first) {
    // Start on the leg that carries more weight.
    s.stance_leg = m.leg_force[kLeftLeg] > m.leg_force[kRightLeg] ? kLeftLeg : kRightLeg;
    s.step_start_time = m.time;
  }
  auto fill = [&](int stance) {
    const LegCoordinates& st = legs[stance];
    const LegCoordinates& sw = legs[1 - stance];
    s.q << pitch, st.angle, sw.angle, st.knee, sw.knee;
    s.dq << m.imu_angular_velocity[1], st.angle_rate, sw.angle_rate, st.knee_rate, sw.knee_rate;
    s.stance_foot = FootRelativeToHip(pitch, st.angle, st.knee);
    s.swing_foot = FootRelativeToHip(pitch, sw.angle, sw.knee);
    // Hip velocity relative to the stance foot by differentiating the foot
    // position through its angles (the foot is at rest).
    const double h = 1e-6;
    const Eigen::Vector2d ahead = FootRelativeToHip(
        pitch + h * s.dq[0], st.angle + h * st.angle_rate, st.knee + h * st.knee_rate);
    s.hip_velocity = -(ahead.x() - s.stance_foot.x()) / h;
  };
  fill(s.stance_leg);
  s.valid = true;
  s.fault.clear();
  s.sequence = m.sequence;
  s.time = m.time;
  s.motor_position = m.motor_position;
  s.motor_velocity = m.motor_velocity;
  s.torso_roll = roll;
  // The heading counts from where the robot stood at the first message, so
  // a target heading of 0 keeps it walking the way it faced.
  if (first) memory.yaw_origin = yaw;
  s.torso_yaw = std::remainder(yaw - memory.yaw_origin, 2 * M_PI);
  s.torso_roll_rate = m.imu_angular_velocity[0];
  // The IMU's rates are in the torso frame; the heading turns about the world's z.
  s.torso_yaw_rate = R.row(2).dot(Eigen::Vector3d(
      m.imu_angular_velocity[0], m.imu_angular_velocity[1], m.imu_angular_velocity[2]));
  if (first) {
    // The first message starts the first step: its features are the state now.
    memory.step_start_hip_x = -s.stance_foot.x();
    s.stance_leg_angle_at_start = s.q[0] + s.q[1];
    s.stance_leg_rate_at_start = s.dq[0] + s.dq[1];
    if (std::isfinite(config_.initial_step_speed)) {
      s.previous_step_speed = config_.initial_step_speed;
      s.previous_step_speed_known = true;
    }
  }

  if (memory.stale_ticks > config_.stale_after_ticks) {
    s.valid = false;
    s.fault = "stale data in port 'sensors': sequence " + std::to_string(m.sequence) +
              " repeated for " + std::to_string(memory.stale_ticks) + " ticks";
  }

  // The recent states, for the pre-impact state at a touchdown.
  memory.history_head = (memory.history_head + 1) % static_cast<int>(memory.history_q.size());
  memory.history_q[memory.history_head] = s.q;
  memory.history_dq[memory.history_head] = s.dq;
  memory.history_size =
      std::min(memory.history_size + 1, static_cast<int>(memory.history_q.size()));

  // Touchdown of the swing leg, debounced.
  s.time_in_step = m.time - s.step_start_time;
  const int swing = 1 - s.stance_leg;
  const double threshold = s.time_in_step > config_.step_duration ? config_.late_touchdown_force
                                                                  : config_.touchdown_force;
  const bool loaded = m.leg_force[swing] > threshold;
  const bool armed = s.time_in_step >= config_.min_step_fraction * config_.step_duration;
  memory.touchdown_count = (loaded && armed) ? memory.touchdown_count + 1 : 0;
  if (memory.touchdown_count >= config_.touchdown_samples) {
    const double duration = std::max(s.time_in_step, config_.period);
    const double hip_x_end = -s.stance_foot.x();
    s.previous_step_speed = (hip_x_end - memory.step_start_hip_x) / duration;
    s.previous_step_speed_known = true;
    s.last_step = s.swing_foot - s.stance_foot;
    s.stance_leg = swing;
    s.step_index += 1;
    s.step_start_time = m.time;
    s.time_in_step = 0;
    memory.touchdown_count = 0;
    fill(s.stance_leg);
    memory.step_start_hip_x = -s.stance_foot.x();
    s.stance_leg_angle_at_start = s.q[0] + s.q[1];
    s.stance_leg_rate_at_start = s.dq[0] + s.dq[1];
    if (impact_model_ && memory.history_size > config_.pre_impact_ticks) {
      // The rigid impact of the state before the foot loaded (the history is
      // labelled with the old stance leg, as the impact map expects).
      const int size = static_cast<int>(memory.history_q.size());
      const int k = (memory.history_head - config_.pre_impact_ticks + size) % size;
      const plants::ImpactResult impact =
          impact_model_->Impact(memory.history_q[k], memory.history_dq[k]);
      if (impact.q.allFinite() && impact.dq.allFinite()) {
        s.stance_leg_angle_at_start = impact.q[0] + impact.q[1];
        s.stance_leg_rate_at_start = impact.dq[0] + impact.dq[1];
      }
    }
    memory.history_size = 0;  // the next step's states carry the new labels
  }
  next->get_mutable_abstract_state<Memory>(0) = std::move(memory);
}

void StateEstimator::CalcControlState(const Context& context, ControlState* out) const {
  *out = context.get_abstract_state<Memory>(0).state;
}

}  // namespace marlo::systems
