#pragma once
// System: the const description of a block with named, typed ports. Leaf
// systems (LeafSystem) compute; diagrams (Diagram) wire systems together.
// Everything that changes lives in a Context made by CreateDefaultContext().

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/port.h"

namespace marlo::systems {

class LeafSystem;

// A leaf system and its context inside a (possibly nested) diagram context.
struct LeafAndContext {
  const LeafSystem* system;
  Context* context;
};

class System {
 public:
  System(const System&) = delete;
  System& operator=(const System&) = delete;
  virtual ~System();

  const std::string& get_name() const { return name_; }
  std::uint64_t id() const { return id_; }

  int num_input_ports() const { return static_cast<int>(inputs_.size()); }
  int num_output_ports() const { return static_cast<int>(outputs_.size()); }
  const InputPort& get_input_port(int index) const;
  const OutputPort& get_output_port(int index) const;
  // Look-up by name; an unknown name throws, listing the names there are.
  const InputPort& GetInputPort(const std::string& name) const;
  const OutputPort& GetOutputPort(const std::string& name) const;
  bool HasInputPort(const std::string& name) const;
  bool HasOutputPort(const std::string& name) const;

  // A fresh context holding the declared defaults, bound to this system.
  std::unique_ptr<Context> CreateDefaultContext() const;

  // Whether output `output` may read input `input` at the same instant.
  virtual bool HasDirectFeedthrough(int input, int output) const = 0;

  // Every leaf system under this one with its context, in a fixed order.
  virtual void CollectLeaves(Context* context, std::vector<LeafAndContext>* leaves) const = 0;

  // Throws unless `context` was created by this system.
  void ValidateContext(const Context& context) const;

  // Framework internals used by ports; not for block authors.
  const AbstractValue* EvalInputOrNull(const Context& context, int input) const;
  virtual const AbstractValue& EvalOutput(const Context& context, int output) const = 0;

 protected:
  explicit System(std::string name);

  InputPort& AddInputPort(std::string name, PortSignature signature,
                          std::vector<std::string> element_names, bool optional);
  OutputPort& AddOutputPort(std::string name, PortSignature signature,
                            std::vector<std::string> element_names);
  // Subclasses allocate their part of a context (state, subcontexts, ...).
  virtual std::unique_ptr<Context> DoCreateContext() const = 0;
  std::unique_ptr<Context> NewEmptyContext() const;
  static void AdoptSubcontext(Context* parent, std::unique_ptr<Context> child) {
    parent->AdoptSubcontext(std::move(child));
  }

 private:
  friend class Diagram;
  // Where an input of a subsystem gets its value from, asked of the parent.
  virtual const AbstractValue* EvalSubsystemInput(const Context& parent_context, int child_index,
                                                  int input) const;
  void CheckUniquePortName(const std::string& name, bool input) const;

  std::string name_;
  std::uint64_t id_;
  std::vector<std::unique_ptr<InputPort>> inputs_;
  std::vector<std::unique_ptr<OutputPort>> outputs_;
};

}  // namespace marlo::systems
