// marlo-gaits: builds, merges, verifies and shows HZD gait libraries
// (docs/gait-design.md).
//
//   marlo-gaits build SPEC.yaml --out LIB.jsonl [--shard K/N] [--jobs J]
//   marlo-gaits merge LIB1.jsonl LIB2.jsonl ... --out LIB.jsonl
//   marlo-gaits verify LIB.jsonl
//   marlo-gaits show LIB.jsonl --index I [--out PREFIX]

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>
#include "apps/common/gnuplot_figure.h"
#include "apps/common/progress_bar.h"

#include "gait/gait_builder.h"
#include "gait/gait_library.h"
#include "gait/gait_spec.h"
#include "gait/gait_verifier.h"
#include "plants/model/marlo_kinematics.h"
#include "plants/model/models_folder.h"
#include "plants/model/urdf_loader.h"
#include "plants/rigid/planar_rigid_model.h"

namespace {

namespace fs = std::filesystem;
using namespace marlo;
using Json = nlohmann::ordered_json;

using apps::FormatDuration;

// The gait build's own progress bar on stderr (its line has the builder's
// solved and failed counts and its failures; apps/common/progress_bar.h is
// the stage bar of marlo-learn): redrawn in place on a terminal, a line
// every 5 % otherwise (logs of cluster jobs).
class ProgressBar {
 public:
  ProgressBar() : tty_(::isatty(STDERR_FILENO) != 0) {}
  void Update(const gait::BuildProgress& p) {
    const double fraction = p.total > 0 ? static_cast<double>(p.done) / p.total : 1.0;
    const double eta = p.done > 0 ? p.elapsed / p.done * (p.total - p.done) : NAN;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '=');
    if (filled < kWidth) bar += '>' + std::string(kWidth - filled - 1, ' ');
    char line[256];
    std::snprintf(line, sizeof line, "[%s] %d/%d %3.0f%% solved %d failed %d elapsed %s ETA %s",
                  bar.c_str(), p.done, p.total, 100 * fraction, p.solved, p.failed,
                  FormatDuration(p.elapsed).c_str(), FormatDuration(eta).c_str());
    if (tty_) {
      std::fprintf(stderr, "\r%s", line);
      if (p.done == p.total) std::fprintf(stderr, "\n");
    } else {
      const int bucket = static_cast<int>(fraction * 20);
      if (bucket != last_bucket_ || p.done == p.total) {
        std::fprintf(stderr, "%s\n", line);
        last_bucket_ = bucket;
      }
    }
    if (p.last_status != gait::kStatusSolved) {
      std::fprintf(stderr, "%s%s: %s\n", tty_ ? "\n" : "", p.last_id.c_str(),
                   p.last_status.c_str());
    }
  }

 private:
  bool tty_;
  int last_bucket_ = -1;
};

fs::path DefaultModel() { return plants::ShippedModelsFolder() / plants::kMarloUrdfInModels; }

std::pair<int, int> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    n = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected K/N with integers 1 <= K <= N, found '" + text +
                                "'");
  }
  if (n < 1 || k < 1 || k > n) {
    throw std::invalid_argument("--shard: expected K/N with 1 <= K <= N, found '" + text + "'");
  }
  return {k - 1, n};
}

// One thread per job: beyond this a machine has no cores for them.
constexpr int kMaxJobs = 256;

CLI::Validator JobsValidator() {
  return CLI::Validator(
      [](const std::string& text) {
        try {
          std::size_t used = 0;
          const long jobs = std::stol(text, &used);
          if (used == text.size() && jobs >= 0 && jobs <= kMaxJobs) return std::string();
        } catch (const std::exception&) {
        }
        return "expected a number of worker threads in [0, " + std::to_string(kMaxJobs) +
               "] (0: all cores), found " + text;
      },
      "0.." + std::to_string(kMaxJobs));
}

int Build(const fs::path& spec_file, const fs::path& out, const std::string& shard, int jobs,
          bool retry_failed, bool cold, const fs::path& model_file) {
  const gait::GaitSpec spec = gait::LoadGaitSpec(spec_file);
  const plants::RobotDescription robot = plants::LoadRobotDescription(model_file);
  gait::BuildOptions options;
  if (!shard.empty()) std::tie(options.shard_index, options.shard_count) = ParseShard(shard);
  if (jobs < 0) throw std::invalid_argument("--jobs: expected >= 0, found " + std::to_string(jobs));
  options.jobs = jobs;
  options.retry_failed = retry_failed;
  options.warm_start = !cold;
  ProgressBar bar;
  options.progress = [&](const gait::BuildProgress& p) { bar.Update(p); };
  const gait::BuildSummary s = gait::BuildGaitLibrary(robot, spec, out, options);
  std::fprintf(stderr,
               "%s: %d tasks in shard %d/%d, %d already present, %d solved, %d failed, wall "
               "time %.1f s\n",
               out.c_str(), s.shard_tasks, options.shard_index + 1, options.shard_count, s.skipped,
               s.solved, s.failed, s.wall_time);
  for (const std::string& f : s.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  return s.failed == 0 ? 0 : 2;
}

int Merge(const std::vector<fs::path>& inputs, const fs::path& out) {
  gait::SidecarPath(out);  // refuses a name not ending in .jsonl before anything is written
  gait::GaitLibrary merged;
  std::map<std::string, gait::GaitRecord> by_id;
  std::map<std::string, gait::GaitRecord> failed_by_id;
  bool first = true;
  for (const fs::path& in : inputs) {
    gait::ReadReport report;
    const gait::GaitLibrary lib = gait::LoadGaitLibrary(in, &report);
    if (report.torn_tail) std::fprintf(stderr, "warning: %s\n", report.message.c_str());
    if (!lib.complete) {
      std::fprintf(stderr, "warning: %s: incomplete (its build did not finish)\n", in.c_str());
      merged.complete = false;
    }
    if (first) {
      merged.spec_json = lib.spec_json;
      first = false;
    } else if (Json::parse(lib.spec_json) != Json::parse(merged.spec_json)) {
      throw std::runtime_error("merge: '" + in.string() + "' was built from another spec than '" +
                               inputs.front().string() + "'");
    }
    for (const gait::GaitRecord& r : lib.records) {
      if (!by_id.emplace(r.id, r).second) {
        std::fprintf(stderr, "warning: %s: duplicate id '%s', keeping the first\n", in.c_str(),
                     r.id.c_str());
      }
    }
    const fs::path failed = gait::FailureLogPath(in);
    if (fs::exists(failed)) {
      for (const gait::GaitRecord& r : gait::ReadGaitRecords(failed)) failed_by_id.emplace(r.id, r);
    }
  }
  for (auto& [id, r] : by_id) merged.records.push_back(r);
  gait::WriteGaitLibrary(out, merged);
  std::string failed_text;
  int failures = 0;
  for (const auto& [id, r] : failed_by_id) {
    if (by_id.count(id)) continue;  // solved in another shard or a retry
    failed_text += gait::GaitRecordToJsonLine(r) + "\n";
    ++failures;
  }
  if (failures > 0 || fs::exists(gait::FailureLogPath(out))) {
    gait::WriteFileAtomically(gait::FailureLogPath(out), failed_text);
  }
  std::fprintf(stderr, "%s: %zu gaits from %zu libraries, %d recorded failures\n", out.c_str(),
               merged.records.size(), inputs.size(), failures);
  return 0;
}

int Verify(const fs::path& lib_file, const fs::path& model_file, int jobs) {
  gait::ReadReport report;
  const gait::GaitLibrary lib = gait::LoadGaitLibrary(lib_file, &report);
  if (report.torn_tail) std::fprintf(stderr, "warning: %s\n", report.message.c_str());
  if (!lib.complete) {
    std::fprintf(stderr,
                 "%s: incomplete: the build writing it has not finished (run it again to "
                 "resume); its gaits are checked but the library fails\n",
                 lib_file.c_str());
  }
  const plants::RobotDescription robot = plants::LoadRobotDescription(model_file);
  const std::size_t n = lib.records.size();
  std::vector<gait::GaitVerification> results(n);
  std::atomic<std::size_t> next{0};
  const int threads_wanted = std::min<int>(
      jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency())),
      static_cast<int>(std::max<std::size_t>(n, 1)));
  std::vector<std::thread> threads;
  for (int t = 0; t < threads_wanted; ++t) {
    threads.emplace_back([&]() {
      const plants::PlanarRigidModel model(robot);
      for (std::size_t k = next++; k < n; k = next++) {
        results[k] = gait::VerifyGait(model, lib.records[k]);
        results[k].samples.clear();  // the table needs only the margins
      }
    });
  }
  for (std::thread& t : threads) t.join();

  std::printf("%5s  %-40s %-7s %9s %9s %10s %10s  %-s\n", "index", "id", "result", "cost",
              "period_res", "td-T (s)", "worst", "worst constraint");
  gait::ConstraintMargins worst;
  worst.fill(std::numeric_limits<double>::infinity());
  double worst_residual = 0, worst_fit = 0;
  int failed = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const gait::GaitRecord& r = lib.records[k];
    const gait::GaitVerification& v = results[k];
    bool ok = v.passed && r.status == gait::kStatusSolved;
    if (!ok) ++failed;
    for (int m = 0; m < gait::kMarginCount; ++m) worst[m] = std::min(worst[m], v.margins[m]);
    worst_residual = std::max(worst_residual, v.periodicity_residual);
    worst_fit = std::max(worst_fit, r.theta_fit_error);
    const gait::WorstMargin w = gait::Worst(v.margins);
    std::printf("%5zu  %-40s %-7s %9.4f %9.2e %10.2e %10.3e  %s%s\n", k, r.id.c_str(),
                ok ? "ok" : "FAILED", r.cost, v.periodicity_residual,
                v.touchdown_time - r.step_duration, w.value, gait::kMarginNames[w.index],
                ok ? "" : (" (" + (v.message.empty() ? r.status : v.message) + ")").c_str());
  }
  Json summary;
  summary["library"] = lib_file.string();
  summary["complete"] = lib.complete;
  summary["gaits"] = n;
  summary["failed"] = failed;
  Json margins;
  for (int m = 0; m < gait::kMarginCount; ++m) {
    margins[gait::kMarginNames[m]] = n > 0 ? worst[m] : 0.0;
  }
  summary["worst_margins"] = margins;
  summary["max_periodicity_residual"] = worst_residual;
  summary["max_theta_fit_error"] = worst_fit;
  std::printf("%s\n", summary.dump().c_str());
  return failed == 0 && n > 0 && lib.complete ? 0 : 1;
}

int Show(const fs::path& lib_file, int index, const std::string& prefix_arg,
         const fs::path& model_file) {
  const gait::GaitLibrary lib = gait::LoadGaitLibrary(lib_file);
  if (lib.records.empty()) {
    throw std::invalid_argument(lib_file.string() + ": the library holds no gait to show");
  }
  if (index < 0 || index >= static_cast<int>(lib.records.size())) {
    throw std::invalid_argument("--index: expected 0 .. " +
                                std::to_string(static_cast<int>(lib.records.size()) - 1) +
                                ", found " + std::to_string(index));
  }
  const gait::GaitRecord& r = lib.records[index];
  const plants::RobotDescription robot = plants::LoadRobotDescription(model_file);
  const plants::PlanarRigidModel model(robot);
  const gait::GaitVerification v = gait::VerifyGait(model, r);
  const std::string prefix =
      prefix_arg.empty() ? lib_file.stem().string() + "_gait" + std::to_string(index) : prefix_arg;
  const double limit = gait::GaitLimits{}.motor_torque;
  std::ostringstream csv;
  csv.precision(10);
  csv << "t";
  for (const char* j : gait::kJointNames) csv << ",q_" << j;
  for (const char* j : gait::kJointNames) csv << ",qdot_" << j;
  for (const char* j : gait::kJointNames) csv << ",qd_" << j;
  csv << ",u_stance_a,u_stance_b,u_swing_a,u_swing_b,u_limit,f_tangential,f_normal,"
         "swing_foot_x,swing_foot_z\n";
  gait::BezierGait g;
  g.alpha = r.alpha;
  g.step_duration = r.step_duration;
  for (const gait::StepSample& s : v.samples) {
    csv << s.t;
    for (int i = 0; i < 5; ++i) csv << ',' << s.q[i];
    for (int i = 0; i < 5; ++i) csv << ',' << s.dq[i];
    const gait::Vector5d qd = g.Position(s.t);
    for (int i = 0; i < 5; ++i) csv << ',' << qd[i];
    for (int i = 0; i < 4; ++i) csv << ',' << s.u[i];
    csv << ',' << limit << ',' << s.ground_force.x() << ',' << s.ground_force.y() << ','
        << s.swing_foot.x() << ',' << s.swing_foot.y() << '\n';
  }
  const fs::path csv_file = prefix + ".csv";
  gait::WriteFileAtomically(csv_file, csv.str());
  std::printf("%s: %zu samples of gait %d (%s), verification %s\n", csv_file.c_str(),
              v.samples.size(), index, r.id.c_str(), v.passed ? "passed" : v.message.c_str());

  // The figure: gnuplot.
  const fs::path png = prefix + ".png";
  std::ostringstream gp;
  gp << "set datafile separator ','\nset key autotitle columnhead outside right\n"
     << "set multiplot layout 3,1 title '" << r.id << "'\n"
     << "set ylabel 'joint angle (rad)'\nplot";
  for (int i = 0; i < 5; ++i) {
    gp << (i ? "," : "") << " '" << csv_file.string() << "' using 1:" << (2 + i)
       << " with lines lw 2";
  }
  gp << "\nset ylabel 'motor torque (N m)'\nplot";
  for (int i = 0; i < 4; ++i) {
    gp << (i ? "," : "") << " '" << csv_file.string() << "' using 1:" << (17 + i)
       << " with lines lw 2";
  }
  gp << ", '" << csv_file.string() << "' using 1:21 with lines dt 2 lc 'black' title 'limit', '"
     << csv_file.string() << "' using 1:(-$21) with lines dt 2 lc 'black' notitle\n";
  gp << "set ylabel 'ground force (N)'\nset xlabel 't (s)'\nplot '" << csv_file.string()
     << "' using 1:22 with lines lw 2, '" << csv_file.string()
     << "' using 1:23 with lines lw 2, 300 dt 2 lc 'black' title 'min normal'\n"
     << "unset multiplot\n";
  const std::string failure = apps::RenderGnuplotFigure(png, 1200, 1000, gp.str());
  if (!failure.empty()) {
    std::fprintf(stderr, "%s; the CSV is written\n", failure.c_str());
    return 1;
  }
  std::printf("%s: figure\n", png.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Build, merge, verify and show HZD gait libraries for planar MARLO"};
  app.require_subcommand(1);
  std::string model = DefaultModel().string();
  app.add_option("--model", model, "robot URDF")->check(CLI::ExistingFile);

  std::string spec, out, shard;
  int jobs = 0;
  bool retry_failed = false, cold = false;
  CLI::App* build = app.add_subcommand("build", "optimize every gait of a spec into a library");
  build->add_option("spec", spec, "YAML build spec")->required();
  build->add_option("--out", out, "library (.jsonl)")->required();
  build->add_option("--shard", shard, "build only shard K of N (1-based), e.g. 3/8");
  build->add_option("--jobs", jobs, "worker threads (0: all cores)")->check(JobsValidator());
  build->add_flag("--retry-failed", retry_failed, "retry tasks a previous run recorded as failed");
  build->add_flag("--cold", cold, "no warm starts (to measure cold solve times)");

  std::vector<std::string> inputs;
  std::string merge_out;
  CLI::App* merge = app.add_subcommand("merge", "join libraries (shards) built from one spec");
  merge->add_option("libraries", inputs, "libraries to join")->required();
  merge->add_option("--out", merge_out, "merged library (.jsonl)")->required();

  std::string verify_lib;
  int verify_jobs = 0;
  CLI::App* verify = app.add_subcommand("verify", "re-simulate and check every gait");
  verify->add_option("library", verify_lib, "library (.jsonl)")->required();
  verify->add_option("--jobs", verify_jobs, "worker threads (0: all cores)")
      ->check(JobsValidator());

  std::string show_lib, show_prefix;
  int index = 0;
  CLI::App* show = app.add_subcommand("show", "one gait as CSV and a PNG figure");
  show->add_option("library", show_lib, "library (.jsonl)")->required();
  show->add_option("--index", index, "record index (0-based, file order)")->required();
  show->add_option("--out", show_prefix, "output prefix (default: <library>_gait<I>)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*build) return Build(spec, out, shard, jobs, retry_failed, cold, model);
    if (*merge) {
      std::vector<fs::path> paths(inputs.begin(), inputs.end());
      return Merge(paths, merge_out);
    }
    if (*verify) return Verify(verify_lib, model, verify_jobs);
    if (*show) return Show(show_lib, index, show_prefix, model);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marlo-gaits: %s\n", e.what());
    return 1;
  }
  return 1;
}
