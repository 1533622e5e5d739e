#include "diagrams/walking_simulation.h"

#include "systems/controllers/lateral_foot_placement.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "diagrams/controller_loop.h"
#include "diagrams/operator_command_source.h"
#include "diagrams/walking_log_vector.h"
#include "gait/gait_library.h"
#include "plants/model/urdf_loader.h"
#include "plants/rigid/planar_rigid_model.h"
#include "systems/controllers/lateral_foot_placement.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/push_disturbance.h"

namespace marlo::diagrams {
namespace {

std::filesystem::path InitialStateLibrary(const WalkingSimulationConfig& config) {
  if (!config.initial_state_library.empty()) return config.initial_state_library;
  if (config.controller.policy.extension() == ".jsonl") return config.controller.policy;
  // models/marlo/marlo.urdf -> models/gaits/train_periodic.jsonl
  return config.controller.urdf.parent_path().parent_path() / "gaits" / "train_periodic.jsonl";
}

// The post-impact state of a periodic gait at `speed` on flat ground,
// interpolated linearly between the library's two solved periodic gaits that
// bracket it (as the interpolation policy does with alpha; starting from a
// neighbouring gait's state instead makes a transient the controller may not
// survive), placed with its stance (right) foot on the terrain at x = 0.
// The gait whose post-impact state a walk starts in.
double StartingGaitSpeed(const WalkingSimulationConfig& config) {
  return std::isfinite(config.initial_gait_speed) ? config.initial_gait_speed
                                                  : config.speed_profile.front().speed;
}

plants::MarloPose InitialPose(const plants::RobotDescription& robot, const plants::Terrain& terrain,
                              const std::filesystem::path& library, double speed, bool planar,
                              const gait::StatePerturbation& perturbation) {
  const gait::GaitLibrary gaits = gait::LoadGaitLibrary(library);
  const gait::GaitRecord* below = nullptr;
  const gait::GaitRecord* above = nullptr;
  for (const auto& record : gaits.records) {
    if (record.kind != gait::GaitKind::kPeriodic || record.status != "solved" ||
        std::abs(record.features.terrain_height) > 1e-9) {
      continue;
    }
    const double v = record.features.commanded_speed;
    if (v <= speed && (!below || v > below->features.commanded_speed)) below = &record;
    if (v >= speed && (!above || v < above->features.commanded_speed)) above = &record;
  }
  if (!below) below = above;
  if (!above) above = below;
  if (below == nullptr) {
    throw std::invalid_argument(library.string() +
                                ": no solved periodic gait on flat ground for the initial state");
  }
  const double v0 = below->features.commanded_speed, v1 = above->features.commanded_speed;
  const double w = v1 > v0 ? (speed - v0) / (v1 - v0) : 0.0;
  plants::PlanarVector q = (1 - w) * below->q0 + w * above->q0;
  plants::PlanarVector dq = (1 - w) * below->qdot0 + w * above->qdot0;
  perturbation.ApplyTo(q, dq);
  const plants::PlanarRigidModel model(robot);
  const plants::MotorVector angles = plants::PlanarRigidModel::MotorAngles(q);
  const plants::MotorVector rates = plants::PlanarRigidModel::MotorAngles(dq);
  const Eigen::Vector2d hip = model.HipPosition(q);
  const Eigen::Vector2d hip_velocity = model.HipVelocity(q, dq);

  plants::MarloPose pose;
  const double foot_y = planar ? 0.0 : -0.1831;
  // The stance foot sinks 1 mm so it carries the weight from the first tick.
  const double ground = terrain.Height(0.0, foot_y) + model.foot_radius() - 1e-3;
  pose.torso_position = Eigen::Vector3d(hip.x(), 0.0, ground + hip.y());
  pose.torso_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitY()));
  // 3D: the nominal frontal sway's speed at the step's start (negative:
  // towards the right stance foot at -y), so the first step does not begin by
  // falling sideways.
  const double lateral =
      planar ? 0.0 : systems::NominalLateralSpeed(0.0, -foot_y, hip.y(), gait::kStepDuration);
  pose.torso_linear_velocity = Eigen::Vector3d(hip_velocity.x(), lateral, hip_velocity.y());
  pose.torso_angular_velocity = Eigen::Vector3d(0.0, dq[0], 0.0);
  using namespace systems;
  pose.motor_angle[kRightMotorA] = angles[plants::planar_motor::kStanceA];
  pose.motor_angle[kRightMotorB] = angles[plants::planar_motor::kStanceB];
  pose.motor_angle[kLeftMotorA] = angles[plants::planar_motor::kSwingA];
  pose.motor_angle[kLeftMotorB] = angles[plants::planar_motor::kSwingB];
  pose.motor_rate[kRightMotorA] = rates[plants::planar_motor::kStanceA];
  pose.motor_rate[kRightMotorB] = rates[plants::planar_motor::kStanceB];
  pose.motor_rate[kLeftMotorA] = rates[plants::planar_motor::kSwingA];
  pose.motor_rate[kLeftMotorB] = rates[plants::planar_motor::kSwingB];
  return pose;
}

}  // namespace

std::unique_ptr<systems::Context> WalkingSimulation::CreateInitialContext() const {
  auto context = diagram->CreateDefaultContext();
  plant->SetPose(&diagram->GetMutableSubsystemContext(*plant, context.get()), initial_pose);
  return context;
}

WalkingSimulation MakeWalkingSimulation(const WalkingSimulationConfig& config) {
  using namespace systems;
  if (config.speed_profile.empty()) {
    throw std::invalid_argument(
        "WalkingSimulationConfig: speed_profile needs at least one segment");
  }
  const plants::RobotDescription robot = plants::LoadRobotDescription(config.controller.urdf);
  plants::MarloPlantOptions plant_options = config.plant;
  plant_options.planar = config.controller.planar;
  auto terrain = std::make_shared<const plants::Terrain>(config.terrain);

  WalkingSimulation sim;
  DiagramBuilder builder("walking_simulation");
  auto* plant = builder.AddSystem<plants::MarloPlant>(robot, *terrain, plant_options, "plant");
  const ControllerLoop loop =
      AddControllerLoop(builder, config.controller, config.speed_profile, config.log_period,
                        terrain, plant->sensors_output(), plant->motor_torque_input());
  std::vector<PushEvent> pushes;
  for (const Push& push : config.pushes) pushes.push_back({push.start, push.duration, push.force});
  auto* disturbance = builder.AddSystem<PushDisturbance>("push", pushes);
  builder.Connect(disturbance->force_output(), plant->external_force_input());
  builder.Connect(plant->ground_truth_output(), loop.log_row->GetInputPort("ground_truth"));
  builder.Connect(disturbance->force_output(), loop.log_row->GetInputPort("push"));
  builder.ExportOutput(plant->ground_truth_output(), "ground_truth");

  sim.plant = plant;
  sim.controller = loop.controller;
  sim.log = loop.log;
  sim.initial_pose =
      InitialPose(robot, *terrain, InitialStateLibrary(config), StartingGaitSpeed(config),
                  plant_options.planar, config.initial_perturbation);
  sim.diagram = builder.Build();
  return sim;
}

plants::MarloPose InitialWalkingPose(const WalkingSimulationConfig& config) {
  if (config.speed_profile.empty()) {
    throw std::invalid_argument(
        "WalkingSimulationConfig: speed_profile needs at least one segment");
  }
  return InitialPose(plants::LoadRobotDescription(config.controller.urdf), config.terrain,
                     InitialStateLibrary(config), StartingGaitSpeed(config),
                     config.controller.planar, config.initial_perturbation);
}

}  // namespace marlo::diagrams
