#include "systems/framework/diagram.h"

#include <stdexcept>

namespace marlo::systems {

Diagram::~Diagram() = default;

const System& Diagram::GetSubsystemByName(const std::string& name) const {
  std::string names;
  for (const auto& system : systems_) {
    if (system->get_name() == name) return *system;
    names += (names.empty() ? "'" : ", '") + system->get_name() + "'";
  }
  throw std::out_of_range("Diagram '" + get_name() + "' has no subsystem named '" + name +
                          "'; it has " + (names.empty() ? "none" : names));
}

bool Diagram::FindSubsystemPath(const System& target, std::vector<int>* path) const {
  for (int i = 0; i < num_subsystems(); ++i) {
    const System& child = *systems_[i];
    path->push_back(i);
    if (&child == &target) return true;
    if (const auto* nested = dynamic_cast<const Diagram*>(&child)) {
      if (nested->FindSubsystemPath(target, path)) return true;
    }
    path->pop_back();
  }
  return false;
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& context) const {
  ValidateContext(context);
  std::vector<int> path;
  if (!FindSubsystemPath(subsystem, &path)) {
    throw std::invalid_argument("System '" + subsystem.get_name() + "' is not part of diagram '" +
                                get_name() + "'");
  }
  const Context* current = &context;
  for (int index : path) current = &current->subcontext(index);
  return *current;
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* context) const {
  context->Invalidate();
  return const_cast<Context&>(GetSubsystemContext(subsystem, *context));
}

bool Diagram::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  get_output_port(output);
  return feedthrough_[input][output];
}

void Diagram::CollectLeaves(Context* context, std::vector<LeafAndContext>* leaves) const {
  ValidateContext(*context);
  for (int i = 0; i < num_subsystems(); ++i) {
    systems_[i]->CollectLeaves(&context->get_mutable_subcontext(i), leaves);
  }
}

const AbstractValue& Diagram::EvalOutput(const Context& context, int output) const {
  ValidateContext(context);
  const PortRef& source = exported_outputs_.at(output);
  return systems_[source.system]->EvalOutput(context.subcontext(source.system), source.port);
}

const AbstractValue* Diagram::EvalSubsystemInput(const Context& parent_context, int child_index,
                                                 int input) const {
  const InputSource& source = input_sources_[child_index][input];
  switch (source.kind) {
    case SourceKind::kOutput:
      return &systems_[source.system]->EvalOutput(parent_context.subcontext(source.system),
                                                  source.index);
    case SourceKind::kExportedInput:
      return EvalInputOrNull(parent_context, source.index);
    case SourceKind::kNone:
      break;
  }
  return nullptr;
}

std::unique_ptr<Context> Diagram::DoCreateContext() const {
  std::unique_ptr<Context> context = NewEmptyContext();
  for (const auto& system : systems_) {
    AdoptSubcontext(context.get(), system->CreateDefaultContext());
  }
  return context;
}

}  // namespace marlo::systems
