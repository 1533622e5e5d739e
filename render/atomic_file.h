#pragma once
// Files are written to a temporary name in the destination's own folder and
// renamed over the destination once complete, so a reader never sees half a
// PNG or half a video, and a failed run leaves the previous file untouched.

#include <cstdint>
#include <filesystem>
#include <span>

namespace marlo::render {

// A name next to `target` that no other writer uses: ".<name>.<pid>.<n>.partial<ext>".
// The original extension is kept last so tools that infer the format from
// the name (ffmpeg) still can.
std::filesystem::path TemporarySiblingPath(const std::filesystem::path& target);

// Writes `bytes` to `target` atomically; throws std::runtime_error naming the
// file and the system error on failure.
void WriteFileAtomically(const std::filesystem::path& target, std::span<const std::uint8_t> bytes);

}  // namespace marlo::render
