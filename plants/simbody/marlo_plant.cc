#include "plants/simbody/marlo_plant.h"

#include <stdexcept>

namespace marlo::plants {

// Per-context engine. Copying a context must not share one engine between
// contexts (they may run in other threads), so a copy starts empty and makes
// its own on first use.
struct MarloPlant::EngineSlot {
  EngineSlot() = default;
  EngineSlot(const EngineSlot&) {}
  EngineSlot& operator=(const EngineSlot&) {
    engine.reset();
    return *this;
  }
  std::shared_ptr<MarloMultibody> engine;
};

MarloPlant::MarloPlant(const RobotDescription& robot, const Terrain& terrain,
                       const MarloPlantOptions& options, std::string name)
    : LeafSystem(std::move(name)),
      robot_(robot),
      terrain_(std::make_shared<const Terrain>(terrain)),
      options_(options),
      prototype_(std::make_unique<MarloMultibody>(robot, terrain, options)) {
  DeclareVectorInputPort("motor_torque", systems::kNumMotors,
                         {{systems::kMotorNames.begin(), systems::kMotorNames.end()}, false});
  DeclareVectorInputPort("external_force", 3, {{"fx", "fy", "fz"}, true});
  DeclareAbstractOutputPort<systems::MarloSensorMessage>("sensors", systems::MarloSensorMessage{},
                                                         &MarloPlant::CalcSensors,
                                                         systems::DirectFeedthrough::None());
  DeclareAbstractOutputPort<MarloGroundTruth>("ground_truth", MarloGroundTruth{},
                                              &MarloPlant::CalcGroundTruth,
                                              systems::DirectFeedthrough::None());
  state_index_ = DeclareAbstractState(prototype_->GetState());
  outputs_index_ = DeclareAbstractState(Outputs{prototype_->Sensors(), prototype_->GroundTruth()});
  engine_index_ = DeclareScratch(EngineSlot{});
  DeclarePeriodicUnrestrictedUpdateEvent(options_.period, options_.period,
                                         Bind(&MarloPlant::Update));
}

MarloPlant::~MarloPlant() = default;

MarloMultibody& MarloPlant::Engine(const systems::Context& context) const {
  EngineSlot& slot = context.get_scratch<EngineSlot>(engine_index_);
  if (!slot.engine) slot.engine = std::make_shared<MarloMultibody>(robot_, *terrain_, options_);
  const MarloPlantState& state = context.get_abstract_state<MarloPlantState>(state_index_);
  if (!slot.engine->HoldsState(state)) slot.engine->SetState(state);
  return *slot.engine;
}

void MarloPlant::Update(const systems::Context& context, systems::State* state) const {
  MarloMultibody& engine = Engine(context);
  const Eigen::VectorXd& tau = motor_torque_input().Eval(context);
  std::array<double, systems::kNumMotors> torque{};
  for (int k = 0; k < systems::kNumMotors; ++k) torque[k] = tau[k];
  Eigen::Vector3d push = Eigen::Vector3d::Zero();
  if (external_force_input().HasValue(context)) push = external_force_input().Eval(context);
  // Advance to the context's time: normally exactly one period.
  const double dt = context.get_time() - engine.time();
  if (!(dt > 0))
    throw std::logic_error("MarloPlant '" + get_name() +
                           "': update at t = " + std::to_string(context.get_time()) +
                           " s but the plant state is at " + std::to_string(engine.time()) + " s");
  engine.Advance(dt, torque, push);
  state->get_mutable_abstract_state<MarloPlantState>(state_index_) = engine.GetState();
  state->get_mutable_abstract_state<Outputs>(outputs_index_) = {engine.Sensors(),
                                                                engine.GroundTruth()};
}

// The outputs are functions of the state, computed once when the state is
// made (an update, SetPose) and kept beside it: reading them never touches
// the engine, which at an instant with updates may already hold the next
// state.
void MarloPlant::CalcSensors(const systems::Context& context,
                             systems::MarloSensorMessage* out) const {
  *out = context.get_abstract_state<Outputs>(outputs_index_).sensors;
}

void MarloPlant::CalcGroundTruth(const systems::Context& context, MarloGroundTruth* out) const {
  *out = context.get_abstract_state<Outputs>(outputs_index_).ground_truth;
}

void MarloPlant::SetPose(systems::Context* context, const MarloPose& pose) const {
  ValidateContext(*context);
  prototype_->SetPose(pose, context->get_time());
  context->get_mutable_abstract_state<MarloPlantState>(state_index_) = prototype_->GetState();
  context->get_mutable_abstract_state<Outputs>(outputs_index_) = {prototype_->Sensors(),
                                                                  prototype_->GroundTruth()};
}

MarloPose MarloPlant::StandingPose(double leg_length, double x, double y, double foot_sink) const {
  return prototype_->StandingPose(leg_length, x, y, foot_sink);
}

const MarloPlantState& MarloPlant::GetPlantState(const systems::Context& context) const {
  return context.get_abstract_state<MarloPlantState>(state_index_);
}

}  // namespace marlo::plants
