#include "systems/primitives/csv_log_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/atomic_file.h"

namespace marlo::systems {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TempFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("marlo_csv_log_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CsvLogFileTest, RowsGoToThePartialFileUntilCommitted) {
  const fs::path dir = TempFolder("commit");
  {
    CsvLogFile log(dir / "log.csv", {"x", "y"});
    log.Append(0, Eigen::Vector2d(1, 2));
    log.Append(0.5, Eigen::Vector2d(-1.5, 1e-10));
    EXPECT_TRUE(fs::exists(dir / "log.csv.partial"));
    EXPECT_FALSE(fs::exists(dir / "log.csv"));
    log.Commit();
    EXPECT_EQ(log.rows(), 2);
    EXPECT_TRUE(log.error().empty());
  }
  EXPECT_EQ(ReadFile(dir / "log.csv"), "time,x,y\n0,1,2\n0.5,-1.5,1e-10\n");
  EXPECT_FALSE(fs::exists(dir / "log.csv.partial"));
  fs::remove_all(dir);
}

TEST(CsvLogFileTest, AnUncommittedLogLeavesNothing) {
  const fs::path dir = TempFolder("abandon");
  {
    CsvLogFile log(dir / "log.csv", {"x"});
    log.Append(0, Eigen::VectorXd::Ones(1));
  }
  EXPECT_FALSE(fs::exists(dir / "log.csv.partial"));
  EXPECT_FALSE(fs::exists(dir / "log.csv"));
  fs::remove_all(dir);
}

// /dev/full fails every write with ENOSPC, as a full disk does.
TEST(CsvLogFileTest, AFullDiskIsReportedAndThePartialFileRemoved) {
  const fs::path dir = TempFolder("full");
  fs::create_symlink("/dev/full", dir / "log.csv.partial");
  CsvLogFile log(dir / "log.csv", {"x"});
  const Eigen::VectorXd row = Eigen::VectorXd::Constant(1, 0.123456789);
  for (int i = 0; i < 10000; ++i) log.Append(i, row);  // past one buffer
  EXPECT_THAT(log.error(), HasSubstr("No space left on device"));
  EXPECT_THAT(log.error(), HasSubstr("log.csv.partial"));
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "log.csv.partial")));
  EXPECT_THAT([&] { log.Commit(); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("No space left on device")));
  EXPECT_FALSE(fs::exists(dir / "log.csv"));
  fs::remove_all(dir);
}

TEST(CsvLogFileTest, AFolderThatCannotBeCreatedIsNamed) {
  EXPECT_THAT([] { CsvLogFile log("/proc/no/such/log.csv", {"x"}); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("cannot write '/proc/no/such/log.csv'")));
}

}  // namespace
}  // namespace marlo::systems
