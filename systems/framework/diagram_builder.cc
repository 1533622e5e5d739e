#include "systems/framework/diagram_builder.h"

#include <functional>
#include <set>
#include <stdexcept>
#include <tuple>

namespace marlo::systems {
namespace {

std::string Describe(const PortBase& port) {
  return "'" + port.FullName() + "' (" + port.signature().Describe() + ")";
}

void CheckCompatible(const PortBase& from, const PortBase& to, const std::string& builder) {
  const PortSignature& a = from.signature();
  const PortSignature& b = to.signature();
  if (a.kind != b.kind || a.type != b.type || (a.kind == PortKind::kVector && a.size != b.size)) {
    throw std::invalid_argument("DiagramBuilder '" + builder + "': cannot connect " +
                                Describe(from) + " to " + Describe(to) + ": input expects " +
                                b.Describe() + ", output provides " + a.Describe());
  }
}

}  // namespace

DiagramBuilder::DiagramBuilder(std::string name) : name_(std::move(name)) {}

DiagramBuilder::~DiagramBuilder() = default;

void DiagramBuilder::CheckUsable() const {
  if (built_) {
    throw std::logic_error("DiagramBuilder '" + name_ +
                           "': Build() was already called; a builder builds one diagram");
  }
}

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system) {
  CheckUsable();
  if (!system) throw std::invalid_argument("DiagramBuilder '" + name_ + "': null system");
  if (HasSystem(system->get_name())) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': a system named '" +
                                system->get_name() +
                                "' was already added; system names must be unique");
  }
  systems_.push_back(std::move(system));
}

bool DiagramBuilder::HasSystem(const std::string& name) const {
  for (const auto& system : systems_) {
    if (system->get_name() == name) return true;
  }
  return false;
}

int DiagramBuilder::IndexOf(const System& system, const std::string& what) const {
  for (int i = 0; i < static_cast<int>(systems_.size()); ++i) {
    if (systems_[i].get() == &system) return i;
  }
  throw std::invalid_argument("DiagramBuilder '" + name_ + "': " + what + " belongs to system '" +
                              system.get_name() + "', which was not added to this builder");
}

void DiagramBuilder::CheckInputFree(const InputPort& input) const {
  const int system = IndexOf(input.get_system(), "input port '" + input.FullName() + "'");
  auto it = fed_inputs_.find({system, input.get_index()});
  if (it != fed_inputs_.end()) {
    throw std::invalid_argument("DiagramBuilder '" + name_ + "': input port " + Describe(input) +
                                " is already fed by " + it->second +
                                "; an input takes exactly one source");
  }
}

void DiagramBuilder::Connect(const OutputPort& output, const InputPort& input) {
  CheckUsable();
  const int from = IndexOf(output.get_system(), "output port '" + output.FullName() + "'");
  const int to = IndexOf(input.get_system(), "input port '" + input.FullName() + "'");
  CheckCompatible(output, input, name_);
  CheckInputFree(input);
  fed_inputs_[{to, input.get_index()}] = "output port '" + output.FullName() + "'";
  connections_.push_back(Diagram::Connection{{from, output.get_index()}, {to, input.get_index()}});
}

int DiagramBuilder::ExportInput(const InputPort& input, const std::string& name) {
  CheckUsable();
  const int system = IndexOf(input.get_system(), "input port '" + input.FullName() + "'");
  CheckInputFree(input);
  int index = -1;
  for (int i = 0; i < static_cast<int>(input_names_.size()); ++i) {
    if (input_names_[i] == name) index = i;
  }
  if (index < 0) {
    index = static_cast<int>(input_names_.size());
    input_names_.push_back(name);
    exported_inputs_.emplace_back();
  } else {
    const Diagram::PortRef& first = exported_inputs_[index].front();
    CheckCompatible(systems_[first.system]->get_input_port(first.port), input, name_);
  }
  exported_inputs_[index].push_back({system, input.get_index()});
  fed_inputs_[{system, input.get_index()}] = "diagram input '" + name_ + "." + name + "'";
  return index;
}

int DiagramBuilder::ExportOutput(const OutputPort& output, const std::string& name) {
  CheckUsable();
  const int system = IndexOf(output.get_system(), "output port '" + output.FullName() + "'");
  for (const std::string& existing : output_names_) {
    if (existing == name) {
      throw std::invalid_argument("DiagramBuilder '" + name_ + "': an output named '" + name +
                                  "' was already exported");
    }
  }
  output_names_.push_back(name);
  exported_outputs_.push_back({system, output.get_index()});
  return static_cast<int>(output_names_.size()) - 1;
}

// Nodes are ports: inputs feed the outputs of their own system that declare
// direct feedthrough from them; outputs feed the inputs connected to them.
// A cycle among these edges is an algebraic loop.
void DiagramBuilder::CheckNoAlgebraicLoop() const {
  struct Node {
    int system;
    int port;
    bool is_input;
    bool operator<(const Node& o) const {
      return std::tie(system, port, is_input) < std::tie(o.system, o.port, o.is_input);
    }
  };
  std::map<std::pair<int, int>, std::vector<int>> consumers;  // (system, output) -> inputs idx
  std::vector<Diagram::PortRef> consumer_ports;
  for (const auto& c : connections_) {
    consumers[{c.from.system, c.from.port}].push_back(static_cast<int>(consumer_ports.size()));
    consumer_ports.push_back(c.to);
  }
  auto successors = [&](const Node& node) {
    std::vector<Node> next;
    const System& system = *systems_[node.system];
    if (node.is_input) {
      for (int out = 0; out < system.num_output_ports(); ++out) {
        if (system.HasDirectFeedthrough(node.port, out)) next.push_back({node.system, out, false});
      }
    } else {
      auto it = consumers.find({node.system, node.port});
      if (it != consumers.end()) {
        for (int k : it->second)
          next.push_back({consumer_ports[k].system, consumer_ports[k].port, true});
      }
    }
    return next;
  };
  auto name_of = [&](const Node& node) {
    const System& system = *systems_[node.system];
    return node.is_input ? system.get_input_port(node.port).FullName()
                         : system.get_output_port(node.port).FullName();
  };

  std::map<Node, int> color;  // 0 new, 1 on the stack, 2 done
  std::vector<Node> stack;
  std::function<void(const Node&)> visit = [&](const Node& node) {
    color[node] = 1;
    stack.push_back(node);
    for (const Node& next : successors(node)) {
      const int c = color[next];
      if (c == 1) {
        std::string chain;
        bool in_loop = false;
        for (const Node& n : stack) {
          if (!(n < next) && !(next < n)) in_loop = true;
          if (in_loop) chain += name_of(n) + " -> ";
        }
        chain += name_of(next);
        throw std::invalid_argument("DiagramBuilder '" + name_ +
                                    "': algebraic loop through direct feedthrough: " + chain +
                                    "; break it with a system without direct feedthrough (a "
                                    "discrete or continuous state, a zero-order hold)");
      }
      if (c == 0) visit(next);
    }
    stack.pop_back();
    color[node] = 2;
  };
  for (int s = 0; s < static_cast<int>(systems_.size()); ++s) {
    for (int out = 0; out < systems_[s]->num_output_ports(); ++out) {
      Node node{s, out, false};
      if (color[node] == 0) visit(node);
    }
  }
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  CheckUsable();
  // Required inputs must be fed.
  std::string missing;
  for (int s = 0; s < static_cast<int>(systems_.size()); ++s) {
    const System& system = *systems_[s];
    for (int i = 0; i < system.num_input_ports(); ++i) {
      const InputPort& input = system.get_input_port(i);
      if (!input.is_optional() && !fed_inputs_.count({s, i})) {
        missing += (missing.empty() ? "" : ", ") + Describe(input);
      }
    }
  }
  if (!missing.empty()) {
    throw std::invalid_argument("DiagramBuilder '" + name_ +
                                "': required input ports are not connected: " + missing +
                                "; connect or export each (or declare it optional)");
  }
  CheckNoAlgebraicLoop();
  built_ = true;

  std::unique_ptr<Diagram> diagram(new Diagram(name_));
  diagram->input_sources_.resize(systems_.size());
  for (std::size_t s = 0; s < systems_.size(); ++s) {
    diagram->input_sources_[s].resize(systems_[s]->num_input_ports());
  }
  for (const auto& c : connections_) {
    diagram->input_sources_[c.to.system][c.to.port] = {Diagram::SourceKind::kOutput, c.from.system,
                                                       c.from.port};
  }
  for (std::size_t i = 0; i < exported_inputs_.size(); ++i) {
    const Diagram::PortRef& first = exported_inputs_[i].front();
    const InputPort& model = systems_[first.system]->get_input_port(first.port);
    bool optional = true;
    for (const auto& dest : exported_inputs_[i]) {
      optional = optional && systems_[dest.system]->get_input_port(dest.port).is_optional();
      diagram->input_sources_[dest.system][dest.port] = {Diagram::SourceKind::kExportedInput, -1,
                                                         static_cast<int>(i)};
    }
    diagram->AddInputPort(input_names_[i], model.signature(), model.element_names(), optional);
  }
  for (std::size_t i = 0; i < exported_outputs_.size(); ++i) {
    const Diagram::PortRef& source = exported_outputs_[i];
    const OutputPort& model = systems_[source.system]->get_output_port(source.port);
    diagram->AddOutputPort(output_names_[i], model.signature(), model.element_names());
  }

  // The diagram's own feedthrough: can exported input i reach exported output j?
  std::map<std::pair<int, int>, std::vector<Diagram::PortRef>> consumers;
  for (const auto& c : connections_) consumers[{c.from.system, c.from.port}].push_back(c.to);
  diagram->feedthrough_.assign(exported_inputs_.size(),
                               std::vector<bool>(exported_outputs_.size(), false));
  for (std::size_t i = 0; i < exported_inputs_.size(); ++i) {
    std::set<std::pair<int, int>> reached_outputs;
    std::set<std::pair<int, int>> seen_inputs;
    std::vector<Diagram::PortRef> work = exported_inputs_[i];
    while (!work.empty()) {
      Diagram::PortRef in = work.back();
      work.pop_back();
      if (!seen_inputs.insert({in.system, in.port}).second) continue;
      const System& system = *systems_[in.system];
      for (int out = 0; out < system.num_output_ports(); ++out) {
        if (!system.HasDirectFeedthrough(in.port, out)) continue;
        if (!reached_outputs.insert({in.system, out}).second) continue;
        auto it = consumers.find({in.system, out});
        if (it != consumers.end()) work.insert(work.end(), it->second.begin(), it->second.end());
      }
    }
    for (std::size_t j = 0; j < exported_outputs_.size(); ++j) {
      diagram->feedthrough_[i][j] =
          reached_outputs.count({exported_outputs_[j].system, exported_outputs_[j].port}) > 0;
    }
  }

  diagram->connections_ = std::move(connections_);
  diagram->exported_inputs_ = std::move(exported_inputs_);
  diagram->exported_outputs_ = std::move(exported_outputs_);
  diagram->systems_ = std::move(systems_);
  return diagram;
}

}  // namespace marlo::systems
