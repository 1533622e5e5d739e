#include "plants/simbody/marlo_multibody.h"

#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "plants/model/marlo_kinematics.h"
#include "plants/simbody/internal/marlo_joint_space_engine.h"
#include "plants/simbody/internal/simbody_model.h"
#include "plants/simbody/internal/terrain_contact.h"

namespace marlo::plants {

using simbody_internal::MarloJointSpaceEngine;
using simbody_internal::SimbodyModel;
using simbody_internal::TerrainContactForce;
using simbody_internal::TerrainSurface;
using simbody_internal::ToEigen;
using simbody_internal::ToVec3;
using systems::kNumMotors;

namespace {

std::uint64_t NewRevision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

constexpr std::array<Side, 2> kLegSides = {Side::kRight, Side::kLeft};  // [LegIndex]

// The joint and actuator of each motor, in the message's order.
struct MotorSlot {
  std::string joint;
  std::string actuator;
};
std::array<MotorSlot, kNumMotors> MotorSlots() {
  std::array<MotorSlot, kNumMotors> slots;
  for (int leg = 0; leg < 2; ++leg) {
    const MarloLegNames& n = MarloLeg(kLegSides[leg]);
    slots[3 * leg + 0] = {n.motor_a_joint, n.motor_a_actuator};
    slots[3 * leg + 1] = {n.motor_b_joint, n.motor_b_actuator};
    slots[3 * leg + 2] = {n.hip_abduction_joint, n.hip_actuator};
  }
  return slots;
}

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const MarloPlantOptions& o,
                                                  const SimTK::MultibodySystem& system) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (o.integrator) {
    case IntegratorKind::kSemiExplicitEuler2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
    case IntegratorKind::kRungeKutta3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case IntegratorKind::kRungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::kCPodes:
      integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                        SimTK::CPodes::Newton);
      break;
    case IntegratorKind::kExplicitEuler:
      integ = std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
      break;
    case IntegratorKind::kSemiExplicitEuler:
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(
          system, o.max_step > 0 ? o.max_step : o.period);
      break;
    case IntegratorKind::kRungeKutta4:  // rejected by Validate for this engine
      throw std::logic_error("MarloMultibody: RungeKutta4 is the joint-space engine's");
  }
  const double max_step = o.max_step > 0 ? o.max_step : o.period;
  integ->setAccuracy(o.accuracy);
  integ->setConstraintTolerance(o.constraint_tolerance);
  integ->setMaximumStepSize(max_step);
  if (o.integrator == IntegratorKind::kExplicitEuler ||
      o.integrator == IntegratorKind::kSemiExplicitEuler)
    integ->setFixedStepSize(max_step);
  // The plant reports only at period boundaries, which stepTo hits exactly.
  integ->setAllowInterpolation(false);
  return integ;
}

void RequireFinite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw std::invalid_argument("MarloMultibody: " + what + " must be finite, found " +
                                std::to_string(value));
}

}  // namespace

struct MarloPlantState::Impl {
  // One of the two: copying a state copies only its engine's part.
  std::optional<SimTK::State> state;                        // the Simbody engine's
  std::optional<MarloJointSpaceEngine::State> joint_space;  // or the joint-space engine's
  std::uint64_t revision = 0;
  std::uint64_t sequence = 0;
  std::array<double, kNumMotors> applied_torque{};
};

MarloPlantState::MarloPlantState() = default;
MarloPlantState::~MarloPlantState() = default;
MarloPlantState::MarloPlantState(const MarloPlantState& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
MarloPlantState& MarloPlantState::operator=(const MarloPlantState& other) {
  if (this != &other) impl_ = other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr;
  return *this;
}
MarloPlantState::MarloPlantState(MarloPlantState&&) noexcept = default;
MarloPlantState& MarloPlantState::operator=(MarloPlantState&&) noexcept = default;
bool MarloPlantState::empty() const { return impl_ == nullptr; }
double MarloPlantState::time() const {
  if (!impl_) return 0.0;
  return impl_->joint_space ? impl_->joint_space->time : impl_->state->getTime();
}
std::uint64_t MarloPlantState::revision() const { return impl_ ? impl_->revision : 0; }

struct MarloMultibody::Impl {
  RobotDescription robot;
  MarloPlantOptions options;
  std::shared_ptr<const Terrain> terrain;
  std::shared_ptr<const TerrainSurface> surface;
  MarloLegGeometry geometry;
  // Exactly one engine: the joint-space one, or Simbody's model and integrator.
  std::unique_ptr<MarloJointSpaceEngine> joint_space;
  double foot_radius = 0;
  std::unique_ptr<SimbodyModel> model;
  const TerrainContactForce* contact = nullptr;  // owned by the Force::Custom
  // Simbody subsystem handles adopt their subsystem on construction, so they
  // are made in place (never default-made and assigned).
  std::unique_ptr<SimTK::ContactTrackerSubsystem> tracker;
  std::unique_ptr<SimTK::CompliantContactSubsystem> compliant;
  bool use_compliant = false;
  std::unique_ptr<SimTK::Integrator> integrator;

  std::array<MotorSlot, kNumMotors> slots = MotorSlots();
  std::array<bool, kNumMotors> motor_mobile{};
  std::array<SimTK::UIndex, kNumMotors> motor_u;
  std::array<SimTK::QIndex, kNumMotors> motor_q;
  std::array<double, kNumMotors> gear{}, torque_limit{};
  struct RotorSlot {
    SimTK::UIndex rotor_u, joint_u;
    double gear = 1;
  };
  std::vector<RotorSlot> rotor_slots;
  SimTK::MobilizedBodyIndex torso;
  SimTK::Vec3 torso_com_station{0};
  std::array<int, 2> foot_contact{};       // [LegIndex] -> model->contacts index
  std::array<std::string, 2> shin_link{};  // its frame origin is the hip hinge
  SimTK::Vector mobility_forces;

  std::uint64_t revision = 0;
  std::uint64_t sequence = 0;
  std::array<double, kNumMotors> applied_torque{};
  MarloPlantStatistics stats;

  const SimTK::State& state() const { return integrator->getState(); }
  void Build();
  std::array<simbody_internal::FootContactState, 2> FootContacts(const SimTK::State& s) const;
};

void MarloMultibody::Impl::Build() {
  options.Validate();
  geometry = MarloLegGeometryFrom(robot);  // throws if the description is not MARLO's shape
  foot_radius = robot.contact(MarloLeg(Side::kRight).foot_contact).radius;
  if (options.engine == PlantEngine::kJointSpace) {
    joint_space = std::make_unique<MarloJointSpaceEngine>(robot, options, surface);
    for (int m = 0; m < kNumMotors; ++m) {
      const Actuator& a = robot.actuator(slots[m].actuator);
      gear[m] = a.gear_ratio;
      torque_limit[m] = a.motor_torque_limit;
      const bool hip = m == systems::kRightHip || m == systems::kLeftHip;
      motor_mobile[m] = !(options.planar && hip);  // the planar plant welds the hips
    }
    return;
  }

  MultibodyOptions mb;
  mb.root = options.planar ? RootMobility::kSagittalPlanar : RootMobility::kFloating;
  if (options.planar) {
    mb.locked_joints = {MarloLeg(Side::kLeft).hip_abduction_joint,
                        MarloLeg(Side::kRight).hip_abduction_joint};
  }
  mb.rotor_inertia = options.rotor_inertia;
  mb.loops = options.loops;
  mb.gravity = options.gravity;
  mb.joint_limits = options.joint_limits;
  model = simbody_internal::BuildSimbodyModel(robot, mb);
  SimTK::SimbodyMatterSubsystem& matter = model->matter;

  torso = model->links.at(kMarloTorsoLink).body;
  // The push acts at the torso link's own centre of mass, not at its body's:
  // on the planar plant the torso body also carries both hips.
  const simbody_internal::LinkBody& torso_link = model->links.at(kMarloTorsoLink);
  torso_com_station = torso_link.X_BL * ToVec3(robot.link(kMarloTorsoLink).inertial.com);
  for (int leg = 0; leg < 2; ++leg) {
    const MarloLegNames& n = MarloLeg(kLegSides[leg]);
    shin_link[leg] = n.shin_link;
    foot_contact[leg] = -1;
    for (std::size_t i = 0; i < model->contacts.size(); ++i)
      if (model->contacts[i].name == n.foot_contact) foot_contact[leg] = static_cast<int>(i);
    if (foot_contact[leg] < 0)
      throw std::invalid_argument("MarloMultibody: " + robot.source_file +
                                  " has no <contact> named '" + n.foot_contact + "'");
  }
  for (int m = 0; m < kNumMotors; ++m) {
    const Actuator& a = robot.actuator(slots[m].actuator);
    gear[m] = a.gear_ratio;
    torque_limit[m] = a.motor_torque_limit;
    motor_mobile[m] = !model->joints.at(slots[m].joint).locked;
  }

  if (options.contact_enabled) {
    std::vector<simbody_internal::ContactPoint> feet = {model->contacts[foot_contact[0]],
                                                        model->contacts[foot_contact[1]]};
    if (options.contact.model == ContactModel::kPenaltyTerrain) {
      auto* impl = new TerrainContactForce(matter, model->forces, feet, surface, options.contact);
      contact = impl;
      SimTK::Force::Custom(model->forces, impl);
    } else {
      if (!surface->plane)
        throw std::invalid_argument(
            "MarloPlantOptions.contact.model: kSimbodyHalfSpace needs a single-plane terrain "
            "(flat, or a slope with whole_plane), found " +
            surface->name);
      use_compliant = true;
      tracker = std::make_unique<SimTK::ContactTrackerSubsystem>(model->system);
      compliant = std::make_unique<SimTK::CompliantContactSubsystem>(model->system, *tracker);
      compliant->setTransitionVelocity(options.contact.transition_velocity);
      // Simbody's Hertz law is f = 4/3 E sqrt(R) d^1.5 with E combined from
      // both surfaces as (E1^(2/3) E2^(2/3) / (E1^(2/3) + E2^(2/3)))^(3/2):
      // two equal materials of E = 2^1.5 k' give the same k as our element.
      const double radius = feet[0].radius;
      const double E = 0.75 * options.contact.stiffness / std::sqrt(radius) * std::pow(2.0, 1.5);
      const SimTK::ContactMaterial material(
          E, options.contact.dissipation, options.contact.friction, options.contact.friction, 0.0);
      const Eigen::Vector3d n = surface->plane->normal;
      // A half-space fills x > 0 of its frame: point its -x along the normal.
      const SimTK::Rotation R(SimTK::UnitVec3(-ToVec3(n)), SimTK::XAxis);
      matter.Ground().updBody().addContactSurface(
          SimTK::Transform(R, ToVec3(surface->plane->point)),
          SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(), material));
      for (const auto& f : feet) {
        matter.updMobilizedBody(f.body).updBody().addContactSurface(
            SimTK::Transform(f.station),
            SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(f.radius), material));
      }
    }
  }

  if (options.torso_orientation_fixture) {
    if (options.planar) {
      // Pitch is the planar mobilizer's first coordinate.
      SimTK::Constraint::ConstantCoordinate(matter.updMobilizedBody(torso),
                                            SimTK::MobilizerQIndex(0), 0.0);
    } else {
      SimTK::Constraint::ConstantOrientation(matter.Ground(), SimTK::Rotation(),
                                             matter.updMobilizedBody(torso), SimTK::Rotation());
    }
  }

  model->system.realizeTopology();
  SimTK::State s = model->system.getDefaultState();
  model->system.realizeModel(s);
  for (int m = 0; m < kNumMotors; ++m) {
    if (!motor_mobile[m]) continue;
    motor_q[m] = simbody_internal::JointQIndex(*model, s, slots[m].joint);
    motor_u[m] = simbody_internal::JointUIndex(*model, s, slots[m].joint);
  }
  for (const simbody_internal::Rotor& r : model->rotors) {
    const Actuator& a = robot.actuator(r.actuator);
    rotor_slots.push_back({matter.getMobilizedBody(r.body).getFirstUIndex(s),
                           simbody_internal::JointUIndex(*model, s, a.joint), a.gear_ratio});
  }
  mobility_forces.resize(s.getNU());
  mobility_forces = 0.0;
  integrator = MakeIntegrator(options, model->system);
  integrator->initialize(s);
}

std::array<simbody_internal::FootContactState, 2> MarloMultibody::Impl::FootContacts(
    const SimTK::State& s) const {
  std::array<simbody_internal::FootContactState, 2> out;
  if (!options.contact_enabled) return out;
  model->system.realize(s, SimTK::Stage::Velocity);
  if (contact) {
    for (int leg = 0; leg < 2; ++leg) out[leg] = contact->Evaluate(s, leg);
    return out;
  }
  // Simbody's compliant contact: match each contact force to the nearer foot.
  model->system.realize(s, SimTK::Stage::Dynamics);
  for (int i = 0; i < compliant->getNumContactForces(s); ++i) {
    const SimTK::ContactForce& cf = compliant->getContactForce(s, i);
    int best = 0;
    double best_distance = 1e300;
    for (int leg = 0; leg < 2; ++leg) {
      const auto& f = model->contacts[foot_contact[leg]];
      const SimTK::Vec3 centre =
          model->matter.getMobilizedBody(f.body).findStationLocationInGround(s, f.station);
      const double d = (centre - cf.getContactPoint()).norm();
      if (d < best_distance) best = leg, best_distance = d;
    }
    SimTK::Vec3 force = cf.getForceOnSurface2()[1];
    const SimTK::Vec3 n = ToVec3(surface->plane->normal);
    if (SimTK::dot(force, n) < 0) force = -force;  // the terrain pushes the foot out
    out[best].touching = true;
    out[best].point = ToEigen(cf.getContactPoint());
    out[best].normal = ToEigen(n);
    out[best].force_on_foot += ToEigen(force);
    out[best].penetration = model->contacts[foot_contact[best]].radius - best_distance;
  }
  return out;
}

MarloMultibody::MarloMultibody(const RobotDescription& robot,
                               std::shared_ptr<const Terrain> terrain,
                               std::shared_ptr<const TerrainSurface> surface,
                               const MarloPlantOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot = robot;
  impl_->options = options;
  impl_->terrain = std::move(terrain);
  impl_->surface = std::move(surface);
  impl_->Build();
  SetPose(StandingPose(0.9));
}

MarloMultibody::~MarloMultibody() = default;

const MarloPlantOptions& MarloMultibody::options() const { return impl_->options; }
const RobotDescription& MarloMultibody::description() const { return impl_->robot; }
const Terrain& MarloMultibody::terrain() const { return *impl_->terrain; }

MarloPose MarloMultibody::StandingPose(double leg_length, double x, double y,
                                       double foot_sink) const {
  const MarloMotorAngles angles = MotorAnglesFromLeg(leg_length, 0.0, impl_->geometry);
  MarloPose pose;
  for (int leg = 0; leg < 2; ++leg) {
    pose.motor_angle[3 * leg + 0] = angles.motor_a;
    pose.motor_angle[3 * leg + 1] = angles.motor_b;
  }
  const double radius = impl_->foot_radius;
  double ground = -1e300;
  for (int leg = 0; leg < 2; ++leg) {
    const double lateral =
        (kLegSides[leg] == Side::kLeft ? 1 : -1) * impl_->geometry.leg_plane_offset;
    ground = std::max(ground, impl_->surface->height(x, y + (impl_->options.planar ? 0 : lateral)));
  }
  pose.torso_position =
      Eigen::Vector3d(x, impl_->options.planar ? 0.0 : y, ground + leg_length + radius - foot_sink);
  return pose;
}

void MarloMultibody::SetPose(const MarloPose& pose, double time) {
  Impl& d = *impl_;
  RequireFinite(time, "time");
  for (int i = 0; i < 3; ++i) {
    RequireFinite(pose.torso_position[i], "pose.torso_position");
    RequireFinite(pose.torso_linear_velocity[i], "pose.torso_linear_velocity");
    RequireFinite(pose.torso_angular_velocity[i], "pose.torso_angular_velocity");
  }
  for (int m = 0; m < kNumMotors; ++m) {
    RequireFinite(pose.motor_angle[m], "pose.motor_angle[" + std::to_string(m) + "]");
    RequireFinite(pose.motor_rate[m], "pose.motor_rate[" + std::to_string(m) + "]");
  }
  const double qn = pose.torso_orientation.norm();
  if (!(std::abs(qn - 1) < 1e-6))
    throw std::invalid_argument(
        "MarloMultibody::SetPose: torso_orientation must be a unit "
        "quaternion, found norm " +
        std::to_string(qn));
  const Eigen::Matrix3d R = pose.torso_orientation.normalized().toRotationMatrix();
  if (d.options.planar) {
    const double pitch = std::atan2(R(0, 2), R(0, 0));
    const Eigen::Matrix3d Ry =
        Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    auto require_zero = [](double v, const char* what) {
      if (std::abs(v) > 1e-12)
        throw std::invalid_argument(std::string("MarloMultibody::SetPose (planar): ") + what +
                                    " must be 0, found " + std::to_string(v));
    };
    require_zero((R - Ry).norm(), "the torso orientation's roll and yaw");
    require_zero(pose.torso_position.y(), "torso_position.y");
    require_zero(pose.torso_linear_velocity.y(), "torso_linear_velocity.y");
    require_zero(pose.torso_angular_velocity.x(), "torso_angular_velocity.x");
    require_zero(pose.torso_angular_velocity.z(), "torso_angular_velocity.z");
    require_zero(pose.motor_angle[systems::kRightHip], "motor_angle[right_hip]");
    require_zero(pose.motor_angle[systems::kLeftHip], "motor_angle[left_hip]");
    require_zero(pose.motor_rate[systems::kRightHip], "motor_rate[right_hip]");
    require_zero(pose.motor_rate[systems::kLeftHip], "motor_rate[left_hip]");
  }

  if (d.joint_space) {
    d.joint_space->SetPose(pose, time);
    d.applied_torque.fill(0.0);
    d.revision = NewRevision();
    d.sequence = 0;
    return;
  }
  SimbodyModel& m = *d.model;
  SimTK::State s = d.integrator->getState();
  s.setTime(time);
  s.updQ() = 0.0;
  s.updU() = 0.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = pose.torso_position;
  simbody_internal::SetRootTransform(m, s, simbody_internal::ToTransform(X));

  MarloLegAngles legs[2];  // [LegIndex]
  for (int leg = 0; leg < 2; ++leg) {
    legs[leg].motor_a = pose.motor_angle[3 * leg + 0];
    legs[leg].motor_b = pose.motor_angle[3 * leg + 1];
    legs[leg].hip = pose.motor_angle[3 * leg + 2];
  }
  const std::map<std::string, double> tree =
      TreeJointAngles(legs[systems::kLeftLeg], legs[systems::kRightLeg]);
  for (const auto& [joint, angle] : tree) {
    const auto it = m.joints.find(joint);
    if (it == m.joints.end() || it->second.locked) continue;
    s.updQ()[simbody_internal::JointQIndex(m, s, joint)] = angle;
  }
  // Rates: motors as given, passive hinges from the parallelogram
  // (four-bar hinge = q_B - q_A, lower-leg hinge = q_A - q_B), rotors N qdot.
  m.system.realize(s, SimTK::Stage::Position);
  simbody_internal::SetRootVelocity(m, s, ToVec3(pose.torso_angular_velocity),
                                    ToVec3(pose.torso_linear_velocity));
  for (int leg = 0; leg < 2; ++leg) {
    const MarloLegNames& n = MarloLeg(kLegSides[leg]);
    const double qa_dot = pose.motor_rate[3 * leg + 0], qb_dot = pose.motor_rate[3 * leg + 1];
    s.updU()[simbody_internal::JointUIndex(m, s, n.motor_a_joint)] = qa_dot;
    s.updU()[simbody_internal::JointUIndex(m, s, n.motor_b_joint)] = qb_dot;
    s.updU()[simbody_internal::JointUIndex(m, s, n.four_bar_hinge_joint)] = qb_dot - qa_dot;
    s.updU()[simbody_internal::JointUIndex(m, s, n.lower_leg_hinge_joint)] = qa_dot - qb_dot;
    if (!d.options.planar)
      s.updU()[simbody_internal::JointUIndex(m, s, n.hip_abduction_joint)] =
          pose.motor_rate[3 * leg + 2];
  }
  for (const Impl::RotorSlot& r : d.rotor_slots) s.updU()[r.rotor_u] = r.gear * s.getU()[r.joint_u];
  // Closed form already satisfies the loops; projecting removes rounding.
  m.system.realize(s, SimTK::Stage::Velocity);
  m.system.project(s, d.options.constraint_tolerance / 10);
  if (d.contact) d.contact->ResetAnchors(s);
  d.model->applied.setAllMobilityForces(s, SimTK::Vector(s.getNU(), 0.0));
  d.model->applied.setOneBodyForce(s, m.matter.getMobilizedBody(d.torso),
                                   SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  d.integrator->initialize(s);
  d.applied_torque.fill(0.0);
  d.revision = NewRevision();
  d.sequence = 0;
}

void MarloMultibody::Advance(double dt, const std::array<double, kNumMotors>& motor_torque,
                             const Eigen::Vector3d& push_force) {
  Impl& d = *impl_;
  if (!(std::isfinite(dt) && dt > 0))
    throw std::invalid_argument("MarloMultibody::Advance: dt must be finite and > 0 s, found " +
                                std::to_string(dt));
  for (int m = 0; m < kNumMotors; ++m) {
    if (!std::isfinite(motor_torque[m]))
      throw std::invalid_argument("MarloMultibody::Advance: motor_torque[" + std::to_string(m) +
                                  "] (" + std::string(systems::kMotorNames[m]) +
                                  ") must be finite, found " + std::to_string(motor_torque[m]));
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(push_force[i]))
      throw std::invalid_argument("MarloMultibody::Advance: push_force[" + std::to_string(i) +
                                  "] must be finite, found " + std::to_string(push_force[i]));
  }

  // Saturated at each motor's limit (motor side), then geared (joint side).
  std::array<double, kNumMotors> joint_torque{};
  for (int k = 0; k < kNumMotors; ++k) {
    const double limit = d.torque_limit[k];
    const double tau = limit > 0 ? std::clamp(motor_torque[k], -limit, limit) : motor_torque[k];
    d.applied_torque[k] = d.motor_mobile[k] ? tau : 0.0;
    joint_torque[k] = d.applied_torque[k] * d.gear[k];
  }
  if (d.joint_space) {
    const long steps_before = d.joint_space->steps();
    d.joint_space->Advance(dt, joint_torque, push_force);
    d.stats.advances += 1;
    d.stats.integrator_steps += d.joint_space->steps() - steps_before;
    d.revision = NewRevision();
    d.sequence += 1;
    return;
  }
  SimbodyModel& m = *d.model;
  SimTK::State& s = d.integrator->updAdvancedState();
  m.system.realize(s, SimTK::Stage::Velocity);
  if (d.contact) d.contact->UpdateAnchors(s);
  d.mobility_forces = 0.0;
  for (int k = 0; k < kNumMotors; ++k)
    if (d.motor_mobile[k]) d.mobility_forces[d.motor_u[k]] = joint_torque[k];
  m.applied.setAllMobilityForces(s, d.mobility_forces);
  const SimTK::MobilizedBody& torso = m.matter.getMobilizedBody(d.torso);
  m.applied.setOneBodyForce(s, torso, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  m.applied.addForceToBodyPoint(s, torso, d.torso_com_station, ToVec3(push_force));
  d.integrator->reinitialize(SimTK::Stage::Dynamics, false);

  const double t_end = s.getTime() + dt;
  const long steps_before = d.integrator->getNumStepsTaken();
  while (d.integrator->getTime() < t_end) {
    d.integrator->stepTo(t_end);
    if (d.integrator->isSimulationOver() &&
        d.integrator->getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
      throw std::runtime_error(
          "MarloMultibody::Advance: the integrator failed at t = " +
          std::to_string(d.integrator->getTime()) + " s: " +
          SimTK::Integrator::getTerminationReasonString(d.integrator->getTerminationReason()));
    }
  }
  d.stats.advances += 1;
  d.stats.integrator_steps += d.integrator->getNumStepsTaken() - steps_before;
  d.revision = NewRevision();
  d.sequence += 1;
}

double MarloMultibody::time() const {
  return impl_->joint_space ? impl_->joint_space->state().time : impl_->state().getTime();
}

std::array<double, kNumMotors> MarloMultibody::AppliedMotorTorque() const {
  return impl_->applied_torque;
}

systems::MarloSensorMessage MarloMultibody::Sensors() const {
  const Impl& d = *impl_;
  if (d.joint_space) {
    systems::MarloSensorMessage msg = d.joint_space->Sensors();
    msg.sequence = d.sequence;
    return msg;
  }
  const SimTK::State& s = d.state();
  const SimbodyModel& m = *d.model;
  m.system.realize(s, SimTK::Stage::Acceleration);
  systems::MarloSensorMessage msg;
  msg.sequence = d.sequence;
  msg.time = s.getTime();
  for (int k = 0; k < kNumMotors; ++k) {
    msg.motor_position[k] = d.motor_mobile[k] ? s.getQ()[d.motor_q[k]] : 0.0;
    msg.motor_velocity[k] = d.motor_mobile[k] ? s.getU()[d.motor_u[k]] : 0.0;
  }
  const SimTK::MobilizedBody& torso = m.matter.getMobilizedBody(d.torso);
  const SimTK::Rotation& R = torso.getBodyRotation(s);
  const SimTK::Quaternion q = R.convertRotationToQuaternion();
  for (int i = 0; i < 4; ++i) msg.imu_orientation[i] = q[i];
  const SimTK::Vec3 w = ~R * torso.getBodyAngularVelocity(s);
  // The IMU sits at the torso frame's origin; it measures acceleration minus
  // gravity.
  const SimTK::Vec3 a = torso.findStationAccelerationInGround(s, SimTK::Vec3(0));
  const SimTK::Vec3 f = ~R * (a + SimTK::Vec3(0, 0, d.options.gravity));
  for (int i = 0; i < 3; ++i) {
    msg.imu_angular_velocity[i] = w[i];
    msg.imu_linear_acceleration[i] = f[i];
  }
  const auto contacts = d.FootContacts(s);
  for (int leg = 0; leg < 2; ++leg) {
    const auto& lb = m.links.at(d.shin_link[leg]);
    const SimTK::Vec3 hinge = m.matter.getMobilizedBody(lb.body).getBodyTransform(s) * lb.X_BL.p();
    const auto& fc = m.contacts[d.foot_contact[leg]];
    const SimTK::Vec3 foot =
        m.matter.getMobilizedBody(fc.body).findStationLocationInGround(s, fc.station);
    const SimTK::Vec3 axis = (hinge - foot).normalize();
    msg.leg_force[leg] = contacts[leg].force_on_foot.dot(ToEigen(axis));
  }
  return msg;
}

MarloGroundTruth MarloMultibody::GroundTruth() const {
  const Impl& d = *impl_;
  if (d.joint_space) return d.joint_space->GroundTruth();
  const SimTK::State& s = d.state();
  const SimbodyModel& m = *d.model;
  m.system.realize(s, SimTK::Stage::Acceleration);
  MarloGroundTruth g;
  g.time = s.getTime();
  const SimTK::MobilizedBody& torso = m.matter.getMobilizedBody(d.torso);
  const SimTK::Transform& X = torso.getBodyTransform(s);
  const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
  g.pose.torso_position = ToEigen(X.p());
  g.pose.torso_orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  g.pose.torso_angular_velocity = ToEigen(torso.getBodyAngularVelocity(s));
  g.pose.torso_linear_velocity = ToEigen(torso.getBodyOriginVelocity(s));
  g.torso_angular_velocity_local = ToEigen(~X.R() * torso.getBodyAngularVelocity(s));
  for (int k = 0; k < kNumMotors; ++k) {
    g.pose.motor_angle[k] = d.motor_mobile[k] ? s.getQ()[d.motor_q[k]] : 0.0;
    g.pose.motor_rate[k] = d.motor_mobile[k] ? s.getU()[d.motor_u[k]] : 0.0;
  }
  g.center_of_mass = ToEigen(m.matter.calcSystemMassCenterLocationInGround(s));
  g.center_of_mass_velocity = ToEigen(m.matter.calcSystemMassCenterVelocityInGround(s));
  const auto contacts = d.FootContacts(s);
  for (int leg = 0; leg < 2; ++leg) {
    const auto& fc = m.contacts[d.foot_contact[leg]];
    const SimTK::MobilizedBody& body = m.matter.getMobilizedBody(fc.body);
    g.foot_position[leg] = ToEigen(body.findStationLocationInGround(s, fc.station));
    const auto& shin = m.links.at(d.shin_link[leg]);
    g.hip_hinge_position[leg] =
        ToEigen(m.matter.getMobilizedBody(shin.body).getBodyTransform(s) * shin.X_BL.p());
    g.foot_velocity[leg] = ToEigen(body.findStationVelocityInGround(s, fc.station));
    g.foot_contact_force[leg] = contacts[leg].force_on_foot;
    g.foot_contact_torque[leg] = contacts[leg].torque_on_foot;
    g.foot_in_contact[leg] = contacts[leg].touching;
    g.foot_penetration[leg] = contacts[leg].penetration;
  }
  g.kinetic_energy = m.system.calcKineticEnergy(s);
  g.potential_energy = m.system.calcPotentialEnergy(s);
  g.total_energy = g.kinetic_energy + g.potential_energy;
  g.loop_constraint_error = simbody_internal::LoopConstraintError(m, s);
  g.total_mass = m.matter.calcSystemMass(s);
  return g;
}

MarloPlantState MarloMultibody::GetState() const {
  MarloPlantState out;
  out.impl_ = std::make_unique<MarloPlantState::Impl>();
  if (impl_->joint_space)
    out.impl_->joint_space = impl_->joint_space->state();
  else
    out.impl_->state = impl_->state();
  out.impl_->revision = impl_->revision;
  out.impl_->sequence = impl_->sequence;
  out.impl_->applied_torque = impl_->applied_torque;
  return out;
}

void MarloMultibody::SetState(const MarloPlantState& state) {
  if (state.empty())
    throw std::invalid_argument(
        "MarloMultibody::SetState: the state is empty (default-made); "
        "take one from GetState()");
  Impl& d = *impl_;
  if (d.joint_space) {
    const auto& js = state.impl_->joint_space;
    if (!js || js->q.size() != d.joint_space->state().q.size())
      throw std::invalid_argument(
          "MarloMultibody::SetState: the state comes from a plant with other options (another "
          "engine or another root)");
    d.joint_space->set_state(*js);
    d.revision = state.impl_->revision;
    d.sequence = state.impl_->sequence;
    d.applied_torque = state.impl_->applied_torque;
    d.stats.state_loads += 1;
    return;
  }
  if (state.impl_->joint_space)
    throw std::invalid_argument(
        "MarloMultibody::SetState: the state comes from the joint-space engine, this plant is "
        "Simbody's");
  if (state.impl_->state->getNY() != d.state().getNY())
    throw std::invalid_argument(
        "MarloMultibody::SetState: the state has " + std::to_string(state.impl_->state->getNY()) +
        " continuous variables, this plant " + std::to_string(d.state().getNY()) +
        ": it comes from a plant with other options");
  d.integrator->initialize(*state.impl_->state);
  d.revision = state.impl_->revision;
  d.sequence = state.impl_->sequence;
  d.applied_torque = state.impl_->applied_torque;
  d.stats.state_loads += 1;
}

bool MarloMultibody::HoldsState(const MarloPlantState& state) const {
  return !state.empty() && state.impl_->revision == impl_->revision;
}

MarloPlantStatistics MarloMultibody::statistics() const {
  MarloPlantStatistics s = impl_->stats;
  if (impl_->joint_space) {
    s.realizations = impl_->joint_space->evaluations();
    return s;
  }
  s.realizations = impl_->integrator->getNumRealizations();
  s.projections = impl_->integrator->getNumProjections();
  return s;
}

}  // namespace marlo::plants
