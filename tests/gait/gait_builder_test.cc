#include "gait/gait_builder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "gait/gait_library.h"
#include "plants/model/urdf_loader.h"

namespace marlo::gait {
namespace {

namespace fs = std::filesystem;

// Two gaits: small enough for a unit test, enough to interrupt in between.
constexpr const char* kTinyGrid = R"(
kind: periodic_grid
speed: {min: 0.2, max: 0.4, step: 0.2}
terrain_height: {min: 0.0, max: 0.0, step: 0.05}
)";

class GaitBuilderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("marlo_gait_builder_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static const plants::RobotDescription& Robot() {
    static const plants::RobotDescription robot =
        plants::LoadRobotDescription(std::string(MARLO_SOURCE_DIR) + "/models/marlo/marlo.urdf");
    return robot;
  }
  fs::path dir_;
};

TEST_F(GaitBuilderTest, InterruptedBuildResumesWithoutLosingOrRepeatingWork) {
  const GaitSpec spec = ParseGaitSpec(kTinyGrid, dir_ / "spec.yaml");
  const fs::path lib = dir_ / "lib.jsonl";
  BuildOptions options;
  options.jobs = 1;
  options.progress = [](const BuildProgress& p) {
    if (p.done == 1) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(BuildGaitLibrary(Robot(), spec, lib, options), std::runtime_error);
  ASSERT_EQ(LoadGaitLibrary(lib).records.size(), 1u);
  const std::string first_id = LoadGaitLibrary(lib).records[0].id;

  options.progress = nullptr;
  const BuildSummary resumed = BuildGaitLibrary(Robot(), spec, lib, options);
  EXPECT_EQ(resumed.shard_tasks, 2);
  EXPECT_EQ(resumed.skipped, 1);
  EXPECT_EQ(resumed.solved, 1);
  EXPECT_EQ(resumed.failed, 0);
  const GaitLibrary done = LoadGaitLibrary(lib);
  ASSERT_EQ(done.records.size(), 2u);
  std::set<std::string> ids;
  for (const GaitRecord& r : done.records) {
    ids.insert(r.id);
    EXPECT_EQ(r.status, "solved");
  }
  EXPECT_TRUE(ids.count(first_id));
  EXPECT_TRUE(ids.count("periodic/v+0.200/h+0.000"));
  EXPECT_TRUE(ids.count("periodic/v+0.400/h+0.000"));

  // A third run has nothing left to do.
  const BuildSummary again = BuildGaitLibrary(Robot(), spec, lib, options);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(again.solved, 0);
  EXPECT_EQ(LoadGaitLibrary(lib).records.size(), 2u);
}

TEST_F(GaitBuilderTest, ShardsPartitionTheTasks) {
  const GaitSpec spec = ParseGaitSpec(kTinyGrid, dir_ / "spec.yaml");
  std::set<std::string> ids;
  std::size_t total = 0;
  for (int k = 0; k < 2; ++k) {
    const fs::path lib = dir_ / ("shard" + std::to_string(k) + ".jsonl");
    BuildOptions options;
    options.shard_index = k;
    options.shard_count = 2;
    options.jobs = 1;
    const BuildSummary s = BuildGaitLibrary(Robot(), spec, lib, options);
    EXPECT_EQ(s.shard_tasks, 1);
    for (const GaitRecord& r : LoadGaitLibrary(lib).records) {
      ids.insert(r.id);
      EXPECT_TRUE(InShard(r.task_index, k, 2));
      ++total;
    }
  }
  EXPECT_EQ(total, 2u);
  EXPECT_EQ(ids.size(), 2u);
  BuildOptions bad;
  bad.shard_index = 2;
  bad.shard_count = 2;
  EXPECT_THROW(BuildGaitLibrary(Robot(), spec, dir_ / "x.jsonl", bad), std::invalid_argument);
}

TEST_F(GaitBuilderTest, AnotherSpecCannotResumeALibrary) {
  const GaitSpec spec = ParseGaitSpec(kTinyGrid, dir_ / "spec.yaml");
  const fs::path lib = dir_ / "lib.jsonl";
  WriteGaitLibrary(lib, GaitLibrary{R"({"kind":"periodic_grid","other":1})", {}});
  try {
    BuildGaitLibrary(Robot(), spec, lib, BuildOptions{});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("was built from another spec"), std::string::npos);
  }
}

TEST(GaitBuilderIdTest, TaskIdDropsTheStepSuffix) {
  GaitRecord r;
  r.kind = GaitKind::kTransition;
  r.id = "transition/v+0.000>v+0.400/h+0.000/p00/s2";
  EXPECT_EQ(TaskIdOf(r), "transition/v+0.000>v+0.400/h+0.000/p00");
  r.kind = GaitKind::kPeriodic;
  r.id = "periodic/v+0.200/h+0.000";
  EXPECT_EQ(TaskIdOf(r), r.id);
}

}  // namespace
}  // namespace marlo::gait
