#pragma once
// The gait-library file format (version 1; docs/gait-design.md).
//
// A library LIB.jsonl is JSON Lines: one GaitRecord per line, a flat object
// of scalar fields (pandas.read_json(LIB, lines=True) gives one row per gait,
// one column per field). Beside it, LIB.meta.json holds
//   {"format": "marlo-gait-library", "version": 1, "spec": {...build spec...},
//    "joint_order": [...], "feature_names": [...], "alpha_names": [...],
//    "margin_names": [...], "fields": [...every record key, in order...]}.
// Whole libraries are written atomically (temp file in the same folder, then
// rename). Builds append one record at a time with flush + fsync, so a crash
// loses at most a torn last line, which the reader reports and drops.
//
// Failed optimizations never enter a library: they go, in the same line
// format, to LIB.failed.jsonl, so a resumed build knows they were tried.

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "gait/gait_record.h"
#include "systems/framework/atomic_file.h"

namespace marlo::gait {

// Files are written through the framework's atomic writer.
using systems::WriteFileAtomically;

inline constexpr int kGaitLibraryVersion = 1;
inline constexpr std::string_view kGaitLibraryFormat = "marlo-gait-library";

// LIB.jsonl -> LIB.meta.json and LIB.failed.jsonl. Throws
// std::invalid_argument if the library path does not end in ".jsonl".
std::filesystem::path SidecarPath(const std::filesystem::path& library);
std::filesystem::path FailureLogPath(const std::filesystem::path& library);

struct GaitLibrary {
  // The build spec as canonical JSON text ("{}" if none).
  std::string spec_json = "{}";
  std::vector<GaitRecord> records;
  // False while a build is writing it (side-car "complete": false) and after
  // a build that did not finish; a side-car without the key is complete.
  bool complete = true;
};

// What a record's fields may hold (GaitRecordFromJsonLine refuses the rest):
// angles and Bezier coefficients within two turns, rates, speeds and the
// step duration within what any walk reaches, indices within an int.
inline constexpr double kMaxAngle = 4 * 3.14159265358979323846;  // rad
inline constexpr double kMaxRate = 100;                          // rad/s
inline constexpr double kMaxSpeed = 10;                          // m/s
inline constexpr double kMaxTerrainHeight = 1;                   // m, the next footfall
inline constexpr double kMinStepDuration = 0.05;                 // s
inline constexpr double kMaxStepDuration = 5;                    // s
inline constexpr int kMaxStepCount = 1000;
inline constexpr int kMaxRecordIndex = 1'000'000'000;

// What the reader noticed without refusing the file.
struct ReadReport {
  std::size_t lines = 0;  // records read
  bool torn_tail = false;
  std::string message;  // names the file and line of a torn tail
};

// One record <-> one line (no trailing newline). `where` prefixes error
// messages, e.g. "lib.jsonl:12". Parsing refuses missing fields, wrong types,
// null / non-finite numbers, values outside the ranges above, an unknown kind
// and unknown keys, naming the field and what was expected.
std::string GaitRecordToJsonLine(const GaitRecord& record);
GaitRecord GaitRecordFromJsonLine(std::string_view line, const std::string& where);

// Reads a JSON Lines file of records. A last line without its newline is a
// torn append: dropped and reported in `report`, or, without a report to
// receive it, refused (std::runtime_error naming the file and line), so that
// no caller loses a gait unseen. Any bad complete line throws
// std::runtime_error naming file and line.
std::vector<GaitRecord> ReadGaitRecords(const std::filesystem::path& path,
                                        ReadReport* report = nullptr);

// Loads LIB.jsonl with its side-car, refusing a missing side-car, another
// format or version, alpha names that do not match this build's 30, every
// bad record (see above) and an id given twice. Throws std::runtime_error
// naming the file.
GaitLibrary LoadGaitLibrary(const std::filesystem::path& library, ReadReport* report = nullptr);

// Writes text to path atomically (temp file in the same folder, fsync, rename).

// Writes both files atomically, records sorted by (task_index, step_index),
// the side-car saying whether the library is complete.
void WriteGaitLibrary(const std::filesystem::path& library, const GaitLibrary& gaits);

// The side-car JSON text for a spec.
std::string SidecarJson(const std::string& spec_json, bool complete = true);

// Appends records to a library under construction, one fsync'ed line each.
// Open() creates the side-car (atomically) or checks that the existing one
// has the same spec, reads what is already there (dropping a torn tail by an
// atomic rewrite), marks the library incomplete, and then accepts appends
// (in the order they finish). Finish() rewrites it sorted and complete.
// Thread-safe.
class GaitLibraryAppender {
 public:
  GaitLibraryAppender(const std::filesystem::path& library, const std::string& spec_json);
  ~GaitLibraryAppender();
  GaitLibraryAppender(const GaitLibraryAppender&) = delete;
  GaitLibraryAppender& operator=(const GaitLibraryAppender&) = delete;

  // Records present when the library was opened (solved and failed).
  const std::vector<GaitRecord>& existing_solved() const { return existing_solved_; }
  const std::vector<GaitRecord>& existing_failed() const { return existing_failed_; }
  const ReadReport& report() const { return report_; }

  // A record whose status is "solved" goes to the library, any other to the
  // failure log.
  void Append(const GaitRecord& record);
  // Several records in one write (the steps of one multi-step optimization).
  void Append(const std::vector<GaitRecord>& records);

  // Atomically rewrites the library with only `solved` (e.g. to drop a
  // partly written multi-step group) and continues appending after it.
  void ReplaceSolved(const std::vector<GaitRecord>& solved);
  // Atomically rewrites the failure log with only `failed` (e.g. without the
  // failures a retry has now solved).
  void ReplaceFailed(const std::vector<GaitRecord>& failed);
  // The build is over: the library is rewritten sorted by (task_index,
  // step_index) and marked complete. No append after it.
  void Finish();

 private:
  std::FILE* OpenForAppend(const std::filesystem::path& path);
  std::filesystem::path library_;
  std::string spec_json_;
  std::vector<GaitRecord> existing_solved_;
  std::vector<GaitRecord> existing_failed_;
  ReadReport report_;
  std::mutex mutex_;
  std::FILE* solved_file_ = nullptr;
  std::FILE* failed_file_ = nullptr;
};

}  // namespace marlo::gait
