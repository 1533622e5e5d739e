#include "systems/primitives/csv_log_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace marlo::systems {
namespace {

constexpr std::size_t kBufferSize = 1 << 16;  // bytes written at once

}  // namespace

CsvLogFile::CsvLogFile(std::filesystem::path path, const std::vector<std::string>& column_names)
    : path_(std::move(path)) {
  if (path_.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(path_.parent_path(), error);
    if (error) {
      throw std::runtime_error("cannot write '" + path_.string() +
                               "': cannot create its folder: " + error.message());
    }
  }
  const std::filesystem::path partial = partial_path();
  fd_ = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot write '" + partial.string() + "': " + std::strerror(errno));
  }
  buffer_.reserve(kBufferSize + 4096);
  buffer_ = "time";
  for (const std::string& name : column_names) buffer_ += "," + name;
  buffer_ += "\n";
}

CsvLogFile::~CsvLogFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(partial_path().c_str());
}

std::filesystem::path CsvLogFile::partial_path() const {
  return std::filesystem::path(path_.string() + ".partial");
}

void CsvLogFile::Append(double time, const Eigen::VectorXd& values) {
  if (!error_.empty()) return;
  char number[32];
  std::snprintf(number, sizeof(number), "%.9g", time);
  buffer_ += number;
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    std::snprintf(number, sizeof(number), ",%.9g", values[j]);
    buffer_ += number;
  }
  buffer_ += "\n";
  ++rows_;
  if (buffer_.size() >= kBufferSize) FlushBuffer();
}

void CsvLogFile::FlushBuffer() {
  Write(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void CsvLogFile::Write(const char* data, std::size_t size) {
  std::size_t written = 0;
  while (written < size && error_.empty()) {
    const ssize_t n = ::write(fd_, data + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Fail(std::string("cannot write '") + partial_path().string() +
           "': " + (n < 0 ? std::strerror(errno) : "nothing written"));
      return;
    }
    written += static_cast<std::size_t>(n);
  }
}

void CsvLogFile::Fail(const std::string& what) {
  error_ = what + " (after " + std::to_string(rows_) + " rows)";
  buffer_.clear();
  buffer_.shrink_to_fit();
  ::close(fd_);
  fd_ = -1;
  ::unlink(partial_path().c_str());
}

void CsvLogFile::Commit() {
  if (committed_) return;
  if (error_.empty()) FlushBuffer();
  if (error_.empty() && ::fsync(fd_) != 0 && errno != EINVAL) {
    Fail("cannot flush '" + partial_path().string() + "': " + std::strerror(errno));
  }
  if (error_.empty()) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
      Fail("cannot close '" + partial_path().string() + "': " + std::strerror(errno));
    }
  }
  if (!error_.empty()) throw std::runtime_error(error_);
  if (::rename(partial_path().c_str(), path_.c_str()) != 0) {
    Fail("cannot rename '" + partial_path().string() + "' to '" + path_.string() +
         "': " + std::strerror(errno));
    throw std::runtime_error(error_);
  }
  committed_ = true;
}

}  // namespace marlo::systems
