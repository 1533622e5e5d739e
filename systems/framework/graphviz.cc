#include "systems/framework/graphviz.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <sstream>
#include <string>
#include <vector>

#include "systems/framework/atomic_file.h"
#include "systems/framework/diagram.h"

extern char** environ;

namespace marlo::systems {
namespace {

// Runs Graphviz's dot, silenced; false when it is not installed or fails.
// Spawned directly rather than through std::system, which ignores SIGINT in
// the caller while the child runs: a Ctrl-C then would be lost.
bool RunDot(std::vector<std::string> arguments) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return false;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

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
  int rendered = 0;
  for (const std::string& format : formats) {
    std::filesystem::path image = dot_path;
    image.replace_extension(format);
    if (RunDot({"dot", "-T" + format, dot_path.string(), "-o", image.string()})) ++rendered;
  }
  return rendered;
}

}  // namespace marlo::systems
