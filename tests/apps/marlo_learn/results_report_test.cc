#include "apps/marlo_learn/results_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace marlo::apps {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The evaluation pipeline end to end on shortened runs: every section is
// written with a row per run and its figures exist.
TEST(ResultsReportTest, QuickReportWritesEverySection) {
  const fs::path dir = fs::path(MARLO_BINARY_DIR) / "test_tmp/marlo_learn_report";
  fs::remove_all(dir);
  ResultsReportOptions options;
  options.policies_dir = fs::path(MARLO_SOURCE_DIR) / "models/policies";
  options.out = dir / "docs/results.md";
  options.work_dir = dir / "work";
  options.quick = true;
  ASSERT_EQ(WriteResultsReport(options), 0);
  std::ifstream in(options.out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  for (const char* section :
       {"## 1. Fit on the testing set", "## 2. Speed tracking", "## 3. A 200 N push",
        "### The push envelope", "## 4. +-10 deg slopes"}) {
    EXPECT_THAT(page, HasSubstr(section));
  }
  for (const char* row :
       {"| speed_nn |", "| speed_svr |", "| terrain_bili forward |", "| terrain_bili slope_up10 |",
        "| speed_li | forward |", "| transition_nn+speed_li | backward |"}) {
    EXPECT_THAT(page, HasSubstr(row));
  }
  EXPECT_TRUE(fs::exists(dir / "work/tracking_speed_li/summary.json"));
  EXPECT_TRUE(fs::exists(dir / "docs/images/speed_li_test_alpha.csv"));
}

}  // namespace
}  // namespace marlo::apps
