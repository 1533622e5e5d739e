#pragma once
// Writing files so that a reader never sees half of one: the content goes to
// a temporary file in the same folder, is flushed to disk, then renamed over
// the target. A crash leaves the old file (or none), never a torn one.

#include <filesystem>
#include <string>
#include <string_view>

namespace marlo::systems {

// Writes `content` to `path` atomically; creates missing parent folders.
// Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; throws std::runtime_error naming the path on failure.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace marlo::systems
