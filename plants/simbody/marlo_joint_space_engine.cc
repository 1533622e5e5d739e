#include "plants/simbody/internal/marlo_joint_space_engine.h"

#include <cmath>
#include <stdexcept>

#include "plants/model/marlo_kinematics.h"

namespace marlo::plants::simbody_internal {
namespace {

using systems::kNumMotors;

constexpr std::array<Side, 2> kLegSides = {Side::kRight, Side::kLeft};  // [LegIndex]

TreeMultibodyOptions TreeOptions(const MarloPlantOptions& o) {
  // MarloPlantOptions::Validate has checked what this engine runs with.
  TreeMultibodyOptions t;
  t.multibody.root = o.planar ? RootMobility::kSagittalPlanar : RootMobility::kFloating;
  if (o.planar)
    t.multibody.locked_joints = {MarloLeg(Side::kLeft).hip_abduction_joint,
                                 MarloLeg(Side::kRight).hip_abduction_joint};
  t.multibody.rotor_inertia = o.rotor_inertia;
  t.multibody.loops = o.loops;
  t.multibody.gravity = o.gravity;
  t.multibody.joint_limits = o.joint_limits;
  t.root_orientation_fixed = o.torso_orientation_fixture;
  return t;
}

std::array<std::string, kNumMotors> MotorJoints() {
  std::array<std::string, kNumMotors> joints;
  for (int leg = 0; leg < 2; ++leg) {
    const MarloLegNames& n = MarloLeg(kLegSides[leg]);
    joints[3 * leg + 0] = n.motor_a_joint;
    joints[3 * leg + 1] = n.motor_b_joint;
    joints[3 * leg + 2] = n.hip_abduction_joint;
  }
  return joints;
}

}  // namespace

MarloJointSpaceEngine::MarloJointSpaceEngine(const RobotDescription& robot,
                                             const MarloPlantOptions& options,
                                             std::shared_ptr<const TerrainSurface> terrain)
    : options_(options), terrain_(std::move(terrain)), tree_(robot, TreeOptions(options)) {
  const std::array<std::string, kNumMotors> joints = MotorJoints();
  for (int m = 0; m < kNumMotors; ++m) {
    const bool mobile = tree_.IsCoordinate(joints[m]);
    motor_u_[m] = mobile ? tree_.VelocityIndex(joints[m]) : -1;
    motor_q_[m] = mobile ? tree_.PositionIndex(joints[m]) : -1;
  }
  torso_ = Frame(kMarloTorsoLink);
  // The push point: the torso link's own centre of mass (on the planar
  // plant the torso body also carries both hips).
  torso_com_ = torso_.in_body * robot.link(kMarloTorsoLink).inertial.com;
  for (int leg = 0; leg < 2; ++leg) {
    const MarloLegNames& n = MarloLeg(kLegSides[leg]);
    const ContactSphere& sphere = robot.contact(n.foot_contact);
    const LinkFrame frame = Frame(sphere.link);
    feet_[leg] = {frame.body, frame.in_body * sphere.center, sphere.radius};
    shin_[leg] = Frame(n.shin_link);
  }
  for (const LoopClosure& loop : robot.loops)
    loops_.push_back({Frame(loop.link1), Frame(loop.link2), loop.point1, loop.point2});
  state_.q = Eigen::VectorXd::Zero(tree_.num_positions());
  state_.u = Eigen::VectorXd::Zero(tree_.num_velocities());
  for (Eigen::VectorXd* v : {&k1_, &k2_, &k3_, &k4_, &u_tmp_})
    *v = Eigen::VectorXd::Zero(tree_.num_velocities());
  for (Eigen::VectorXd* v : {&qdot_, &q_tmp_}) *v = Eigen::VectorXd::Zero(tree_.num_positions());
}

MarloJointSpaceEngine::LinkFrame MarloJointSpaceEngine::Frame(const std::string& link) const {
  return {tree_.BodyOfLink(link), tree_.LinkInBody(link)};
}

Eigen::Vector3d MarloJointSpaceEngine::LinkPoint(const LinkFrame& frame,
                                                 const Eigen::Vector3d& point) const {
  return tree_.PointPosition(frame.body, frame.in_body * point);
}

void MarloJointSpaceEngine::SetPose(const MarloPose& pose, double time) {
  State s;
  s.time = time;
  s.q = Eigen::VectorXd::Zero(tree_.num_positions());
  s.u = Eigen::VectorXd::Zero(tree_.num_velocities());
  const Eigen::Matrix3d R = pose.torso_orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d& p = pose.torso_position;
  const Eigen::Vector3d& v = pose.torso_linear_velocity;
  const Eigen::Vector3d& w = pose.torso_angular_velocity;
  const bool fixture = options_.torso_orientation_fixture;
  if (options_.planar) {
    const double pitch = std::atan2(R(0, 2), R(0, 0));
    s.q(0) = p.x();
    s.q(1) = p.z();
    s.u(0) = v.x();
    s.u(1) = v.z();
    if (!fixture) {
      s.q(2) = pitch;
      s.u(2) = w.y();
    }
  } else if (fixture) {  // upright, as Simbody's projection leaves it
    s.q.head<3>() = p;
    s.u.head<3>() = v;
  } else {
    const Eigen::Quaterniond quat = pose.torso_orientation.normalized();
    s.q.head<3>() = p;
    s.q(3) = quat.w();
    s.q(4) = quat.x();
    s.q(5) = quat.y();
    s.q(6) = quat.z();
    s.u.head<3>() = w;
    s.u.segment<3>(3) = v;
  }
  for (int m = 0; m < kNumMotors; ++m) {
    if (motor_u_[m] < 0) continue;
    s.q(motor_q_[m]) = pose.motor_angle[m];
    s.u(motor_u_[m]) = pose.motor_rate[m];
  }
  set_state(s);
}

void MarloJointSpaceEngine::set_state(const State& state) { state_ = state; }

void MarloJointSpaceEngine::Load(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                 std::array<FootContactState, 2>* contacts) const {
  tree_.SetState(q, u);
  for (int leg = 0; leg < 2; ++leg) {
    FootContactState& c = (*contacts)[leg];
    c = FootContactState{};
    if (!options_.contact_enabled) continue;
    const Foot& f = feet_[leg];
    FootMotion motion;
    motion.centre = tree_.PointPosition(f.body, f.station);
    motion.centre_velocity = tree_.PointVelocity(f.body, f.station);
    motion.angular_velocity = tree_.AngularVelocity(f.body);
    c = EvaluateFootContact(*terrain_, options_.contact, f.radius, motion, state_.anchors[leg]);
    if (c.touching) tree_.AddBodyForce(f.body, c.point, c.force_on_foot, c.torque_on_foot);
  }
  if (state_.push.squaredNorm() > 0)
    tree_.AddBodyForce(torso_.body, tree_.PointPosition(torso_.body, torso_com_), state_.push);
  for (int m = 0; m < kNumMotors; ++m)
    if (motor_u_[m] >= 0) tree_.AddGeneralizedForce(motor_u_[m], state_.joint_torque[m]);
}

const Eigen::VectorXd& MarloJointSpaceEngine::Derivative(const Eigen::VectorXd& q,
                                                         const Eigen::VectorXd& u) const {
  std::array<FootContactState, 2> contacts;
  Load(q, u, &contacts);
  ++evaluations_;
  return tree_.Accelerations();
}

void MarloJointSpaceEngine::Normalize(Eigen::VectorXd* q) const {
  if (tree_.root_positions() == 7) q->segment<4>(3).normalize();
}

void MarloJointSpaceEngine::StepSemiExplicitEuler(double h) {
  // u1 = u0 + h udot(q0, u0); q1 = q0 + h qdot(q0, u1), as Simbody's
  // SemiExplicitEulerIntegrator (whose projection normalizes the quaternion).
  state_.u += h * Derivative(state_.q, state_.u);
  tree_.PositionDerivative(state_.q, state_.u, &qdot_);
  state_.q += h * qdot_;
  Normalize(&state_.q);
}

void MarloJointSpaceEngine::StepRungeKutta4(double h) {
  const Eigen::VectorXd q0 = state_.q, u0 = state_.u;
  Eigen::VectorXd dq1, dq2, dq3, dq4;
  k1_ = Derivative(q0, u0);
  tree_.PositionDerivative(q0, u0, &dq1);
  q_tmp_ = q0 + h / 2 * dq1;
  u_tmp_ = u0 + h / 2 * k1_;
  k2_ = Derivative(q_tmp_, u_tmp_);
  tree_.PositionDerivative(q_tmp_, u_tmp_, &dq2);
  const Eigen::VectorXd u2 = u_tmp_;
  q_tmp_ = q0 + h / 2 * dq2;
  u_tmp_ = u0 + h / 2 * k2_;
  k3_ = Derivative(q_tmp_, u_tmp_);
  tree_.PositionDerivative(q_tmp_, u_tmp_, &dq3);
  q_tmp_ = q0 + h * dq3;
  u_tmp_ = u0 + h * k3_;
  k4_ = Derivative(q_tmp_, u_tmp_);
  tree_.PositionDerivative(q_tmp_, u_tmp_, &dq4);
  state_.q = q0 + h / 6 * (dq1 + 2 * dq2 + 2 * dq3 + dq4);
  state_.u = u0 + h / 6 * (k1_ + 2 * k2_ + 2 * k3_ + k4_);
  Normalize(&state_.q);
}

void MarloJointSpaceEngine::Advance(double dt, const std::array<double, kNumMotors>& joint_torque,
                                    const Eigen::Vector3d& push) {
  // The anchors move between periods only (as the Simbody engine's).
  if (options_.contact_enabled) {
    std::array<FootContactState, 2> contacts;
    Load(state_.q, state_.u, &contacts);
    for (int leg = 0; leg < 2; ++leg)
      state_.anchors[leg] = NextContactAnchor(contacts[leg], state_.anchors[leg], options_.contact);
  }
  state_.joint_torque = joint_torque;
  state_.push = push;
  const double max_step = options_.max_step > 0 ? options_.max_step : options_.period;
  const double t_end = state_.time + dt;
  // Steps of max_step, the last one shortened to end on t_end (as stepTo).
  while (state_.time < t_end) {
    const double remaining = t_end - state_.time;
    const double h = remaining < max_step * (1 + 1e-10) ? remaining : max_step;
    if (options_.integrator == IntegratorKind::kRungeKutta4)
      StepRungeKutta4(h);
    else
      StepSemiExplicitEuler(h);
    state_.time = h == remaining ? t_end : state_.time + h;
    ++steps_;
  }
  if (!state_.q.allFinite() || !state_.u.allFinite())
    throw std::runtime_error(
        "MarloMultibody::Advance: the joint-space engine's state became "
        "non-finite at t = " +
        std::to_string(state_.time) + " s");
}

systems::MarloSensorMessage MarloJointSpaceEngine::Sensors() const {
  std::array<FootContactState, 2> contacts;
  Load(state_.q, state_.u, &contacts);
  tree_.Accelerations();
  ++evaluations_;
  systems::MarloSensorMessage msg;
  msg.time = state_.time;
  for (int m = 0; m < kNumMotors; ++m) {
    msg.motor_position[m] = motor_q_[m] >= 0 ? state_.q(motor_q_[m]) : 0.0;
    msg.motor_velocity[m] = motor_u_[m] >= 0 ? state_.u(motor_u_[m]) : 0.0;
  }
  const Eigen::Matrix3d R = tree_.BodyRotation(torso_.body) * torso_.in_body.linear();
  Eigen::Quaterniond quat(R);
  if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
  msg.imu_orientation = {quat.w(), quat.x(), quat.y(), quat.z()};
  const Eigen::Vector3d w = R.transpose() * tree_.AngularVelocity(torso_.body);
  // The IMU sits at the torso frame's origin; it measures acceleration minus
  // gravity.
  const Eigen::Vector3d a = tree_.PointAcceleration(torso_.body, torso_.in_body.translation());
  const Eigen::Vector3d f = R.transpose() * (a + Eigen::Vector3d(0, 0, options_.gravity));
  for (int i = 0; i < 3; ++i) {
    msg.imu_angular_velocity[i] = w[i];
    msg.imu_linear_acceleration[i] = f[i];
  }
  for (int leg = 0; leg < 2; ++leg) {
    const Eigen::Vector3d hinge = LinkPoint(shin_[leg], Eigen::Vector3d::Zero());
    const Eigen::Vector3d foot = tree_.PointPosition(feet_[leg].body, feet_[leg].station);
    msg.leg_force[leg] = contacts[leg].force_on_foot.dot((hinge - foot).normalized());
  }
  return msg;
}

MarloGroundTruth MarloJointSpaceEngine::GroundTruth() const {
  std::array<FootContactState, 2> contacts;
  Load(state_.q, state_.u, &contacts);
  MarloGroundTruth g;
  g.time = state_.time;
  const Eigen::Matrix3d R = tree_.BodyRotation(torso_.body) * torso_.in_body.linear();
  Eigen::Quaterniond quat(R);
  if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
  g.pose.torso_position = LinkPoint(torso_, Eigen::Vector3d::Zero());
  g.pose.torso_orientation = quat;
  g.pose.torso_angular_velocity = tree_.AngularVelocity(torso_.body);
  g.pose.torso_linear_velocity = tree_.PointVelocity(torso_.body, torso_.in_body.translation());
  g.torso_angular_velocity_local = R.transpose() * g.pose.torso_angular_velocity;
  for (int m = 0; m < kNumMotors; ++m) {
    g.pose.motor_angle[m] = motor_q_[m] >= 0 ? state_.q(motor_q_[m]) : 0.0;
    g.pose.motor_rate[m] = motor_u_[m] >= 0 ? state_.u(motor_u_[m]) : 0.0;
  }
  g.center_of_mass = tree_.CenterOfMass();
  g.center_of_mass_velocity = tree_.CenterOfMassVelocity();
  double contact_energy = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const Foot& f = feet_[leg];
    g.foot_position[leg] = tree_.PointPosition(f.body, f.station);
    g.foot_velocity[leg] = tree_.PointVelocity(f.body, f.station);
    g.hip_hinge_position[leg] = LinkPoint(shin_[leg], Eigen::Vector3d::Zero());
    g.foot_contact_force[leg] = contacts[leg].force_on_foot;
    g.foot_contact_torque[leg] = contacts[leg].torque_on_foot;
    g.foot_in_contact[leg] = contacts[leg].touching;
    g.foot_penetration[leg] = contacts[leg].penetration;
    contact_energy += contacts[leg].elastic_energy;
  }
  g.kinetic_energy = tree_.KineticEnergy();
  g.potential_energy = tree_.PotentialEnergy() + contact_energy;
  g.total_energy = g.kinetic_energy + g.potential_energy;
  for (const LoopFrames& l : loops_)
    g.loop_constraint_error =
        std::max(g.loop_constraint_error,
                 (LinkPoint(l.link2, l.point2) - LinkPoint(l.link1, l.point1)).norm());
  g.total_mass = tree_.TotalMass();
  return g;
}

}  // namespace marlo::plants::simbody_internal
