#include "plants/simbody/multibody_builder.h"

#include <algorithm>
#include <stdexcept>

#include "plants/simbody/internal/simbody_model.h"

namespace marlo::plants {

using simbody_internal::JointQIndex;
using simbody_internal::JointUIndex;
using simbody_internal::SimbodyModel;

struct MultibodyModel::Impl {
  std::unique_ptr<SimbodyModel> model;
  SimTK::State state;

  // Rotor speeds follow their joints (u_rotor = N u_joint).
  void SyncRotors(const RobotDescription& robot) {
    for (const simbody_internal::Rotor& rotor : model->rotors) {
      const Actuator& actuator = robot.actuator(rotor.actuator);
      const SimTK::UIndex ju = JointUIndex(*model, state, actuator.joint);
      const SimTK::UIndex ru = model->matter.getMobilizedBody(rotor.body).getFirstUIndex(state);
      state.updU()[ru] = actuator.gear_ratio * state.getU()[ju];
    }
  }
  RobotDescription robot;
  MultibodyOptions options;
};

MultibodyModel::MultibodyModel(const RobotDescription& robot, const MultibodyOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot = robot;
  impl_->options = options;
  impl_->model = simbody_internal::BuildSimbodyModel(robot, options);
  impl_->model->system.realizeTopology();
  impl_->state = impl_->model->system.getDefaultState();
  impl_->model->system.realizeModel(impl_->state);
}

MultibodyModel::~MultibodyModel() = default;
MultibodyModel::MultibodyModel(MultibodyModel&&) noexcept = default;
MultibodyModel& MultibodyModel::operator=(MultibodyModel&&) noexcept = default;

const std::vector<std::string>& MultibodyModel::joint_names() const {
  return impl_->model->mobile_joint_names;
}
int MultibodyModel::num_positions() const { return impl_->state.getNQ(); }
int MultibodyModel::num_velocities() const { return impl_->state.getNU(); }
int MultibodyModel::num_loop_equations() const { return impl_->model->loop_equations; }

void MultibodyModel::SetJointPosition(const std::string& joint, double q) {
  impl_->state.updQ()[JointQIndex(*impl_->model, impl_->state, joint)] = q;
}
void MultibodyModel::SetJointVelocity(const std::string& joint, double u) {
  impl_->state.updU()[JointUIndex(*impl_->model, impl_->state, joint)] = u;
  impl_->SyncRotors(impl_->robot);
}
double MultibodyModel::JointPosition(const std::string& joint) const {
  return impl_->state.getQ()[JointQIndex(*impl_->model, impl_->state, joint)];
}
double MultibodyModel::JointVelocity(const std::string& joint) const {
  return impl_->state.getU()[JointUIndex(*impl_->model, impl_->state, joint)];
}
int MultibodyModel::VelocityIndex(const std::string& joint) const {
  return JointUIndex(*impl_->model, impl_->state, joint);
}

void MultibodyModel::SetRootPose(const Eigen::Isometry3d& world_from_root) {
  simbody_internal::SetRootTransform(*impl_->model, impl_->state,
                                     simbody_internal::ToTransform(world_from_root));
}

void MultibodyModel::SetRootVelocity(const Eigen::Vector3d& angular,
                                     const Eigen::Vector3d& linear) {
  impl_->model->system.realize(impl_->state, SimTK::Stage::Position);
  simbody_internal::SetRootVelocity(*impl_->model, impl_->state, simbody_internal::ToVec3(angular),
                                    simbody_internal::ToVec3(linear));
}

double MultibodyModel::AssembleLoops(const std::vector<std::string>& keep, double tolerance) {
  SimbodyModel& m = *impl_->model;
  if (impl_->options.loops == LoopClosureModel::kParallelogramCouplers)
    throw std::logic_error(
        "MultibodyModel::AssembleLoops: parallelogram couplers hold the loops at the velocity "
        "level only; set the hinge angles in closed form (q_c = q_b - q_a) instead");
  if (m.loop_constraints.empty()) return 0;
  SimTK::Assembler assembler(m.system);
  assembler.setAccuracy(tolerance / 10);
  assembler.setErrorTolerance(tolerance);
  if (m.root != SimTK::GroundIndex) assembler.lockMobilizer(m.root);
  for (const std::string& name : keep) {
    const auto it = m.joints.find(name);
    if (it == m.joints.end() || it->second.locked)
      throw std::out_of_range("MultibodyModel::AssembleLoops: no mobile joint named '" + name +
                              "'");
    assembler.lockMobilizer(it->second.body);
  }
  try {
    assembler.assemble(impl_->state);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("MultibodyModel::AssembleLoops: assembly failed: ") +
                             e.what());
  }
  impl_->SyncRotors(impl_->robot);
  m.system.realize(impl_->state, SimTK::Stage::Position);
  m.system.projectU(impl_->state, tolerance);
  return LoopConstraintError();
}

double MultibodyModel::LoopConstraintError() const {
  return simbody_internal::LoopConstraintError(*impl_->model, impl_->state);
}

Eigen::MatrixXd MultibodyModel::MassMatrix() const {
  const SimbodyModel& m = *impl_->model;
  m.system.realize(impl_->state, SimTK::Stage::Position);
  SimTK::Matrix M;
  m.matter.calcM(impl_->state, M);
  Eigen::MatrixXd out(M.nrow(), M.ncol());
  for (int r = 0; r < M.nrow(); ++r)
    for (int c = 0; c < M.ncol(); ++c) out(r, c) = M(r, c);
  return out;
}

Eigen::VectorXd MultibodyModel::Accelerations(
    const std::map<std::string, double>& joint_forces) const {
  const SimbodyModel& m = *impl_->model;
  SimTK::State s = impl_->state;
  SimTK::Vector f(s.getNU(), 0.0);
  for (const auto& [name, value] : joint_forces) f[JointUIndex(m, s, name)] = value;
  m.applied.setAllMobilityForces(s, f);
  m.system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& udot = s.getUDot();
  Eigen::VectorXd out(udot.size());
  for (int i = 0; i < udot.size(); ++i) out[i] = udot[i];
  return out;
}

double MultibodyModel::TotalMass() const {
  const SimbodyModel& m = *impl_->model;
  m.system.realize(impl_->state, SimTK::Stage::Position);
  return m.matter.calcSystemMass(impl_->state);
}

Eigen::Vector3d MultibodyModel::CenterOfMass() const {
  const SimbodyModel& m = *impl_->model;
  m.system.realize(impl_->state, SimTK::Stage::Position);
  return simbody_internal::ToEigen(m.matter.calcSystemMassCenterLocationInGround(impl_->state));
}

double MultibodyModel::KineticEnergy() const {
  const SimbodyModel& m = *impl_->model;
  m.system.realize(impl_->state, SimTK::Stage::Velocity);
  return m.system.calcKineticEnergy(impl_->state);
}

double MultibodyModel::PotentialEnergy() const {
  const SimbodyModel& m = *impl_->model;
  m.system.realize(impl_->state, SimTK::Stage::Dynamics);
  return m.system.calcPotentialEnergy(impl_->state);
}

Eigen::Isometry3d MultibodyModel::LinkPose(const std::string& link) const {
  const SimbodyModel& m = *impl_->model;
  const auto it = m.links.find(link);
  if (it == m.links.end())
    throw std::out_of_range("MultibodyModel::LinkPose: no link named '" + link + "'");
  m.system.realize(impl_->state, SimTK::Stage::Position);
  const SimTK::Transform X_GB =
      m.matter.getMobilizedBody(it->second.body).getBodyTransform(impl_->state);
  return simbody_internal::ToIsometry(X_GB * it->second.X_BL);
}

Eigen::Vector3d MultibodyModel::PointPosition(const std::string& link,
                                              const Eigen::Vector3d& point) const {
  return LinkPose(link) * point;
}

simbody_internal::SimbodyModel& MultibodyModel::internal() { return *impl_->model; }

}  // namespace marlo::plants
