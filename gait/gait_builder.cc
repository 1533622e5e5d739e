#include "gait/gait_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "gait/gait_library.h"

namespace marlo::gait {
namespace {

using Clock = std::chrono::steady_clock;

struct SolvedPoint {
  double speed = 0, height = 0;
  Eigen::VectorXd decision;
};

// Solved periodic gaits for warm starts, shared by the workers.
class WarmStartPool {
 public:
  WarmStartPool(double speed_unit, double height_unit)
      : speed_unit_(speed_unit > 0 ? speed_unit : 1),
        height_unit_(height_unit > 0 ? height_unit : 1) {}

  void Add(double v, double h, const Eigen::VectorXd& x) {
    std::lock_guard<std::mutex> lock(mutex_);
    points_.push_back({v, h, x});
  }
  // The decision vectors of the `count` nearest solved gaits, nearest first.
  std::vector<Eigen::VectorXd> Nearest(double v, double h, std::size_t count) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const SolvedPoint& p = points_[i];
      order.emplace_back(std::hypot((p.speed - v) / speed_unit_, (p.height - h) / height_unit_), i);
    }
    std::sort(order.begin(), order.end());
    std::vector<Eigen::VectorXd> out;
    for (std::size_t k = 0; k < order.size() && k < count; ++k) {
      out.push_back(points_[order[k].second].decision);
    }
    return out;
  }

 private:
  double speed_unit_, height_unit_;
  mutable std::mutex mutex_;
  std::vector<SolvedPoint> points_;
};

GaitRecord FailureRecord(const GaitTask& task, const std::string& status) {
  GaitRecord r;
  r.id = task.kind == GaitKind::kPeriodic ? task.id : task.id + "/s0";
  r.task_index = task.index;
  r.kind = task.kind;
  r.status = status;
  r.solver_result = "NONE";
  r.margins.fill(-1);
  return r;
}

void Label(const GaitTask& task, const GaitSpec& spec, GaitSolution& solution) {
  for (GaitRecord& r : solution.records) {
    r.task_index = task.index;
    r.kind = task.kind;
    if (task.kind == GaitKind::kPeriodic) {
      r.id = task.id;
      r.speed_index = task.speed_index;
      r.height_index = task.height_index;
    } else {
      r.id = task.id + "/s" + std::to_string(r.step_index);
      r.perturbation_index = task.perturbation_index;
      r.features.commanded_speed = task.to_speed;
      if (r.step_index == 0) r.features.previous_step_speed = task.from_speed;
    }
    (void)spec;
  }
}

const GaitRecord* FindPeriodic(const std::vector<GaitRecord>& records, double v, double h) {
  for (const GaitRecord& r : records) {
    if (r.kind == GaitKind::kPeriodic && std::abs(r.features.commanded_speed - v) < 1e-9 &&
        std::abs(r.features.terrain_height - h) < 1e-9) {
      return &r;
    }
  }
  return nullptr;
}

}  // namespace

bool InShard(int task_index, int shard_index, int shard_count) {
  return task_index % shard_count == shard_index;
}

std::string TaskIdOf(const GaitRecord& record) {
  if (record.kind == GaitKind::kPeriodic) return record.id;
  const std::size_t slash = record.id.rfind("/s");
  return slash == std::string::npos ? record.id : record.id.substr(0, slash);
}

BuildSummary BuildGaitLibrary(const plants::RobotDescription& robot, const GaitSpec& spec,
                              const std::filesystem::path& library, const BuildOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw std::invalid_argument("shard: expected 0 <= index < count, found " +
                                std::to_string(options.shard_index) + "/" +
                                std::to_string(options.shard_count));
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const auto start_time = Clock::now();
  const std::vector<GaitTask> all_tasks = ExpandTasks(spec);

  // Transitions need their periodic gaits; check them all before starting.
  std::vector<GaitRecord> periodic;
  if (spec.kind == GaitSpec::Kind::kTransition) {
    periodic = LoadGaitLibrary(spec.periodic_library).records;
    for (const auto& [from, to] : spec.pairs) {
      for (double v : {from, to}) {
        if (!FindPeriodic(periodic, v, spec.transition_height)) {
          throw SpecError(spec.source.string() +
                          ": 'pairs': no periodic gait at v = " + std::to_string(v) +
                          " m/s, h = " + std::to_string(spec.transition_height) + " m in '" +
                          spec.periodic_library.string() + "'");
        }
      }
    }
  }

  GaitLibraryAppender out(library, spec.ToJson());
  // Drop multi-step groups that were only partly written.
  std::map<std::string, int> steps_present;
  for (const GaitRecord& r : out.existing_solved()) ++steps_present[TaskIdOf(r)];
  std::vector<GaitRecord> complete;
  bool dropped = false;
  for (const GaitRecord& r : out.existing_solved()) {
    if (steps_present[TaskIdOf(r)] == r.step_count) {
      complete.push_back(r);
    } else {
      dropped = true;
    }
  }
  if (dropped) out.ReplaceSolved(complete);
  std::set<std::string> done;
  for (const GaitRecord& r : complete) done.insert(TaskIdOf(r));
  if (!options.retry_failed) {
    for (const GaitRecord& r : out.existing_failed()) done.insert(TaskIdOf(r));
  }

  BuildSummary summary;
  std::vector<GaitTask> todo;
  for (const GaitTask& t : all_tasks) {
    if (!InShard(t.index, options.shard_index, options.shard_count)) continue;
    ++summary.shard_tasks;
    if (done.count(t.id)) {
      ++summary.skipped;
      continue;
    }
    todo.push_back(t);
  }

  WarmStartPool pool(spec.speed.step, spec.terrain_height.step);
  if (spec.kind == GaitSpec::Kind::kPeriodicGrid) {
    for (const GaitRecord& r : complete) {
      pool.Add(r.features.commanded_speed, r.features.terrain_height,
               GaitOptimizer::PeriodicDecisionFromRecord(r));
    }
    // Continuation: from the grid's centre outwards.
    const double vc = 0.5 * (spec.speed.min + spec.speed.max);
    const double hc = 0.5 * (spec.terrain_height.min + spec.terrain_height.max);
    const double vu = spec.speed.step > 0 ? spec.speed.step : 1;
    const double hu = spec.terrain_height.step > 0 ? spec.terrain_height.step : 1;
    std::stable_sort(todo.begin(), todo.end(), [&](const GaitTask& a, const GaitTask& b) {
      return std::hypot((a.speed - vc) / vu, (a.terrain_height - hc) / hu) <
             std::hypot((b.speed - vc) / vu, (b.terrain_height - hc) / hu);
    });
  }

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  BuildProgress progress;
  progress.total = static_cast<int>(todo.size());
  std::set<std::string> solved_now;
  std::mutex solved_now_mutex;

  auto RunWorker = [&]() {
    // Each worker its own model: nothing mutable is shared between threads.
    const plants::PlanarRigidModel model(robot);
    const GaitOptimizer optimizer(model, spec.optimizer);
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) break;
      const GaitTask& task = todo[k];
      GaitSolution solution;
      std::string start = "cold";
      try {
        if (task.kind == GaitKind::kPeriodic) {
          // Attempts: the nearest solved gait, the geometric guess, then the
          // next nearest solved gaits; the first valid one wins.
          const std::vector<Eigen::VectorXd> neighbours =
              options.warm_start ? pool.Nearest(task.speed, task.terrain_height, 3)
                                 : std::vector<Eigen::VectorXd>{};
          std::vector<const Eigen::VectorXd*> attempts;
          if (!neighbours.empty()) attempts.push_back(&neighbours[0]);
          attempts.push_back(nullptr);
          for (std::size_t i = 1; i < neighbours.size(); ++i) attempts.push_back(&neighbours[i]);
          double spent = 0, spent_cpu = 0;
          for (std::size_t a = 0; a < attempts.size(); ++a) {
            GaitSolution attempt =
                optimizer.SolvePeriodic(task.speed, task.terrain_height, attempts[a]);
            spent += attempt.solve_time;
            spent_cpu += attempt.solve_cpu_time;
            if (attempt.valid || a == 0) solution = std::move(attempt);
            if (solution.valid) {
              start = a == 0 ? (attempts[a] ? "warm" : "cold")
                             : (attempts[a] ? "warm_retry" : "cold_after_warm");
              break;
            }
          }
          solution.solve_time = spent;
          solution.solve_cpu_time = spent_cpu;
          if (solution.valid) pool.Add(task.speed, task.terrain_height, solution.decision);
        } else {
          const GaitRecord* from = FindPeriodic(periodic, task.from_speed, task.terrain_height);
          const GaitRecord* to = FindPeriodic(periodic, task.to_speed, task.terrain_height);
          StepState initial{from->q0, from->qdot0};
          task.perturbation.ApplyTo(initial.q, initial.dq);
          const StepState target{to->q0, to->qdot0};
          const int steps = spec.steps;
          constexpr int kStride = GaitOptimizer::kPeriodicDecisionSize;
          Eigen::VectorXd warm(kStride * steps);
          const Eigen::VectorXd a = GaitOptimizer::PeriodicDecisionFromRecord(*from);
          const Eigen::VectorXd b = GaitOptimizer::PeriodicDecisionFromRecord(*to);
          for (int s = 0; s < steps; ++s) {
            // From the from-gait towards the to-gait, reaching it at the last step.
            const double w = static_cast<double>(s + 1) / steps;
            warm.segment(kStride * s, kStride) = (1 - w) * a + w * b;
          }
          solution = optimizer.SolveMultiStep(initial, target, steps, task.terrain_height, warm);
          for (GaitRecord& r : solution.records) {
            r.transition_from = from->speed_index;
            r.transition_to = to->speed_index;
          }
        }
        Label(task, spec, solution);
        for (GaitRecord& r : solution.records) {
          r.start = start;
          r.solve_time = solution.solve_time;
          r.solve_cpu_time = solution.solve_cpu_time;
        }
      } catch (const std::exception& e) {
        solution = GaitSolution{};
        solution.status = std::string("error: ") + e.what();
      }
      if (solution.records.empty()) {
        solution.records.push_back(FailureRecord(task, solution.status));
      }
      for (GaitRecord& r : solution.records)
        r.status = solution.valid ? std::string(kStatusSolved) : solution.status;
      out.Append(solution.records);
      if (solution.valid) {
        std::lock_guard<std::mutex> lock(solved_now_mutex);
        solved_now.insert(task.id);
      }
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++progress.done;
      if (solution.valid) {
        ++progress.solved;
        ++summary.solved;
      } else {
        ++progress.failed;
        ++summary.failed;
        summary.failures.push_back(task.id + ": " + solution.status);
      }
      progress.elapsed = std::chrono::duration<double>(Clock::now() - start_time).count();
      progress.last_id = task.id;
      progress.last_status = solution.valid ? std::string(kStatusSolved) : solution.status;
      if (options.progress) options.progress(progress);
    }
  };
  std::exception_ptr worker_error;
  auto worker = [&]() {
    try {
      RunWorker();
    } catch (...) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (!worker_error) worker_error = std::current_exception();
      next = todo.size();  // the others stop after their current task
    }
  };
  std::vector<std::thread> threads;
  const int n_threads = std::min<int>(jobs, std::max<std::size_t>(todo.size(), 1));
  for (int i = 0; i < n_threads; ++i) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (worker_error) std::rethrow_exception(worker_error);
  // A retry that solved a task makes its old failure record stale.
  std::vector<GaitRecord> still_failed;
  for (const GaitRecord& r : out.existing_failed()) {
    if (!solved_now.count(TaskIdOf(r))) still_failed.push_back(r);
  }
  if (still_failed.size() != out.existing_failed().size()) out.ReplaceFailed(still_failed);
  // Every task of the shard was tried: sorted, and marked complete for verify.
  out.Finish();
  summary.wall_time = std::chrono::duration<double>(Clock::now() - start_time).count();
  return summary;
}

}  // namespace marlo::gait
