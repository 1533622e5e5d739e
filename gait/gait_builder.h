#pragma once
// Builds a gait library from a spec: every task of one shard, on a pool of
// worker threads (each with its own copy of the model), resumable.
//
// Resume: the library is appended record by record (gait_library.h); a
// restarted build skips every task whose records are already there (solved,
// or tried and failed, unless retry_failed), drops a torn last line and any
// multi-step task whose steps were only partly written, and carries on.
//
// Warm starts: periodic tasks run in order of distance from the grid's
// centre, each from the nearest gait solved so far (in grid units of speed and
// height); a failed warm start is retried cold.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gait/gait_spec.h"
#include "plants/model/robot_description.h"

namespace marlo::gait {

struct BuildProgress {
  int done = 0;   // tasks finished in this run
  int total = 0;  // tasks to do in this run
  int solved = 0;
  int failed = 0;
  double elapsed = 0;  // s
  std::string last_id;
  std::string last_status;
};

struct BuildOptions {
  int shard_index = 0;  // 0-based
  int shard_count = 1;
  int jobs = 0;  // worker threads; 0 = all cores
  bool retry_failed = false;
  bool warm_start = true;  // false: every periodic gait from the geometric guess
  // Called after each task, serialized.
  std::function<void(const BuildProgress&)> progress;
};

struct BuildSummary {
  int shard_tasks = 0;  // tasks in this shard
  int skipped = 0;      // already present
  int solved = 0;
  int failed = 0;
  double wall_time = 0;               // s
  std::vector<std::string> failures;  // "id: status"
};

// Throws std::invalid_argument for a bad shard or jobs value, and SpecError
// if a transition spec names gaits its periodic library does not hold.
BuildSummary BuildGaitLibrary(const plants::RobotDescription& robot, const GaitSpec& spec,
                              const std::filesystem::path& library, const BuildOptions& options);

// The tasks of shard k of n (0-based): every n-th task, so shards mix easy
// and hard grid points.
bool InShard(int task_index, int shard_index, int shard_count);

// The task id a record belongs to (multi-step records drop "/s<k>").
std::string TaskIdOf(const GaitRecord& record);

}  // namespace marlo::gait
