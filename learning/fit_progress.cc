#include "learning/fit_progress.h"

namespace marlo::learning {

FitProgressCounter::FitProgressCounter(FitProgressCallback callback, int total)
    : callback_(std::move(callback)), progress_{0, total} {
  if (callback_) callback_(progress_);
}

void FitProgressCounter::Finished(int units) {
  const std::lock_guard<std::mutex> lock(mutex_);
  progress_.done += units;
  if (callback_) callback_(progress_);
}

}  // namespace marlo::learning
