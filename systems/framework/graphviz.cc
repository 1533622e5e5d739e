#include "systems/framework/graphviz.h"

#include <cstdlib>
#include <sstream>

#include "systems/framework/atomic_file.h"
#include "systems/framework/diagram.h"

namespace marlo::systems {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<' || c == '>' || c == '{' || c == '}' || c == '|' || c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string PortLabel(const PortBase& port) {
  std::string label = port.get_name();
  if (port.kind() == PortKind::kVector) label += " [" + std::to_string(port.size()) + "]";
  return Escape(label);
}

// Node id of a system inside the DOT graph, unique by its id.
std::string NodeId(const System& system) { return "s" + std::to_string(system.id()); }

std::string InputAnchor(const System& system, int port);
std::string OutputAnchor(const System& system, int port);

void EmitSystem(const System& system, std::ostringstream& out, const std::string& indent) {
  const auto* diagram = dynamic_cast<const Diagram*>(&system);
  if (diagram == nullptr) {
    out << indent << NodeId(system) << " [shape=record, label=\"{{";
    for (int i = 0; i < system.num_input_ports(); ++i) {
      out << (i ? "|" : "") << "<u" << i << "> " << PortLabel(system.get_input_port(i));
    }
    out << "}|" << Escape(system.get_name()) << "|{";
    for (int i = 0; i < system.num_output_ports(); ++i) {
      out << (i ? "|" : "") << "<y" << i << "> " << PortLabel(system.get_output_port(i));
    }
    out << "}}\"];\n";
    return;
  }
  out << indent << "subgraph cluster_" << NodeId(system) << " {\n";
  out << indent << "  label=\"" << Escape(system.get_name()) << "\";\n";
  out << indent << "  style=rounded;\n";
  // The diagram's own ports as small nodes on its border.
  for (int i = 0; i < system.num_input_ports(); ++i) {
    out << indent << "  " << NodeId(system) << "_u" << i << " [shape=cds, label=\""
        << PortLabel(system.get_input_port(i)) << "\"];\n";
  }
  for (int i = 0; i < system.num_output_ports(); ++i) {
    out << indent << "  " << NodeId(system) << "_y" << i << " [shape=cds, label=\""
        << PortLabel(system.get_output_port(i)) << "\"];\n";
  }
  for (int s = 0; s < diagram->num_subsystems(); ++s) {
    EmitSystem(diagram->get_subsystem(s), out, indent + "  ");
  }
  for (const auto& c : diagram->connections()) {
    out << indent << "  " << OutputAnchor(diagram->get_subsystem(c.from.system), c.from.port)
        << " -> " << InputAnchor(diagram->get_subsystem(c.to.system), c.to.port) << ";\n";
  }
  for (std::size_t i = 0; i < diagram->exported_inputs().size(); ++i) {
    for (const auto& dest : diagram->exported_inputs()[i]) {
      out << indent << "  " << NodeId(system) << "_u" << i << " -> "
          << InputAnchor(diagram->get_subsystem(dest.system), dest.port) << ";\n";
    }
  }
  for (std::size_t i = 0; i < diagram->exported_outputs().size(); ++i) {
    const auto& source = diagram->exported_outputs()[i];
    out << indent << "  " << OutputAnchor(diagram->get_subsystem(source.system), source.port)
        << " -> " << NodeId(system) << "_y" << i << ";\n";
  }
  out << indent << "}\n";
}

std::string InputAnchor(const System& system, int port) {
  if (dynamic_cast<const Diagram*>(&system)) return NodeId(system) + "_u" + std::to_string(port);
  return NodeId(system) + ":u" + std::to_string(port);
}

std::string OutputAnchor(const System& system, int port) {
  if (dynamic_cast<const Diagram*>(&system)) return NodeId(system) + "_y" + std::to_string(port);
  return NodeId(system) + ":y" + std::to_string(port);
}

}  // namespace

std::string ToGraphviz(const System& system) {
  std::ostringstream out;
  out << "digraph \"" << Escape(system.get_name()) << "\" {\n";
  out << "  rankdir=LR;\n  node [fontsize=10];\n  edge [fontsize=9];\n";
  EmitSystem(system, out, "  ");
  out << "}\n";
  return out.str();
}

int WriteGraphviz(const System& system, const std::filesystem::path& dot_path,
                  const std::vector<std::string>& formats) {
  WriteFileAtomically(dot_path, ToGraphviz(system));
  if (formats.empty() || std::system("command -v dot >/dev/null 2>&1") != 0) return 0;
  int rendered = 0;
  for (const std::string& format : formats) {
    std::filesystem::path image = dot_path;
    image.replace_extension(format);
    const std::string command =
        "dot -T" + format + " '" + dot_path.string() + "' -o '" + image.string() + "' 2>/dev/null";
    if (std::system(command.c_str()) == 0) ++rendered;
  }
  return rendered;
}

}  // namespace marlo::systems
