#pragma once
// DiagramBuilder: adds systems, connects ports, exports the diagram's own
// inputs and outputs, and builds the Diagram once. Every check names the
// systems and ports involved, what was expected and what was found:
//  - Connect: output to input of the same kind, size and C++ type; an input
//    is fed by exactly one source; both systems must belong to this builder.
//  - Build: every required input is connected or exported (optional inputs
//    may stay open); no algebraic loop through the declared direct
//    feedthrough (reported as the chain of ports); names are unique.

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "systems/framework/diagram.h"

namespace marlo::systems {

class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram");
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;
  ~DiagramBuilder();

  // Takes ownership; returns the system for wiring. Names must be unique.
  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(std::move(system)));
    return raw;
  }
  template <class S, class... Args>
  S* AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }

  void Connect(const OutputPort& output, const InputPort& input);
  // Exports `input` as a diagram input named `name`. Exporting several
  // inputs under one name feeds them all from that diagram input (they must
  // carry the same kind, size and type). Returns the diagram input's index.
  int ExportInput(const InputPort& input, const std::string& name);
  int ExportOutput(const OutputPort& output, const std::string& name);

  bool HasSystem(const std::string& name) const;
  // Builds the diagram; the builder is used up afterwards.
  std::unique_ptr<Diagram> Build();

 private:
  void AddSystemImpl(std::unique_ptr<System> system);
  int IndexOf(const System& system, const std::string& what) const;
  void CheckUsable() const;
  void CheckInputFree(const InputPort& input) const;
  void CheckNoAlgebraicLoop() const;

  std::string name_;
  bool built_ = false;
  std::vector<std::unique_ptr<System>> systems_;
  std::vector<Diagram::Connection> connections_;
  std::map<std::pair<int, int>, std::string> fed_inputs_;  // (system, input) -> by what
  std::vector<std::string> input_names_;
  std::vector<std::vector<Diagram::PortRef>> exported_inputs_;
  std::vector<std::string> output_names_;
  std::vector<Diagram::PortRef> exported_outputs_;
};

}  // namespace marlo::systems
