#include "apps/marlo_learn/policy_test_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace marlo::apps {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const fs::path kModels = fs::path(MARLO_SOURCE_DIR) / "models";

TEST(PolicyTestReportTest, ShippedSpeedPolicyAgainstTheTestingLibrary) {
  const fs::path out = fs::path(MARLO_BINARY_DIR) / "test_tmp/marlo_learn/speed_li";
  fs::remove_all(out.parent_path());
  fs::create_directories(out.parent_path());
  PolicyTestOptions options;
  options.policy = kModels / "policies/speed_li.json";
  options.data = {kModels / "gaits/test_periodic.jsonl"};
  options.out_prefix = out;
  const PolicyTestResult r = TestPolicy(options);
  // The policy's own filter: the flat-ground gaits, v = -1.2 .. 1.2 by 0.1.
  EXPECT_EQ(r.evaluation.data.features.rows(), 25);
  // The 13 testing gaits at training speeds are not held out.
  EXPECT_EQ(r.evaluation.held_out_count, 12);
  const auto summary = nlohmann::json::parse(r.summary_json);
  for (const char* key : {"min_r2", "max_rmse_deg", "max_qd_rmse_deg", "held_out", "records"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["method"], "linear_interpolation");
  EXPECT_GT(summary["max_qd_rmse_deg"].get<double>(), 0.0);
  for (const char* suffix : {"_alpha.csv", "_qd.csv", "_fit.csv"}) {
    EXPECT_TRUE(fs::exists(out.string() + suffix)) << suffix;
  }
}

TEST(PolicyTestReportTest, NamesTheDataFileWhenNothingIsHeldOut) {
  PolicyTestOptions options;
  options.policy = kModels / "policies/speed_li.json";
  options.data = {kModels / "gaits/train_periodic.jsonl"};  // the training data itself
  EXPECT_THAT([&] { TestPolicy(options); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "train_periodic.jsonl: every testing record coincides with a training record")));
}

}  // namespace
}  // namespace marlo::apps
