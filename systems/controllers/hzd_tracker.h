#pragma once
// HzdTracker: enforces the virtual constraints of one step. With the time
// phase s = t / T the desired configuration q^d(t) is the Bezier polynomial
// of alpha (gait/bezier.h). Four of the five coordinates are enforced through
// the four leg motors; the fifth (config.free_joint) is left to the
// dynamics. The default frees the stance leg angle and enforces
//   y = (theta, qLA_sw, qKA_st, qKA_sw) - their q^d,
// i.e. the stance hip holds the heavy torso on its nominal pitch and the
// absolute stance-leg angle is the underactuated degree of freedom (the
// inverted pendulum about the point foot). On the nominal gait this is the
// same trajectory as enforcing the four leg coordinates; off it, the torso
// stays upright. Motor torques are saturated at the motor limits.
//
//                      +------------+
//  control_state ----> |            |
//  (ControlState)      | HzdTracker | ---> motor_torque [6] (motor side, N m)
//  tracker_command --> |            | ---> tracking_error [4] (rad)
//  (TrackerCommand)    |            | ---> law (both of the above, computed once)
//                      +------------+
//
// Two laws (config.law):
//  - kInputOutputLinearization: on the rigid planar model with the stance foot
//    pinned, solve M ddq + bias = B u for (theta_dd, u) such that the outputs'
//    accelerations are ddq^d - Kp y - Kd ydot (exact on the rigid model);
//  - kPd: joint-space PD on the outputs plus gravity feedforward of the rigid
//    model.
// Hip abduction motors are held at zero by PD (3D lateral control adds a
// foot-placement target later). The safe mode (kDamping) applies
// -damping x motor rate only.

#include <array>
#include <limits>
#include <memory>

#include "plants/rigid/planar_rigid_model.h"
#include "systems/controllers/tracker_command.h"
#include "systems/estimators/control_state.h"
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

struct HzdTrackerConfig {
  enum class Law { kInputOutputLinearization, kPd };
  Law law = Law::kInputOutputLinearization;
  int free_joint = 1;           // index into q left unenforced (1 = qLA_stance)
  double step_duration = 0.35;  // s
  // Output dynamics y'' + kd y' + kp y = 0 (I-O linearization), in 1/s^2, 1/s.
  double kp = 900.0;
  double kd = 60.0;
  // Joint-side PD gains of the kPd law, N m/rad and N m s/rad.
  double pd_kp = 2000.0;
  double pd_kd = 60.0;
  double hip_kp = 300.0, hip_kd = 20.0;  // joint side, hip abduction hold
  // Sagittal foot placement inside the step: the swing leg's desired angle
  // moves by -gain x (v_hip - v_hip^d) rad, v_hip^d the hip velocity of the
  // nominal gait at the same phase, weighted by b4(s) + b5(s) (the Bernstein
  // weights of the Bezier's last two coefficients) so the correction grows
  // smoothly towards touchdown. Clamped to +-max_offset.
  double foot_placement_gain = 0.6;        // rad per m/s
  double foot_placement_max_offset = 0.2;  // rad
  // Heading (3D): MARLO has no yaw actuator; a step placed further ahead
  // brakes the robot over that stance foot, and the foot is beside the
  // centre of mass, so the braking turns the robot towards the foot's side.
  // The swing leg's desired angle moves by -side x heading_gain x (yaw -
  // heading), side = +1 for the left swing leg, with the same weight as the
  // foot placement above, within +-heading_max_offset: the left foot steps
  // further ahead and the right one shorter when the robot must turn left.
  // 0 (the planar controller): no heading control.
  double heading_gain = 0.0;        // rad of swing-leg angle per rad of heading error
  double heading_max_offset = 0.1;  // rad
  // The heading yields to the speed: its offset fades out linearly as the
  // hip's speed error |v_hip - v_hip^d| grows to this (m/s), so after a push
  // the whole foot placement goes to catching the robot. Infinity: never.
  double heading_speed_gate = std::numeric_limits<double>::infinity();
  // Past T the Bezier is held, as in time-phase HZD controllers; a swing
  // foot that has not touched down by then (a late step: the foot placed
  // further out, or the robot slower than the gait) waits in the air. With a
  // non-zero rate the swing knee keeps opening past T at this rate, rad/s
  // (lengthening the leg towards the ground), down to knee_min.
  double swing_extension_rate = 0.0;
  // Swing-leg retraction past T: the swing leg's desired angle also turns
  // backward (against the hip's motion) at this rate, rad/s, so that a foot
  // still in the air over lower ground than the gait's lands sooner instead
  // of reaching further out while the robot pivots towards it.
  double swing_retraction_rate = 0.0;
  // ... up to this angle (rad), then held: unbounded, a foot still in the air
  // after a long fall (a trough of the Wave Field) swept back behind the hip
  // and the robot fell over it (docs/walking-controller.md).
  double swing_retraction_max = std::numeric_limits<double>::infinity();
  double knee_min = 0.5236;       // rad, 30 deg: the gaits' lower knee bound
  double damping = 0.5;           // motor-side N m per joint-side rad/s, safe mode
  double leg_torque_limit = 5.0;  // motor side, N m
  double hip_torque_limit = 3.0;
  double leg_gear_ratio = 50.0;
  double hip_gear_ratio = 26.7;
};

class HzdTracker final : public LeafSystem {
 public:
  HzdTracker(std::shared_ptr<const plants::PlanarRigidModel> model,
             const HzdTrackerConfig& config = {}, std::string name = "tracker");

  // The law itself (also used by tests): motor torques (6) and output error.
  void Compute(const ControlState& state, const TrackerCommand& command,
               Eigen::Matrix<double, 6, 1>* torque, Eigen::Vector4d* error) const;
  // The heading feedback's change of the swing leg's desired angle (rad).
  double HeadingOffset(const ControlState& state, const TrackerCommand& command,
                       double speed_error) const;
  const HzdTrackerConfig& config() const { return config_; }
  // The enforced coordinates, in order (every index of q but free_joint).
  const std::array<int, 4>& enforced() const { return enforced_; }

 private:
  struct LawOutput {
    Eigen::Matrix<double, 6, 1> torque = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Vector4d error = Eigen::Vector4d::Zero();
  };
  void CalcLaw(const Context& context, LawOutput* out) const;
  void CalcTorque(const Context& context, Eigen::VectorXd* torque) const;
  void CalcError(const Context& context, Eigen::VectorXd* error) const;

  std::shared_ptr<const plants::PlanarRigidModel> model_;
  HzdTrackerConfig config_;
  std::array<int, 4> enforced_{};
};

}  // namespace marlo::systems
