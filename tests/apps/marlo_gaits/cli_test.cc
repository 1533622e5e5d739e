#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "gait/gait_library.h"
#include "tests/apps/common/program_run.h"

namespace marlo::gait {
namespace {

namespace fs = std::filesystem;
using marlo::testing::ProgramResult;
using ::testing::HasSubstr;

const fs::path kLibrary = fs::path(MARLO_SOURCE_DIR) / "models/gaits/test_periodic.jsonl";

class MarloGaitsCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("marlo_gaits_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ProgramResult Run(std::vector<std::string> args) {
    args.insert(args.begin(), MARLO_GAITS_PROGRAM);
    return marlo::testing::RunProgram(args, dir_ / "io");
  }
  fs::path dir_;
};

TEST_F(MarloGaitsCliTest, RefusesMoreJobsThanThreadsCanServe) {
  const std::string spec =
      (fs::path(MARLO_SOURCE_DIR) / "models/gaits/test_periodic.yaml").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"verify", kLibrary.string(), "--jobs", "100000"},
        std::vector<std::string>{"build", spec, "--out", (dir_ / "x.jsonl").string(), "--jobs",
                                 "100000"}}) {
    const ProgramResult r = Run(args);
    EXPECT_NE(r.exit_code, 0) << args[0];
    EXPECT_EQ(r.term_signal, 0) << args[0];
    EXPECT_FALSE(fs::exists(dir_ / "x.jsonl"));
    EXPECT_THAT(r.err, HasSubstr("--jobs"));
    EXPECT_THAT(r.err, HasSubstr("expected a number of worker threads in [0, 256] (0: all "
                                 "cores), found 100000"));
  }
}

TEST_F(MarloGaitsCliTest, MergeRefusesAnOutputNameBeforeWritingIt) {
  const ProgramResult r = Run({"merge", kLibrary, "--out", dir_ / "m.txt"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("m.txt': expected a file name ending in .jsonl"));
  EXPECT_FALSE(fs::exists(dir_ / "m.txt"));
}

TEST_F(MarloGaitsCliTest, ShowOnAnEmptyLibrarySaysItIsEmpty) {
  WriteGaitLibrary(dir_ / "empty.jsonl", GaitLibrary{});
  const ProgramResult r = Run({"show", dir_ / "empty.jsonl", "--index", "0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("empty.jsonl: the library holds no gait to show"));
}

// A build that did not finish leaves its library marked incomplete: verify
// checks its gaits and fails it, saying why.
TEST_F(MarloGaitsCliTest, VerifyFailsAnIncompleteLibrary) {
  GaitLibrary library = LoadGaitLibrary(kLibrary);
  library.records.resize(2);
  library.complete = false;
  WriteGaitLibrary(dir_ / "partial.jsonl", library);
  const ProgramResult r = Run({"verify", dir_ / "partial.jsonl"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("partial.jsonl: incomplete: the build writing it has not finished"));
  EXPECT_THAT(r.out, HasSubstr("\"complete\":false"));
  library.complete = true;
  WriteGaitLibrary(dir_ / "whole.jsonl", library);
  const ProgramResult whole = Run({"verify", dir_ / "whole.jsonl"});
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
}

}  // namespace
}  // namespace marlo::gait
