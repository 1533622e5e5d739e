#include "render/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <string>

namespace marlo::render {

std::filesystem::path TemporarySiblingPath(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.stem().string() + "." + std::to_string(::getpid()) + "." +
                           std::to_string(counter++) + ".partial" + target.extension().string();
  return target.parent_path() / name;
}

}  // namespace marlo::render
