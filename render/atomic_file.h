#pragma once
// Videos are written to a temporary name in the destination's own folder and
// renamed over the destination once complete, so a reader never sees half a
// video, and a failed run leaves the previous file untouched (PNGs and other
// files go through systems/framework/atomic_file.h).

#include <filesystem>

namespace marlo::render {

// A name next to `target` that no other writer uses: ".<name>.<pid>.<n>.partial<ext>".
// The original extension is kept last so tools that infer the format from
// the name (ffmpeg) still can.
std::filesystem::path TemporarySiblingPath(const std::filesystem::path& target);

}  // namespace marlo::render
