#pragma once
// Diagram: systems wired together by a DiagramBuilder. A Diagram is itself a
// System, so diagrams nest; its context is the tree of its subsystems'
// contexts. Inputs of subsystems read, on demand, the output they are
// connected to or the diagram input they were exported as.

#include <memory>
#include <string>
#include <vector>

#include "systems/framework/system.h"

namespace marlo::systems {

class Diagram : public System {
 public:
  ~Diagram() override;

  int num_subsystems() const { return static_cast<int>(systems_.size()); }
  const System& get_subsystem(int index) const { return *systems_.at(index); }
  // Throws, listing the names there are, when no subsystem has that name.
  const System& GetSubsystemByName(const std::string& name) const;

  // The context of `subsystem` (a direct or nested subsystem) inside this
  // diagram's context. Throws if `subsystem` is not part of this diagram.
  const Context& GetSubsystemContext(const System& subsystem, const Context& context) const;
  Context& GetMutableSubsystemContext(const System& subsystem, Context* context) const;

  bool HasDirectFeedthrough(int input, int output) const override;
  void CollectLeaves(Context* context, std::vector<LeafAndContext>* leaves) const override;
  const AbstractValue& EvalOutput(const Context& context, int output) const override;

  // The wiring, for inspection and Graphviz.
  struct PortRef {
    int system = -1;  // index of the subsystem
    int port = -1;
  };
  struct Connection {
    PortRef from;  // an output port
    PortRef to;    // an input port
  };
  const std::vector<Connection>& connections() const { return connections_; }
  // Exported input i feeds these subsystem inputs; exported output i comes from one.
  const std::vector<std::vector<PortRef>>& exported_inputs() const { return exported_inputs_; }
  const std::vector<PortRef>& exported_outputs() const { return exported_outputs_; }

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : System(std::move(name)) {}

  enum class SourceKind { kNone, kOutput, kExportedInput };
  struct InputSource {
    SourceKind kind = SourceKind::kNone;
    int system = -1;  // for kOutput
    int index = -1;   // output port (kOutput) or diagram input (kExportedInput)
  };

  const AbstractValue* EvalSubsystemInput(const Context& parent_context, int child_index,
                                          int input) const override;
  std::unique_ptr<Context> DoCreateContext() const override;
  bool FindSubsystemPath(const System& target, std::vector<int>* path) const;

  std::vector<std::unique_ptr<System>> systems_;
  std::vector<std::vector<InputSource>> input_sources_;  // [system][input]
  std::vector<Connection> connections_;
  std::vector<std::vector<PortRef>> exported_inputs_;
  std::vector<PortRef> exported_outputs_;
  std::vector<std::vector<bool>> feedthrough_;  // [diagram input][diagram output]
};

}  // namespace marlo::systems
