#pragma once
// `marlo-learn report`: the paper's evaluation (Section VII) on the planar
// simulation, written to a Markdown page with its figures:
//   1. every policy in the policies folder against the testing library
//      (R^2, RMSE, q^d RMSE, evaluation cost; Fig. 6);
//   2. speed tracking of one profile with each speed policy (Fig. 7);
//   3. a 200 N, 0.35 s push forward and backward at 0.5 m/s: settling time
//      and overshoot per policy (Fig. 9);
//   4. +-10 deg slopes at 0.5 m/s: speed held by the speed and the terrain
//      policy (Fig. 10).
// Each run's summary.json and log.csv go to a work folder beside the page, so
// a figure can be checked against its data.

#include <filesystem>

namespace marlo::apps {

struct ResultsReportOptions {
  std::filesystem::path policies_dir = "models/policies";
  std::filesystem::path out = "docs/results.md";
  std::filesystem::path test_library;  // empty: models/gaits/test_periodic.jsonl
  std::filesystem::path work_dir;      // empty: <out's folder>/../out/results
  bool quick = false;                  // short runs: checks the pipeline, not the robot
};

// Returns the process exit code (0 when the page was written).
int WriteResultsReport(const ResultsReportOptions& options);

}  // namespace marlo::apps
