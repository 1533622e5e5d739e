// marlo-learn: fit gait policies from gait libraries, test them against a
// testing library, and run the paper's evaluation (docs/results.md).
//
//   marlo-learn train SPEC.yaml --out POLICY.json [--jobs J]
//   marlo-learn test POLICY.json [--data TEST.jsonl [--data TEST2.jsonl]] [--out PREFIX]
//     (without --data: the testing libraries the policy's spec names)
//   marlo-learn report [--policies DIR] [--out docs/results.md]

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "apps/common/progress_bar.h"
#include "apps/marlo_learn/policy_test_report.h"
#include "apps/marlo_learn/results_report.h"
#include "learning/policy_file.h"
#include "learning/policy_spec.h"
#include "learning/regression_metrics.h"

namespace {

namespace fs = std::filesystem;
using namespace marlo;

int Train(const fs::path& spec_file, const fs::path& out, int jobs) {
  learning::PolicySpec spec = learning::LoadPolicySpec(spec_file);
  if (jobs < 0) throw std::invalid_argument("--jobs: expected >= 0, found " + std::to_string(jobs));
  // On a terminal a bar with an ETA; in a log one line when the fit starts
  // and one when it ends.
  apps::ProgressBar bar;
  const learning::FitProgressCallback progress = [&](const learning::FitProgress& p) {
    if (p.done == 0) bar.Stage("fit " + spec.name, p.total);
    bar.Update(p.done);
  };
  spec.mlp.jobs = spec.svr.jobs = jobs;
  spec.mlp.progress = spec.svr.progress = progress;
  const learning::PolicyFile policy = learning::TrainPolicy(spec);
  bar.Finish();
  learning::WritePolicyFile(out, policy);
  std::printf("%s: %s policy '%s' on %ld training records (features:", out.c_str(),
              policy.regressor->kind().c_str(), policy.name.c_str(),
              static_cast<long>(policy.training_features.rows()));
  for (const auto& f : policy.regressor->feature_names()) std::printf(" %s", f.c_str());
  std::printf("), fitted in %.3f s\n", policy.fit_seconds);
  return 0;
}

int Test(const fs::path& policy, const std::vector<fs::path>& data, const fs::path& out_prefix) {
  apps::PolicyTestOptions options;
  options.policy = policy;
  options.data = data;
  options.out_prefix = out_prefix;
  const apps::PolicyTestResult r = apps::TestPolicy(options);
  const auto& m = r.evaluation.metrics;
  std::printf("%s on %zu testing libraries: %ld records, %d held out\n", policy.c_str(),
              data.empty() ? r.policy.testing_libraries.size() : data.size(),
              static_cast<long>(r.evaluation.data.features.rows()), r.evaluation.held_out_count);
  std::printf("  lowest R^2 %.5f, largest alpha RMSE %.4f deg, largest q^d RMSE %.4f deg\n",
              m.min_r2, m.max_rmse, r.evaluation.max_qd_rmse_deg);
  if (!out_prefix.empty()) {
    std::printf("  wrote %s_alpha.csv, _qd.csv, _fit.csv, .png\n", out_prefix.c_str());
  }
  std::printf("%s\n", r.summary_json.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fit, test and evaluate MARLO gait policies"};
  app.require_subcommand(1);
  fs::path spec, out, policy, test_out, policies_dir = "models/policies",
                                        report_out = "docs/results.md";
  std::vector<fs::path> data;
  bool quick = false;
  CLI::App* train = app.add_subcommand("train", "fit a policy from a training spec");
  train->add_option("spec", spec, "training spec (YAML)")->required()->check(CLI::ExistingFile);
  train->add_option("--out", out, "policy file to write (.json)")->required();
  int jobs = 0;
  train->add_option("--jobs", jobs,
                    "threads for the fit's restarts, folds and grid points (0: one per hardware "
                    "thread); the fit is the same for any number");
  CLI::App* test = app.add_subcommand("test", "R^2 and RMSE of a policy on a testing library");
  test->add_option("policy", policy, "policy file")->required()->check(CLI::ExistingFile);
  test->add_option("--data", data,
                   "testing gait library (.jsonl); default: the policy's testing.libraries")
      ->check(CLI::ExistingFile);
  test->add_option("--out", test_out, "prefix of the CSV files and the figure");
  CLI::App* report = app.add_subcommand("report", "run the evaluation and write the results page");
  report->add_option("--policies", policies_dir, "folder of the policies and their specs");
  report->add_option("--out", report_out,
                     "results page (Markdown); figures go to images/ beside it");
  report->add_flag("--quick", quick, "shorter simulations (a smoke test of the pipeline)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*train) return Train(spec, out, jobs);
    if (*test) return Test(policy, data, test_out);
    if (*report) {
      apps::ResultsReportOptions options;
      options.policies_dir = policies_dir;
      options.out = report_out;
      options.quick = quick;
      return apps::WriteResultsReport(options);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marlo-learn: %s\n", e.what());
    return 1;
  }
  return 0;
}
