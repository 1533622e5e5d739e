#include "systems/framework/leaf_system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marlo::systems {

LeafSystem::LeafSystem(std::string name) : System(std::move(name)) {}

LeafSystem::~LeafSystem() = default;

const InputPort& LeafSystem::DeclareVectorInputPort(std::string name, int size,
                                                    InputPortOptions options) {
  if (size < 0) {
    throw std::invalid_argument("System '" + get_name() + "': input port '" + name +
                                "' has negative size " + std::to_string(size));
  }
  if (!options.element_names.empty() && static_cast<int>(options.element_names.size()) != size) {
    throw std::invalid_argument("System '" + get_name() + "': input port '" + name + "' has " +
                                std::to_string(options.element_names.size()) +
                                " element names for size " + std::to_string(size));
  }
  return AddInputPort(std::move(name),
                      PortSignature{PortKind::kVector, size, typeid(Eigen::VectorXd)},
                      std::move(options.element_names), options.optional);
}

const OutputPort& LeafSystem::DeclareVectorOutputPort(std::string name, int size, VectorCalc calc,
                                                      DirectFeedthrough feedthrough,
                                                      std::vector<std::string> element_names) {
  if (size < 0) {
    throw std::invalid_argument("System '" + get_name() + "': output port '" + name +
                                "' has negative size " + std::to_string(size));
  }
  if (!element_names.empty() && static_cast<int>(element_names.size()) != size) {
    throw std::invalid_argument("System '" + get_name() + "': output port '" + name + "' has " +
                                std::to_string(element_names.size()) + " element names for size " +
                                std::to_string(size));
  }
  const std::string system = get_name();
  const std::string port = name;
  AbstractCalc wrapped = [calc = std::move(calc), size, system, port](const Context& context,
                                                                      AbstractValue* value) {
    auto& vector = value->get_mutable_value<Eigen::VectorXd>();
    calc(context, &vector);
    if (vector.size() != size) {
      throw std::logic_error("System '" + system + "': output port '" + port +
                             "' produced a vector of size " + std::to_string(vector.size()) +
                             " but is declared with size " + std::to_string(size));
    }
  };
  return AddAbstractOutput(
      std::move(name), PortSignature{PortKind::kVector, size, typeid(Eigen::VectorXd)},
      std::move(element_names), AbstractValue::Make<Eigen::VectorXd>(Eigen::VectorXd::Zero(size)),
      std::move(wrapped), std::move(feedthrough));
}

const OutputPort& LeafSystem::AddAbstractOutput(std::string name, PortSignature signature,
                                                std::vector<std::string> element_names,
                                                std::unique_ptr<AbstractValue> model,
                                                AbstractCalc calc, DirectFeedthrough feedthrough) {
  const OutputPort& port =
      AddOutputPort(std::move(name), std::move(signature), std::move(element_names));
  output_decls_.push_back(OutputDecl{std::move(calc), std::move(model), std::move(feedthrough)});
  return port;
}

bool LeafSystem::HasDirectFeedthrough(int input, int output) const {
  const InputPort& in = get_input_port(input);
  const OutputDecl& decl = output_decls_.at(get_output_port(output).get_index());
  if (decl.feedthrough.all()) return true;
  for (const std::string& name : decl.feedthrough.inputs()) {
    if (!HasInputPort(name)) {
      throw std::logic_error(
          "System '" + get_name() + "': output port '" + get_output_port(output).get_name() +
          "' declares direct feedthrough from unknown input port '" + name + "'");
    }
    if (name == in.get_name()) return true;
  }
  return false;
}

void LeafSystem::CollectLeaves(Context* context, std::vector<LeafAndContext>* leaves) const {
  ValidateContext(*context);
  leaves->push_back(LeafAndContext{this, context});
}

const AbstractValue& LeafSystem::EvalOutput(const Context& context, int output) const {
  ValidateContext(context);
  Context::OutputMemo& memo = context.output_memos_.at(output);
  const std::uint64_t epoch = context.epoch();
  if (memo.value && memo.epoch == epoch) return *memo.value;
  if (memo.computing) {
    throw std::logic_error("System '" + get_name() + "': output port '" +
                           get_output_port(output).get_name() +
                           "' depends on itself at one instant (an algebraic loop the declared "
                           "direct feedthrough did not show); fix the feedthrough declarations");
  }
  const OutputDecl& decl = output_decls_[output];
  if (!memo.value) memo.value = decl.model->Clone();
  memo.computing = true;
  try {
    decl.calc(context, memo.value.get());
  } catch (...) {
    memo.computing = false;
    memo.epoch = ~std::uint64_t{0};
    throw;
  }
  memo.computing = false;
  memo.epoch = epoch;
  return *memo.value;
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& initial_value) {
  if (continuous_declared_) {
    throw std::logic_error("System '" + get_name() + "': continuous state declared twice");
  }
  continuous_declared_ = true;
  initial_continuous_ = initial_value;
}

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& initial_value) {
  initial_discrete_.push_back(initial_value);
  return static_cast<int>(initial_discrete_.size()) - 1;
}

int LeafSystem::DeclareNumericParameter(const Eigen::VectorXd& default_value) {
  default_parameters_.push_back(default_value);
  return static_cast<int>(default_parameters_.size()) - 1;
}

void LeafSystem::CheckPeriod(const std::string& system, double period, double offset) {
  if (!(period > 0) || !std::isfinite(period)) {
    throw std::invalid_argument("System '" + system + "': an event period must be positive, got " +
                                std::to_string(period));
  }
  if (!(offset >= 0) || !std::isfinite(offset)) {
    throw std::invalid_argument("System '" + system +
                                "': an event offset must be non-negative, got " +
                                std::to_string(offset));
  }
}

void LeafSystem::DeclarePeriodicPublishEvent(double period, double offset,
                                             PublishCallback callback) {
  CheckPeriod(get_name(), period, offset);
  EventHandler handler;
  handler.kind = EventKind::kPublish;
  handler.publish = std::move(callback);
  periodic_events_.push_back(PeriodicEvent{period, offset, std::move(handler)});
}

void LeafSystem::DeclarePeriodicDiscreteUpdateEvent(double period, double offset,
                                                    DiscreteUpdateCallback callback) {
  CheckPeriod(get_name(), period, offset);
  EventHandler handler;
  handler.kind = EventKind::kDiscreteUpdate;
  handler.discrete = std::move(callback);
  periodic_events_.push_back(PeriodicEvent{period, offset, std::move(handler)});
}

void LeafSystem::DeclarePeriodicUnrestrictedUpdateEvent(double period, double offset,
                                                        UnrestrictedUpdateCallback callback) {
  CheckPeriod(get_name(), period, offset);
  EventHandler handler;
  handler.kind = EventKind::kUnrestrictedUpdate;
  handler.unrestricted = std::move(callback);
  periodic_events_.push_back(PeriodicEvent{period, offset, std::move(handler)});
}

void LeafSystem::DeclarePerStepPublishEvent(PublishCallback callback) {
  per_step_.push_back(std::move(callback));
}

void LeafSystem::DeclareInitializationPublishEvent(PublishCallback callback) {
  EventHandler handler;
  handler.kind = EventKind::kPublish;
  handler.publish = std::move(callback);
  initialization_.push_back(std::move(handler));
}

void LeafSystem::DeclareInitializationDiscreteUpdateEvent(DiscreteUpdateCallback callback) {
  EventHandler handler;
  handler.kind = EventKind::kDiscreteUpdate;
  handler.discrete = std::move(callback);
  initialization_.push_back(std::move(handler));
}

void LeafSystem::DeclareInitializationUnrestrictedUpdateEvent(UnrestrictedUpdateCallback callback) {
  EventHandler handler;
  handler.kind = EventKind::kUnrestrictedUpdate;
  handler.unrestricted = std::move(callback);
  initialization_.push_back(std::move(handler));
}

void LeafSystem::DeclareWitnessFunction(std::string name, WitnessDirection direction,
                                        std::function<double(const Context&)> guard,
                                        UnrestrictedUpdateCallback on_trigger) {
  if (!guard) {
    throw std::invalid_argument("System '" + get_name() + "': witness function '" + name +
                                "' needs a guard");
  }
  witnesses_.push_back(
      WitnessFunction{std::move(name), direction, std::move(guard), std::move(on_trigger)});
}

void LeafSystem::CalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const {
  ValidateContext(context);
  derivatives->resize(num_continuous_states());
  DoCalcTimeDerivatives(context, derivatives);
}

void LeafSystem::DoCalcTimeDerivatives(const Context&, Eigen::VectorXd* derivatives) const {
  if (num_continuous_states() > 0) {
    throw std::logic_error("System '" + get_name() +
                           "' declares continuous state but does not override "
                           "DoCalcTimeDerivatives");
  }
  derivatives->resize(0);
}

std::unique_ptr<Context> LeafSystem::DoCreateContext() const {
  std::unique_ptr<Context> context = NewEmptyContext();
  State& state = context->state_;
  state.continuous_ = initial_continuous_;
  state.discrete_ = DiscreteValues(initial_discrete_);
  for (const auto& value : initial_abstract_) state.abstract_.push_back(value->Clone());
  context->parameters_ = default_parameters_;
  for (const auto& value : scratch_models_) context->scratch_.push_back(value->Clone());
  return context;
}

}  // namespace marlo::systems
