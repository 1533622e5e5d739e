#include "render/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace marlo::render {

std::filesystem::path TemporarySiblingPath(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.stem().string() + "." + std::to_string(::getpid()) + "." +
                           std::to_string(counter++) + ".partial" + target.extension().string();
  return target.parent_path() / name;
}

void WriteFileAtomically(const std::filesystem::path& target, std::span<const std::uint8_t> bytes) {
  const std::filesystem::path temporary = TemporarySiblingPath(target);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("cannot write " + target.string() + ": opening " + temporary.string() +
                             " failed: " + std::strerror(errno));
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::filesystem::remove(temporary);
    throw std::runtime_error("cannot write " + target.string() + ": " +
                             std::strerror(written ? errno : write_errno));
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw std::runtime_error("cannot write " + target.string() + ": renaming " +
                             temporary.string() + " failed: " + error.message());
  }
}

}  // namespace marlo::render
