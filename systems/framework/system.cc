#include "systems/framework/system.h"

#include <atomic>
#include <sstream>
#include <stdexcept>

namespace marlo::systems {
namespace {

std::uint64_t NextSystemId() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

template <class Ports>
std::string ListNames(const Ports& ports) {
  std::string out;
  for (const auto& port : ports) out += (out.empty() ? "" : ", ") + ("'" + port->get_name() + "'");
  return out.empty() ? "none" : out;
}

}  // namespace

std::string PortSignature::Describe() const {
  if (kind == PortKind::kVector) return "vector of size " + std::to_string(size);
  return "abstract value of type " + PrettyTypeName(type.name());
}

std::string PortBase::FullName() const { return system_->get_name() + "." + name_; }

System::System(std::string name) : name_(std::move(name)), id_(NextSystemId()) {
  if (name_.empty()) throw std::invalid_argument("System: a system needs a non-empty name");
  if (name_.find_first_of(". \t\n\"") != std::string::npos) {
    throw std::invalid_argument("System: name '" + name_ +
                                "' may not contain '.', quotes or white space");
  }
}

System::~System() = default;

const InputPort& System::get_input_port(int index) const {
  if (index < 0 || index >= num_input_ports()) {
    throw std::out_of_range("System '" + name_ + "': input port index " + std::to_string(index) +
                            " out of range (it has " + std::to_string(num_input_ports()) + ")");
  }
  return *inputs_[index];
}

const OutputPort& System::get_output_port(int index) const {
  if (index < 0 || index >= num_output_ports()) {
    throw std::out_of_range("System '" + name_ + "': output port index " + std::to_string(index) +
                            " out of range (it has " + std::to_string(num_output_ports()) + ")");
  }
  return *outputs_[index];
}

const InputPort& System::GetInputPort(const std::string& name) const {
  for (const auto& port : inputs_) {
    if (port->get_name() == name) return *port;
  }
  throw std::out_of_range("System '" + name_ + "' has no input port '" + name +
                          "'; its input ports are: " + ListNames(inputs_));
}

const OutputPort& System::GetOutputPort(const std::string& name) const {
  for (const auto& port : outputs_) {
    if (port->get_name() == name) return *port;
  }
  throw std::out_of_range("System '" + name_ + "' has no output port '" + name +
                          "'; its output ports are: " + ListNames(outputs_));
}

bool System::HasInputPort(const std::string& name) const {
  for (const auto& port : inputs_) {
    if (port->get_name() == name) return true;
  }
  return false;
}

bool System::HasOutputPort(const std::string& name) const {
  for (const auto& port : outputs_) {
    if (port->get_name() == name) return true;
  }
  return false;
}

void System::CheckUniquePortName(const std::string& name, bool input) const {
  if (name.empty() || name.find_first_of(". \t\n\"") != std::string::npos) {
    throw std::invalid_argument("System '" + name_ + "': port name '" + name +
                                "' must be non-empty, without '.', quotes or white space");
  }
  if (input ? HasInputPort(name) : HasOutputPort(name)) {
    throw std::invalid_argument("System '" + name_ + "' already has an " +
                                (input ? "input" : "output") + " port named '" + name + "'");
  }
}

InputPort& System::AddInputPort(std::string name, PortSignature signature,
                                std::vector<std::string> element_names, bool optional) {
  CheckUniquePortName(name, true);
  inputs_.push_back(std::make_unique<InputPort>(this, num_input_ports(), std::move(name),
                                                std::move(signature), std::move(element_names),
                                                optional));
  return *inputs_.back();
}

OutputPort& System::AddOutputPort(std::string name, PortSignature signature,
                                  std::vector<std::string> element_names) {
  CheckUniquePortName(name, false);
  outputs_.push_back(std::make_unique<OutputPort>(this, num_output_ports(), std::move(name),
                                                  std::move(signature), std::move(element_names)));
  return *outputs_.back();
}

std::unique_ptr<Context> System::CreateDefaultContext() const {
  std::unique_ptr<Context> context = DoCreateContext();
  context->SetRoot(&context->own_epoch_);
  return context;
}

std::unique_ptr<Context> System::NewEmptyContext() const {
  std::unique_ptr<Context> context(new Context(this, id_, name_));
  context->fixed_inputs_.resize(inputs_.size());
  context->output_memos_.resize(outputs_.size());
  return context;
}

void System::ValidateContext(const Context& context) const {
  if (context.system_id() != id_) {
    throw std::logic_error("System '" + name_ + "' was given the context of system '" +
                           context.system_name() +
                           "'; a context works only with the system that created it");
  }
}

const AbstractValue* System::EvalInputOrNull(const Context& context, int input) const {
  ValidateContext(context);
  if (const auto& fixed = context.fixed_inputs_.at(input)) return fixed.get();
  if (context.parent_ == nullptr) return nullptr;
  return context.parent_->system().EvalSubsystemInput(*context.parent_, context.index_in_parent_,
                                                      input);
}

const AbstractValue* System::EvalSubsystemInput(const Context&, int, int) const { return nullptr; }

}  // namespace marlo::systems
