#include "apps/marlo_learn/policy_test_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/common/gnuplot_figure.h"
#include "gait/bezier.h"
#include "systems/framework/atomic_file.h"

namespace marlo::apps {
namespace {

// NaN is not JSON: an undefined R^2 is null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

void WriteFiles(const std::filesystem::path& prefix, const learning::PolicyEvaluation& e) {
  const auto names = gait::AlphaNames();
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  std::ostringstream alpha;
  alpha << "element,name,r2,rmse_deg\n";
  for (int j = 0; j < gait::kAlphaSize; ++j) {
    alpha << j << "," << names[static_cast<std::size_t>(j)] << "," << e.metrics.r2[j] << ","
          << e.metrics.rmse[j] << "\n";
  }
  systems::WriteFileAtomically(prefix.string() + "_alpha.csv", alpha.str());

  std::ostringstream qd, fit;
  qd << "id";
  fit << "id";
  for (const auto& f : e.data.feature_names) {
    qd << "," << f;
    fit << "," << f;
  }
  qd << ",held_out";
  fit << ",held_out";
  for (const char* joint : gait::kJointNames) qd << ",qd_rmse_deg_" << joint;
  for (const auto& name : names) fit << ",opt_" << name << "_deg";
  for (const auto& name : names) fit << ",policy_" << name << "_deg";
  qd << "\n";
  fit << "\n";
  qd.precision(10);
  fit.precision(10);
  for (Eigen::Index i = 0; i < e.data.features.rows(); ++i) {
    const auto& id = e.data.ids[static_cast<std::size_t>(i)];
    qd << id;
    fit << id;
    for (Eigen::Index j = 0; j < e.data.features.cols(); ++j) {
      qd << "," << e.data.features(i, j);
      fit << "," << e.data.features(i, j);
    }
    const int held = e.held_out[static_cast<std::size_t>(i)] ? 1 : 0;
    qd << "," << held;
    fit << "," << held;
    for (int j = 0; j < gait::kJointCount; ++j) qd << "," << e.qd_rmse_deg(i, j);
    for (int j = 0; j < gait::kAlphaSize; ++j) fit << "," << kDeg * e.data.alpha(i, j);
    for (int j = 0; j < gait::kAlphaSize; ++j) fit << "," << kDeg * e.predicted(i, j);
    qd << "\n";
    fit << "\n";
  }
  systems::WriteFileAtomically(prefix.string() + "_qd.csv", qd.str());
  const std::string fit_csv = prefix.string() + "_fit.csv";
  systems::WriteFileAtomically(fit_csv, fit.str());

  // Fig. 6: each alpha element (degrees) against the first feature; the
  // optimized testing gaits as points, the policy as a line.
  const int d = static_cast<int>(e.data.feature_names.size());
  std::ostringstream gp;
  gp << "set datafile separator ','\nunset key\nset tics font ',7'\n"
     << "set multiplot layout 5,6 title 'alpha (deg) vs " << e.data.feature_names[0]
     << ": points optimized testing gaits, crosses the policy' font ',10'\n";
  for (int j = 0; j < gait::kAlphaSize; ++j) {
    const int opt = 2 + d + 1 + j;  // 1-based columns: id, features, held_out, opt, policy
    gp << "set title '" << names[static_cast<std::size_t>(j)] << "' font ',8'\n"
       << "plot '" << fit_csv << "' every ::1 using 2:" << opt << " with points pt 7 ps 0.4, '"
       << fit_csv << "' every ::1 using 2:" << opt + gait::kAlphaSize
       << " with points pt 1 ps 0.5 lc 'red'\n";
  }
  gp << "unset multiplot\n";
  const std::string failure = RenderGnuplotFigure(prefix.string() + ".png", 1800, 1400, gp.str());
  if (!failure.empty()) std::fprintf(stderr, "%s; the CSV files are written\n", failure.c_str());
}

}  // namespace

PolicyTestResult TestPolicy(const PolicyTestOptions& options) {
  PolicyTestResult result;
  result.policy = learning::ReadPolicyFile(options.policy);
  const learning::RecordFilter filter = options.filter.value_or(result.policy.filter);
  const std::vector<std::filesystem::path>& libraries = !options.data.empty() ? options.data
                                                        : !result.policy.testing_libraries.empty()
                                                            ? result.policy.testing_libraries
                                                            : options.default_data;
  if (libraries.empty()) {
    throw std::invalid_argument(options.policy.string() +
                                ": no testing library given and the policy names none (its "
                                "spec's testing.libraries)");
  }
  learning::PolicyData data =
      learning::SelectPolicyData(libraries, result.policy.regressor->feature_names(), filter);
  for (std::size_t l = 0; l < libraries.size(); ++l) {
    if (std::find(data.library.begin(), data.library.end(), l) != data.library.end()) {
      result.data.push_back(libraries[l]);
    }
  }
  std::string data_names;
  for (const auto& d : libraries) data_names += (data_names.empty() ? "" : ", ") + d.string();
  try {
    result.evaluation = learning::EvaluatePolicy(*result.policy.regressor,
                                                 result.policy.training_features, std::move(data));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(data_names + ": " + e.what());
  }
  const auto& e = result.evaluation;
  const auto names = gait::AlphaNames();
  auto name = [&](int j) { return j < 0 ? std::string() : names[static_cast<std::size_t>(j)]; };
  const nlohmann::json summary = {
      {"policy", result.policy.name},
      {"method", result.policy.regressor->kind()},
      {"data", data_names},
      {"records", e.data.features.rows()},
      {"held_out", e.held_out_count},
      {"min_r2", Number(e.metrics.min_r2)},
      {"min_r2_element", name(e.metrics.min_r2_output)},
      {"constant_elements", e.metrics.constant_outputs},
      {"max_rmse_deg", e.metrics.max_rmse},
      {"max_rmse_element", name(e.metrics.max_rmse_output)},
      {"max_qd_rmse_deg", e.max_qd_rmse_deg},
      {"max_qd_rmse_record", e.max_qd_rmse_record},
      {"max_qd_rmse_joint",
       e.max_qd_rmse_joint < 0 ? ""
                               : gait::kJointNames[static_cast<std::size_t>(e.max_qd_rmse_joint)]}};
  result.summary_json = summary.dump();
  if (!options.out_prefix.empty()) WriteFiles(options.out_prefix, e);
  return result;
}

}  // namespace marlo::apps
