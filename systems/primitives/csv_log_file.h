#pragma once
// A log written to disk row by row as a run goes, so memory stays bounded
// whatever the run's length (VectorLogSink::StreamSamples feeds it).
//
// The rows go to "<path>.partial" and Commit renames that file over <path>,
// so a reader never takes a half-written log for a finished one: a killed run
// leaves "<path>.partial", which says what it is. The first failed write (a
// full disk) removes the partial file at once, freeing its space for the
// files written after it (summary.json), and is reported by error() and
// Commit; later rows are dropped.

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace marlo::systems {

class CsvLogFile {
 public:
  // Writes the header "time,<column names>". Throws std::runtime_error
  // naming the file if it cannot be created.
  CsvLogFile(std::filesystem::path path, const std::vector<std::string>& column_names);
  ~CsvLogFile();  // removes the partial file unless committed
  CsvLogFile(const CsvLogFile&) = delete;
  CsvLogFile& operator=(const CsvLogFile&) = delete;

  // One row "t,v0,v1,..." (%.9g). Never throws: a failure is kept in error().
  void Append(double time, const Eigen::VectorXd& values);
  // Flushes to disk and renames the partial file over path(). Throws
  // std::runtime_error naming the file if any write failed.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path partial_path() const;
  long rows() const { return rows_; }
  const std::string& error() const { return error_; }  // empty while all is well

 private:
  void Write(const char* data, std::size_t size);
  void Fail(const std::string& what);
  void FlushBuffer();

  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;  // rows not yet written, at most about kBufferSize
  long rows_ = 0;
  std::string error_;
  bool committed_ = false;
};

}  // namespace marlo::systems
