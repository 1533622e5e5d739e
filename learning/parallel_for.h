#pragma once
// Runs task(0) .. task(count - 1) on up to `jobs` threads (0: one per
// hardware thread). Each index runs exactly once; which thread runs it does
// not matter to a task that writes only its own result slot, so the results
// are the same for every number of jobs. The first exception a task throws
// is rethrown after all threads have stopped; the remaining tasks are skipped.

#include <functional>

namespace marlo::learning {

// The number of threads `jobs` stands for: 0 -> the hardware's, else jobs.
int ResolveJobs(int jobs);

void ParallelFor(int count, int jobs, const std::function<void(int)>& task);

}  // namespace marlo::learning
