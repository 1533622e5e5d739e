#pragma once
// Graphviz export of any system: a leaf is a record with its inputs on the
// left and outputs on the right; a diagram is a cluster of its subsystems
// with an edge per connection, recursively.

#include <filesystem>
#include <string>

#include "systems/framework/system.h"

namespace marlo::systems {

std::string ToGraphviz(const System& system);

// Writes the DOT text to `dot_path` (atomically). When the `dot` program is
// installed and `formats` is non-empty (e.g. {"png", "svg"}), also renders
// each next to it; returns the number of images rendered.
int WriteGraphviz(const System& system, const std::filesystem::path& dot_path,
                  const std::vector<std::string>& formats = {});

}  // namespace marlo::systems
