#include "apps/marlo_learn/results_report.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "apps/common/gnuplot_figure.h"
#include "apps/common/progress_bar.h"
#include "apps/marlo_learn/policy_test_report.h"
#include "apps/marlo_sim/scenario.h"
#include "apps/marlo_sim/scenario_runner.h"
#include "gait/gait_library.h"
#include "systems/framework/atomic_file.h"

namespace marlo::apps {
namespace {

namespace fs = std::filesystem;

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Mean wall time of one Predict, microseconds (a rough figure for the page;
// bench/learning is the measurement).
double PredictMicroseconds(const learning::Regressor& r, const Eigen::MatrixXd& features) {
  Eigen::VectorXd out(r.num_outputs());
  const int repeats = 20000;
  volatile double sink = 0;  // keeps the loop from being optimized away
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    r.Predict(features.row(i % features.rows()).transpose(), out);
    sink = sink + out[0];
  }
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
             .count() /
         repeats;
}

struct Run {
  std::string label;
  sim::RunResult result;
  // Downsampled (100 Hz) time, commanded and measured speed, forward hip velocity, x.
  std::vector<std::array<double, 5>> trace;
};

int Column(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::runtime_error("the walking log has no column '" + name + "'");
  return static_cast<int>(it - columns.begin());
}

// The report's progress: one stage per section, its runs counted up front.
struct Section {
  ProgressBar bar;
  int done = 0;
  void Start(const std::string& name, int total) {
    std::printf("%s\n", name.c_str());
    std::fflush(stdout);
    done = 0;
    bar.Stage("report: " + name, total);
  }
  void Ran(const std::string& line) {
    bar.Print(line);
    bar.Update(++done);
  }
  void Skipped(int runs) { bar.Update(done += runs); }
};

Run Simulate(const std::string& label, const std::string& yaml, const fs::path& models,
             const fs::path& out_dir, Section& section) {
  const sim::Scenario scenario = sim::ParseScenario(yaml, label, models, models);
  sim::RunOptions options;
  options.out_dir = out_dir;
  options.render_diagram_png = false;
  Run run{label, sim::RunScenario(scenario, options), {}};
  const auto& cols = run.result.log_columns;
  const int v_cmd = Column(cols, "v_cmd"), v_meas = Column(cols, "v_measured"),
            v_hip = Column(cols, "v_hip"), x = Column(cols, "base_x");
  const auto& log = run.result.log;
  for (std::size_t i = 0; i < log.size(); i += 10) {
    const auto& v = log.values[i];
    run.trace.push_back({log.times[i], v[v_cmd], v[v_meas], v[v_hip], v[x]});
  }
  char line[64];
  std::snprintf(line, sizeof line, "  %-28s ", label.c_str());
  section.Ran(line + sim::SummaryToLine(run.result.summary));
  return run;
}

void WriteTraces(const fs::path& csv, const std::vector<Run>& runs) {
  std::ostringstream out;
  out << "run,time,v_cmd,v_measured,v_hip,x\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (const auto& t : runs[r].trace) {
      out << r << "," << t[0] << "," << t[1] << "," << t[2] << "," << t[3] << "," << t[4] << "\n";
    }
  }
  systems::WriteFileAtomically(csv, out.str());
}

// Speed against time, one line per run and the command dashed.
std::string SpeedFigure(const fs::path& png, const fs::path& csv, const std::vector<Run>& runs,
                        const std::string& title, bool hip_velocity = false) {
  std::ostringstream gp;
  gp << "set datafile separator ','\nset key outside right\nset grid\n"
     << "set title '" << title << "'\nset xlabel 't (s)'\nset ylabel 'speed (m/s)'\nplot";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    gp << (r ? "," : "") << " '" << csv.string() << "' every ::1 using ($1==" << r
       << "?$2:1/0):" << (hip_velocity ? 5 : 4) << " with lines lw 2"
       << (r >= 8 ? " dt 4" : "")  // gnuplot repeats its eight colours: dashed the second time
       << " title '" << runs[r].label << "'";
  }
  gp << ", '" << csv.string() << "' every ::1 using ($1==0?$2:1/0):3 with lines dt 2 lc 'black' "
     << "title 'commanded'\n";
  return RenderGnuplotFigure(png, 1100, 500, gp.str());
}

// After a push ending at t_end: the time until |v_measured - v_cmd| stays
// below `band`, and the largest |v_measured - v_cmd| after the push.
struct Recovery {
  double settling_s = NAN;
  double overshoot_mps = 0;
};
Recovery PushRecovery(const Run& run, double t_end, double band) {
  Recovery r;
  double last_outside = t_end;
  bool any = false;
  for (const auto& t : run.trace) {
    if (t[0] < t_end) continue;
    any = true;
    const double error = std::abs(t[2] - t[1]);
    r.overshoot_mps = std::max(r.overshoot_mps, error);
    if (error >= band) last_outside = t[0];
  }
  // Still outside the band at the end of the run: it never settled.
  const bool settled = any && run.trace.back()[0] > last_outside;
  if (settled && !run.result.summary.fell) r.settling_s = last_outside - t_end;
  return r;
}

// Mean and RMS of v_measured - v_cmd where x > x_from (on the slope).
std::pair<double, double> SlopeSpeed(const Run& run, double x_from, double t_from) {
  double sum = 0, sq = 0;
  int n = 0;
  for (const auto& t : run.trace) {
    if (t[4] < x_from || t[0] < t_from) continue;
    sum += t[2] - t[1];
    sq += (t[2] - t[1]) * (t[2] - t[1]);
    ++n;
  }
  if (n == 0) return {NAN, NAN};
  return {sum / n, std::sqrt(sq / n)};
}

std::string RunRow(const Run& run) {
  const auto& s = run.result.summary;
  return "| " + run.label + " | " + (s.fell ? "yes (" + Fixed(s.fall_time_s, 1) + " s)" : "no") +
         " | " + Fixed(s.distance_m, 1) + " | " + std::to_string(s.steps) + " | " +
         Fixed(s.speed_rmse_mps, 3) + " | " + Fixed(s.max_motor_torque_nm, 2) + " |";
}

// The speed of every step a run completed (v_measured where the step
// counter moves), in order.
std::vector<double> StepSpeeds(const Run& run) {
  const auto& cols = run.result.log_columns;
  const int step = Column(cols, "step"), v_meas = Column(cols, "v_measured");
  std::vector<double> speeds;
  const auto& log = run.result.log;
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log.values[i][step] != log.values[i - 1][step]) speeds.push_back(log.values[i][v_meas]);
  }
  return speeds;
}

// Steps until every later step's speed is within `band` of `target` (the
// first step is step 1); -1 if the last step is still outside or it fell.
int StepsToConverge(const std::vector<double>& speeds, double target, double band, bool fell) {
  if (fell || speeds.empty() || std::abs(speeds.back() - target) >= band) return -1;
  int k = static_cast<int>(speeds.size());
  while (k > 0 && std::abs(speeds[k - 1] - target) < band) --k;
  return k + 1;
}

// A perturbed testing transition: its start and the optimal gait's steps.
struct PerturbedStart {
  std::string id;
  double from = 0, to = 0;
  gait::StatePerturbation perturbation;
  double size = 0;                    // largest of |component| / the paper's largest
  std::vector<double> optimal_steps;  // the optimal gait's step speeds (steps 1, 2)
};

// The `count` largest perturbations of a transition testing library
// (relative to the paper's largest: 15 deg, 34 deg/s, 114 deg/s), ties
// broken by the smaller speed change and then the higher target speed.
std::vector<PerturbedStart> LargestPerturbations(const fs::path& library, std::size_t count) {
  const gait::GaitLibrary gaits = gait::LoadGaitLibrary(library);
  const auto spec = nlohmann::json::parse(gaits.spec_json);
  if (!spec.contains("perturbations_rad")) return {};
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  std::map<std::string, PerturbedStart> by_task;
  for (const gait::GaitRecord& r : gaits.records) {
    if (r.kind != gait::GaitKind::kPerturbed) continue;
    const std::string task = r.id.substr(0, r.id.rfind('/'));
    PerturbedStart& p = by_task[task];
    if (r.step_index == 0) {
      const auto& q = spec["perturbations_rad"].at(static_cast<std::size_t>(r.perturbation_index));
      p.id = task;
      p.from = r.features.previous_step_speed;
      p.to = r.features.commanded_speed;
      p.perturbation.d_theta = q["d_theta"].get<double>();
      p.perturbation.d_theta_rate = q["d_theta_rate"].get<double>();
      p.perturbation.d_stance_leg_rate = q["d_stance_leg_rate"].get<double>();
      p.perturbation.d_swing_leg_rate = q["d_swing_leg_rate"].get<double>();
      p.size = std::max({std::abs(p.perturbation.d_theta) / (15 * kDeg),
                         std::abs(p.perturbation.d_theta_rate) / (34 * kDeg),
                         std::abs(p.perturbation.d_stance_leg_rate) / (34 * kDeg),
                         std::abs(p.perturbation.d_swing_leg_rate) / (114 * kDeg)});
    } else {
      p.optimal_steps.push_back(r.features.previous_step_speed);
    }
  }
  std::vector<PerturbedStart> all;
  for (auto& [task, p] : by_task) {
    if (!p.id.empty()) all.push_back(p);
  }
  std::stable_sort(all.begin(), all.end(), [](const PerturbedStart& a, const PerturbedStart& b) {
    if (a.size != b.size) return a.size > b.size;
    const double da = std::abs(a.to - a.from), db = std::abs(b.to - b.from);
    if (std::abs(da - db) > 1e-9) return da < db;
    return a.to > b.to;
  });
  if (all.size() > count) all.resize(count);
  return all;
}

}  // namespace

int WriteResultsReport(const ResultsReportOptions& options) {
  const fs::path models = sim::DefaultModelsDir();
  const fs::path test_library =
      options.test_library.empty() ? models / "gaits/test_periodic.jsonl" : options.test_library;
  const fs::path page_dir = options.out.parent_path().empty() ? "." : options.out.parent_path();
  const fs::path images = page_dir / "images";
  const fs::path work = options.work_dir.empty() ? page_dir / "../out/results" : options.work_dir;
  fs::create_directories(images);
  fs::create_directories(work);

  std::vector<fs::path> policy_files;
  for (const auto& entry : fs::directory_iterator(options.policies_dir)) {
    if (entry.path().extension() == ".json") policy_files.push_back(entry.path());
  }
  std::sort(policy_files.begin(), policy_files.end());
  if (policy_files.empty()) {
    std::fprintf(stderr, "marlo-learn report: no policy files (.json) in %s\n",
                 options.policies_dir.c_str());
    return 1;
  }
  std::ostringstream md;
  md << "# Results: learned gait policies against the paper\n\n"
     << "Written by `marlo-learn report" << (options.quick ? " --quick" : "")
     << "` (apps/marlo_learn/results_report.cc) from the policies in `"
     << options.policies_dir.string() << "` and the testing libraries section 1 names (`"
     << test_library.parent_path().filename().string()
     << "/`); the planar plant (its default joint-space engine, docs/plant.md) runs every "
        "simulation. How the policies are built: "
        "docs/learning.md.\n\n";
  if (options.quick) md << "**Quick run: shortened simulations, not the reported figures.**\n\n";

  // 1. Fitting quality on the testing set.
  Section section;
  section.Start(
      "testing " + std::to_string(policy_files.size()) + " policies on " + test_library.string(),
      static_cast<int>(policy_files.size()));
  md << "## 1. Fit on the testing set (the paper's Section VII-A, Fig. 6)\n\n"
     << "Held out: testing gaits whose features are not a training gait's (the training grid "
        "is a subset of the testing grid). R^2 and RMSE per alpha element over those, in "
        "degrees; q^d RMSE over a step (101 phase samples) per joint, largest over the held-out "
        "gaits. The paper's speed policy: lowest R^2 0.9, largest RMSE 0.5 deg, largest q^d "
        "RMSE 0.4 deg; the goal here: R^2 >= 0.99 and RMSE <= 0.2 deg. Every policy is tested "
        "on the paper's testing sets (test_periodic, with test_transition for those trained on "
        "transitions) except the *_dense ones, trained on a grid four times as dense and tested "
        "on one twice as dense again (their specs' testing.libraries; docs/learning.md).\n\n"
     << "| policy | method | features | training gaits | testing libraries | testing gaits (held "
        "out) | lowest R^2 | largest RMSE (deg) | largest q^d RMSE (deg) | evaluation (us) | fit "
        "(s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, fs::path> policy_by_name;
  std::ostringstream worst;  // where each policy's error is
  for (const fs::path& file : policy_files) {
    PolicyTestOptions t;
    t.policy = file;
    if (options.test_library.empty()) {
      // A policy's own testing set first (its spec's testing.libraries), else the paper's:
      // the transition testing set joins for policies trained on transitions.
      t.default_data = {test_library};
      const fs::path transitions = models / "gaits/test_transition.jsonl";
      if (fs::exists(transitions)) t.default_data.push_back(transitions);
    } else {
      t.data = {test_library};
    }
    t.out_prefix = images / (file.stem().string() + "_test");
    const PolicyTestResult r = TestPolicy(t);
    const auto& e = r.evaluation;
    policy_by_name[file.stem().string()] = file;
    std::string features;
    for (const auto& f : r.policy.regressor->feature_names()) {
      features += (features.empty() ? "" : ", ") + f;
    }
    std::string libraries;
    for (const auto& l : r.data) {
      libraries += (libraries.empty() ? "" : ", ") + l.stem().string();
    }
    const double us = PredictMicroseconds(*r.policy.regressor, e.data.features);
    md << "| " << file.stem().string() << " | " << r.policy.regressor->kind() << " | " << features
       << " | " << r.policy.training_features.rows() << " | " << libraries << " | "
       << e.data.features.rows() << " (" << e.held_out_count << ") | " << Fixed(e.metrics.min_r2, 4)
       << " | " << Fixed(e.metrics.max_rmse, 3) << " | " << Fixed(e.max_qd_rmse_deg, 3) << " | "
       << Fixed(us, 2) << " | " << Fixed(r.policy.fit_seconds, 2) << " |\n";
    section.Ran("  " + r.summary_json);
    std::vector<std::pair<double, std::string>> gaits;
    for (Eigen::Index i = 0; i < e.data.features.rows(); ++i) {
      if (e.held_out[static_cast<std::size_t>(i)]) {
        gaits.push_back({e.qd_rmse_deg.row(i).maxCoeff(), e.data.ids[static_cast<std::size_t>(i)]});
      }
    }
    std::sort(gaits.rbegin(), gaits.rend());
    worst << "- " << file.stem().string() << ":";
    for (std::size_t k = 0; k < std::min<std::size_t>(3, gaits.size()); ++k) {
      worst << (k ? "," : "") << " " << gaits[k].second << " " << Fixed(gaits[k].first, 2);
    }
    worst << "; median over held-out gaits "
          << Fixed(gaits.empty() ? NAN : gaits[gaits.size() / 2].first, 3) << " deg\n";
  }
  md << "\nEvaluation cost: mean wall time of one `Predict` on this machine (the benchmark "
        "`bench/learning` measures it properly). Figures: `images/<policy>_test.png` (each "
        "alpha element against the first feature), data in `images/<policy>_test_*.csv`.\n\n"
     << "Where the error is: the three held-out gaits with the largest q^d RMSE (deg, largest "
        "joint) and the median gait:\n\n"
     << worst.str() << "\n";
  for (const fs::path& file : policy_files) {
    md << "![" << file.stem().string() << "](images/" << file.stem().string() << "_test.png)\n";
  }
  md << "\n";

  auto policy = [&](const std::string& name) -> fs::path {
    const auto it = policy_by_name.find(name);
    return it == policy_by_name.end() ? fs::path() : fs::absolute(it->second);
  };
  const std::vector<std::string> speed_policies = {"speed_li", "speed_svr", "speed_nn",
                                                   "speed_li_dense"};

  // 2. Speed tracking.
  const double segment = options.quick ? 3.0 : 6.0;
  const std::vector<double> profile = {0.0, 0.4, 0.8, 0.4, 0.0};
  const auto present = [&](const std::vector<std::string>& names) {
    return static_cast<int>(std::count_if(names.begin(), names.end(),
                                          [&](const auto& n) { return !policy(n).empty(); }));
  };
  section.Start("speed tracking", present(speed_policies));
  std::vector<Run> tracking;
  for (const auto& name : speed_policies) {
    if (policy(name).empty()) continue;
    std::ostringstream yaml;
    yaml << "description: speed tracking with " << name
         << "\nplant: planar\nduration: " << segment * static_cast<double>(profile.size())
         << "\nterrain_file: terrains/flat.yaml\nspeed_profile:\n";
    for (std::size_t k = 0; k < profile.size(); ++k) {
      yaml << "  - {start: " << segment * static_cast<double>(k) << ", speed: " << profile[k]
           << "}\n";
    }
    yaml << "policy: " << policy(name).string() << "\n";
    tracking.push_back(Simulate(name, yaml.str(), models, work / ("tracking_" + name), section));
  }
  md << "## 2. Speed tracking (Fig. 7)\n\n"
     << "Commanded 0, 0.4, 0.8, 0.4, 0 m/s, " << Fixed(segment, 0)
     << " s each, flat ground; the speed RMSE counts each segment after its first 3 s "
        "(v_measured: the average speed of the last step).\n\n"
     << "| policy | fell | distance (m) | steps | speed RMSE (m/s) | max torque (N m) |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& run : tracking) md << RunRow(run) << "\n";
  if (!tracking.empty()) {
    WriteTraces(work / "tracking.csv", tracking);
    const std::string failure =
        SpeedFigure(images / "results_speed_tracking.png", work / "tracking.csv", tracking,
                    "speed tracking, one profile, three speed policies");
    if (failure.empty()) md << "\n![speed tracking](images/results_speed_tracking.png)\n";
  }
  md << "\n";

  // 3. Pushes.
  const double push_start = options.quick ? 4.0 : 6.0, push_duration = 0.35;
  const double push_run = options.quick ? 8.0 : 15.0;

  std::vector<Run> pushes;
  std::vector<Recovery> recoveries;
  // (policy, fallback policy or "")
  const std::vector<std::pair<std::string, std::string>> push_policies = {
      {"speed_li", ""},
      {"speed_nn", ""},
      {"terrain_bili", ""},
      {"transition_nn", ""},
      {"unified_nn", ""},
      {"transition_nn", "speed_li"},
      {"unified_nn", "terrain_bili"}};
  // A planar run at 0.5 m/s with one push (force along x, N) from `start`.
  const auto push_yaml = [&](const std::string& name, const std::string& fallback, double force,
                             double start) {
    std::ostringstream yaml;
    yaml << "description: push " << force << " N with " << name
         << (fallback.empty() ? "" : "+" + fallback) << "\nplant: planar\nduration: " << push_run
         << "\nterrain_file: terrains/flat.yaml\nspeed: 0.5\npushes:\n  - {start: " << start
         << ", duration: " << push_duration << ", force: [" << force
         << ", 0, 0]}\npolicy: " << policy(name).string() << "\n";
    if (!fallback.empty()) yaml << "fallback_policy: " << policy(fallback).string() << "\n";
    return yaml.str();
  };
  // Runs of (policy, fallback) pairs whose policies are all there.
  const auto pairs_present = [&](const std::vector<std::pair<std::string, std::string>>& pairs) {
    return static_cast<int>(std::count_if(pairs.begin(), pairs.end(), [&](const auto& p) {
      return !policy(p.first).empty() && (p.second.empty() || !policy(p.second).empty());
    }));
  };
  section.Start("pushes", 2 * pairs_present(push_policies));
  for (const auto& [name, fallback] : push_policies) {
    if (policy(name).empty() || (!fallback.empty() && policy(fallback).empty())) continue;
    const std::string run = name + (fallback.empty() ? "" : "+" + fallback);
    for (double force : {200.0, -200.0}) {
      const std::string label = run + (force > 0 ? " forward" : " backward");
      const std::string folder = name + (fallback.empty() ? "" : "_fallback_" + fallback);
      pushes.push_back(Simulate(label, push_yaml(name, fallback, force, push_start), models,
                                work / ("push_" + folder + (force > 0 ? "_forward" : "_backward")),
                                section));
      recoveries.push_back(PushRecovery(pushes.back(), push_start + push_duration, 0.1));
    }
  }
  md << "## 3. A 200 N push for 0.35 s at 0.5 m/s (Fig. 9)\n\n"
     << "Settling time: from the push's end until the last-step speed stays within 0.1 m/s of "
        "the command (n/a: it fell, or was still outside at the end of the run); overshoot: its "
        "largest error after the push. The paper compares the "
        "transition policy with the speed policy (the transition policy settles faster and "
        "overshoots less there). `a+b`: policy a with policy b as its fallback for steps whose "
        "features are outside a's trained range (scenario key `fallback_policy`).\n\n"
     << "| run | fell | settling (s) | overshoot (m/s) | max torque (N m) |\n"
     << "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    const auto& s = pushes[i].result.summary;
    md << "| " << pushes[i].label << " | "
       << (s.fell ? "yes (" + Fixed(s.fall_time_s, 1) + " s)" : "no") << " | "
       << Fixed(recoveries[i].settling_s, 2) << " | " << Fixed(recoveries[i].overshoot_mps, 3)
       << " | " << Fixed(s.max_motor_torque_nm, 2) << " |\n";
  }
  if (!pushes.empty()) {
    WriteTraces(work / "pushes.csv", pushes);
    if (SpeedFigure(images / "results_push.png", work / "pushes.csv", pushes,
                    "200 N, 0.35 s push at 0.5 m/s", false)
            .empty()) {
      md << "\n![pushes](images/results_push.png)\n";
    }
  }
  md << "\n";

  // The push envelope: how large a push each policy survives wherever in a
  // step it comes (start times spread over about one step, 0.35 s).

  const std::vector<double> envelope_forces =
      options.quick ? std::vector<double>{200, 300}
                    : std::vector<double>{150, 200, 250, 300, 350, 400, 500};
  const std::vector<double> envelope_phases =
      options.quick ? std::vector<double>{0.0} : std::vector<double>{0.0, 0.09, 0.18, 0.27};
  const std::vector<std::pair<std::string, std::string>> envelope_policies = {
      {"speed_li", ""}, {"transition_nn", "speed_li"}, {"unified_nn", "terrain_bili"}};
  md << "### The push envelope\n\n"
     << "Pushes of " << push_duration << " s at 0.5 m/s starting at " << envelope_phases.size()
     << " times spread over one step (" << push_start << " s + "
     << Fixed(envelope_phases.front(), 2) << " to " << Fixed(envelope_phases.back(), 2)
     << " s): how many of those starts each force survives (" << Fixed(push_run, 0)
     << " s runs, the fall monitor's verdict); the largest force survived from every start. "
        "Forces grow until none survives.\n\n"
     << "| run | direction | largest survived from every start (N) | survived starts per force |\n"
     << "|---|---|---|---|\n";
  section.Start("push envelope",
                2 * pairs_present(envelope_policies) *
                    static_cast<int>(envelope_forces.size() * envelope_phases.size()));
  for (const auto& [name, fallback] : envelope_policies) {
    if (policy(name).empty() || (!fallback.empty() && policy(fallback).empty())) continue;
    const std::string run = name + (fallback.empty() ? "" : "+" + fallback);
    for (const double sign : {1.0, -1.0}) {
      double largest = 0;
      std::ostringstream counts;
      for (std::size_t f = 0; f < envelope_forces.size(); ++f) {
        const double force = envelope_forces[f];
        int survived = 0;
        for (const double phase : envelope_phases) {
          const std::string folder = "envelope_" + name + (fallback.empty() ? "" : "_" + fallback) +
                                     "_" + std::to_string(static_cast<int>(sign * force)) + "_" +
                                     std::to_string(static_cast<int>(std::lround(phase * 100)));
          const Run r = Simulate(run + " " + Fixed(sign * force, 0) + " N +" + Fixed(phase, 2),
                                 push_yaml(name, fallback, sign * force, push_start + phase),
                                 models, work / folder, section);
          survived += r.result.summary.fell ? 0 : 1;
        }
        counts << (counts.tellp() > 0 ? ", " : "") << Fixed(force, 0) << ": " << survived << "/"
               << envelope_phases.size();
        if (survived == static_cast<int>(envelope_phases.size()) && force > largest)
          largest = force;
        if (survived == 0) {  // the larger forces are not run
          section.Skipped(
              static_cast<int>((envelope_forces.size() - f - 1) * envelope_phases.size()));
          break;
        }
      }
      md << "| " << run << " | " << (sign > 0 ? "forward" : "backward") << " | "
         << (largest > 0 ? Fixed(largest, 0) : "none") << " | " << counts.str() << " |\n";
    }
  }
  md << "\n";

  // 4. Slopes.
  const std::vector<std::string> slope_policies = {"speed_li", "terrain_bili",
                                                   "terrain_bili_dense"};
  section.Start("slopes", 2 * present(slope_policies));
  std::vector<Run> slopes;
  std::vector<std::pair<double, double>> slope_speed;
  const double slope_run = options.quick ? 8.0 : 20.0;
  for (const auto& name : slope_policies) {
    if (policy(name).empty()) continue;
    for (const std::string terrain : {"slope_up10", "slope_down10"}) {
      std::ostringstream yaml;
      yaml << "description: " << terrain << " with " << name
           << "\nplant: planar\nduration: " << slope_run << "\nterrain_file: terrains/" << terrain
           << ".yaml\nspeed: 0.5\npolicy: " << policy(name).string() << "\n";
      slopes.push_back(Simulate(name + " " + terrain, yaml.str(), models,
                                work / ("slope_" + name + "_" + terrain), section));
      slope_speed.push_back(SlopeSpeed(slopes.back(), 2.5, 3.0));
    }
  }
  md << "## 4. +-10 deg slopes at 0.5 m/s (Fig. 10)\n\n"
     << "Level for the first 2 m, then 10 deg up or down. Speed error: v_measured - 0.5 m/s "
        "once the torso is 0.5 m onto the slope.\n\n"
     << "| run | fell | distance (m) | mean speed error (m/s) | speed RMS error (m/s) |\n"
     << "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const auto& s = slopes[i].result.summary;
    md << "| " << slopes[i].label << " | "
       << (s.fell ? "yes (" + Fixed(s.fall_time_s, 1) + " s)" : "no") << " | "
       << Fixed(s.distance_m, 1) << " | " << Fixed(slope_speed[i].first, 3) << " | "
       << Fixed(slope_speed[i].second, 3) << " |\n";
  }
  if (!slopes.empty()) {
    WriteTraces(work / "slopes.csv", slopes);
    if (SpeedFigure(images / "results_slopes.png", work / "slopes.csv", slopes,
                    "10 deg slopes at 0.5 m/s", false)
            .empty()) {
      md << "\n![slopes](images/results_slopes.png)\n";
    }
  }
  // 5. Recovery from the largest testing perturbations.
  const fs::path test_transitions = models / "gaits/test_transition.jsonl";
  const std::vector<PerturbedStart> starts = fs::exists(test_transitions)
                                                 ? LargestPerturbations(test_transitions, 3)
                                                 : std::vector<PerturbedStart>{};
  const std::vector<std::string> largest_start_policies = {"speed_li", "transition_nn",
                                                           "transition_svr", "unified_nn"};
  const std::vector<std::string> every_start_policies = {"transition_nn", "speed_li"};
  const std::vector<PerturbedStart> every =
      !options.quick && !starts.empty()
          ? LargestPerturbations(test_transitions, std::numeric_limits<std::size_t>::max())
          : std::vector<PerturbedStart>{};
  {
    std::set<std::string> runs;  // each (policy, start) is simulated once
    for (const auto& [names, list] :
         {std::pair{&largest_start_policies, &starts}, std::pair{&every_start_policies, &every}}) {
      for (const std::string& name : *names) {
        if (policy(name).empty()) continue;
        for (const PerturbedStart& start : *list) runs.insert(name + " " + start.id);
      }
    }
    section.Start("perturbations", static_cast<int>(runs.size()));
  }
  // m/s: the acceptance tests' steady-error bound, and twice it (the
  // steady errors of the policies are up to 0.05 m/s themselves).
  constexpr double kConvergedBand = 0.05, kWideBand = 0.1;
  const double recovery_run = options.quick ? 3.0 : 8.0;
  md << "\n## 5. Recovery from initial-state perturbations (Fig. 8)\n\n"
     << "The three largest perturbations of the transition testing set (relative to the "
        "paper's largest: 15 deg, 34 deg/s, 114 deg/s), each a start on the periodic gait at "
        "v_from with its initial state perturbed, commanded v_to (scenario keys "
        "`initial_gait_speed`, `initial_perturbation`). Steps to converge: the step after which "
        "every step's average speed is within "
     << Fixed(kWideBand, 2) << " m/s (or " << Fixed(kConvergedBand, 2)
     << " m/s) of v_to, the first step being step 1 (-1: not by the end of the run, or it "
        "fell). The step speeds start with step 1 (begun on v_from's gait). The optimal three-step "
        "transition gait reaches the periodic gait at v_to after 3 steps by construction; the "
        "paper: the transition policy needs at most one step more.\n\n"
     << "| start | policy | fell | steps to converge (0.1 m/s) | (0.05 m/s) | step speeds (m/s) "
        "|\n"
     << "|---|---|---|---|---|---|\n";
  constexpr double kRad = 180.0 / 3.14159265358979323846;
  // A perturbed start's step speeds and fall, each (policy, start) simulated
  // once: the table of every start repeats the three largest.
  struct StartRun {
    std::vector<double> speeds;
    bool fell = false;
    double fall_time_s = 0;
  };
  std::map<std::string, StartRun> start_runs;
  auto simulate_start = [&](const std::string& name, const PerturbedStart& start) {
    const std::string key = name + " " + start.id;
    if (const auto it = start_runs.find(key); it != start_runs.end()) return it->second;
    std::ostringstream yaml;
    yaml << "description: " << start.id << " with " << name
         << "\nplant: planar\nduration: " << recovery_run
         << "\nterrain_file: terrains/flat.yaml\nspeed: " << start.to
         << "\ninitial_gait_speed: " << start.from
         << "\ninitial_perturbation: {d_theta: " << start.perturbation.d_theta * kRad
         << ", d_theta_rate: " << start.perturbation.d_theta_rate * kRad
         << ", d_stance_leg_rate: " << start.perturbation.d_stance_leg_rate * kRad
         << ", d_swing_leg_rate: " << start.perturbation.d_swing_leg_rate * kRad
         << "}\npolicy: " << policy(name).string() << "\n";
    std::string dir = start.id;
    std::replace_if(
        dir.begin(), dir.end(), [](char c) { return !std::isalnum(c); }, '_');
    const Run run =
        Simulate(key, yaml.str(), models, work / ("perturbed_" + name + "_" + dir), section);
    const auto& summary = run.result.summary;
    return start_runs[key] = {StepSpeeds(run), summary.fell, summary.fall_time_s};
  };
  for (const PerturbedStart& start : starts) {
    std::string optimal;
    for (double v : start.optimal_steps) optimal += Fixed(v, 2) + " ";
    md << "| " << start.id << " | optimal (3 steps) | | 3 | 3 | " << optimal << "then "
       << Fixed(start.to, 2) << " |\n";
    for (const auto& name : largest_start_policies) {
      if (policy(name).empty()) continue;
      const StartRun s = simulate_start(name, start);
      const std::vector<double>& speeds = s.speeds;
      std::string shown;
      for (std::size_t k = 0; k < std::min<std::size_t>(8, speeds.size()); ++k) {
        shown += Fixed(speeds[k], 2) + " ";
      }
      md << "| " << start.id << " | " << name << " | "
         << (s.fell ? "yes (" + Fixed(s.fall_time_s, 1) + " s)" : "no") << " | "
         << StepsToConverge(speeds, start.to, kWideBand, s.fell) << " | "
         << StepsToConverge(speeds, start.to, kConvergedBand, s.fell) << " | " << shown << "|\n";
    }
  }
  // The paper's claim on every testing perturbation, not only the largest.
  if (!options.quick && !starts.empty()) {
    md << "\nEvery perturbed start of the testing set (" << every.size()
       << "), the same runs: within one step more than the optimal gait means converged by "
          "step 4.\n\n"
       << "| policy | starts | fell | converged by step 4 (0.1 m/s) | (0.05 m/s) | most steps "
          "(0.1 m/s) | later than step 4 (0.1 m/s) |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const auto& name : every_start_policies) {
      if (policy(name).empty()) continue;
      int fell = 0, wide = 0, narrow = 0, most = 0;
      std::string late;
      for (const PerturbedStart& start : every) {
        const StartRun run = simulate_start(name, start);
        const std::vector<double>& speeds = run.speeds;
        const bool f = run.fell;
        const int w = StepsToConverge(speeds, start.to, kWideBand, f);
        const int n = StepsToConverge(speeds, start.to, kConvergedBand, f);
        fell += f;
        wide += w > 0 && w <= 4;
        narrow += n > 0 && n <= 4;
        most = (w < 0 || most < 0) ? -1 : std::max(most, w);
        if (w < 0 || w > 4)
          late += (late.empty() ? "" : ", ") + start.id + " (" + std::to_string(w) + ")";
      }
      md << "| " << name << " | " << every.size() << " | " << fell << " | " << wide << " | "
         << narrow << " | " << most << " | " << (late.empty() ? "none" : late) << " |\n";
    }
  }
  if (starts.empty()) md << "(no transition testing library with perturbations)\n";
  systems::WriteFileAtomically(options.out, md.str());
  section.bar.Finish();
  std::printf("%s: written\n", options.out.c_str());
  return 0;
}

}  // namespace marlo::apps
