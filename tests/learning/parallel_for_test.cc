#include "learning/parallel_for.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace marlo::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ParallelForTest, RunsEveryIndexOnceForAnyNumberOfJobs) {
  for (int jobs : {1, 2, 3, 0}) {
    std::vector<int> runs(17, 0);
    ParallelFor(17, jobs, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
    EXPECT_EQ(runs, std::vector<int>(17, 1)) << jobs << " jobs";
  }
  ParallelFor(0, 2, [](int) { FAIL() << "no task to run"; });
}

TEST(ParallelForTest, RethrowsATasksErrorAndRefusesNegativeJobs) {
  EXPECT_THAT(
      [] {
        ParallelFor(8, 2, [](int i) {
          if (i == 5) throw std::runtime_error("task 5 failed");
        });
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("task 5 failed")));
  EXPECT_THAT([] { ParallelFor(3, -1, [](int) {}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("jobs: expected >= 0")));
  EXPECT_EQ(ResolveJobs(3), 3);
  EXPECT_GE(ResolveJobs(0), 1);
}

}  // namespace
}  // namespace marlo::learning
