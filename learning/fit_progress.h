#pragma once
// How far a regressor's fit is: `done` of `total` units of work (restarts of
// a network, LIBSVM trainings), reported after each unit from whichever
// thread finished it, one call at a time.

#include <functional>
#include <mutex>

namespace marlo::learning {

struct FitProgress {
  int done = 0, total = 0;
};
using FitProgressCallback = std::function<void(const FitProgress&)>;

// Counts finished units for a callback (which may be empty); thread-safe.
class FitProgressCounter {
 public:
  FitProgressCounter(FitProgressCallback callback, int total);
  void Finished(int units = 1);

 private:
  FitProgressCallback callback_;
  std::mutex mutex_;
  FitProgress progress_;
};

}  // namespace marlo::learning
