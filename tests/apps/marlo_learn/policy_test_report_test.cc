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

// The dense libraries' interpolation policies on their own testing set (the
// specs' testing.libraries, used when no --data is given): the goal of
// docs/results.md, R^2 >= 0.99 and RMSE <= 0.2 deg on every alpha element of
// the held-out gaits, which the paper's grid misses at the optimal family's
// bends (docs/learning.md).
TEST(PolicyTestReportTest, DensePoliciesMeetTheGoalOnTheirOwnTestingSet) {
  struct Case {
    const char* policy;
    Eigen::Index records;
    int held_out;
  };
  for (const Case& c : {Case{"speed_li_dense", 97, 48}, Case{"terrain_bili_dense", 3201, 2368}}) {
    PolicyTestOptions options;
    options.policy = kModels / "policies" / (std::string(c.policy) + ".json");
    const PolicyTestResult r = TestPolicy(options);
    ASSERT_EQ(r.data.size(), 1u);
    EXPECT_EQ(r.data[0].filename(), "test_periodic_dense.jsonl");
    EXPECT_EQ(r.evaluation.data.features.rows(), c.records) << c.policy;
    EXPECT_EQ(r.evaluation.held_out_count, c.held_out) << c.policy;
    EXPECT_GE(r.evaluation.metrics.min_r2, 0.99) << c.policy;
    EXPECT_LE(r.evaluation.metrics.max_rmse, 0.2) << c.policy;
  }
}

TEST(PolicyTestReportTest, NamesThePolicyWhenThereIsNoTestingLibrary) {
  PolicyTestOptions options;
  options.policy = kModels / "policies/speed_li.json";  // its spec names no testing set
  EXPECT_THAT([&] { TestPolicy(options); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("speed_li.json: no testing library given and the policy names none")));
  // The fallback; a library none of whose records passes the policy's filter
  // (speed_li takes periodic gaits only) is not counted as tested on.
  options.default_data = {kModels / "gaits/test_transition.jsonl",
                          kModels / "gaits/test_periodic.jsonl"};
  const PolicyTestResult r = TestPolicy(options);
  EXPECT_EQ(r.evaluation.held_out_count, 12);
  ASSERT_EQ(r.data.size(), 1u);
  EXPECT_EQ(r.data[0].filename(), "test_periodic.jsonl");
}

}  // namespace
}  // namespace marlo::apps
