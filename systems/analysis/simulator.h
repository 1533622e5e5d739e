#pragma once
// Simulator: advances a system's context through time, running its events
// and integrating its continuous state.
//
// The order of one step, from time t (events at t already known):
//   1. Unrestricted updates due at t (periodic ones and those triggered by a
//      witness crossing localized at t), all evaluated on the same state and
//      then applied together.
//   2. Discrete updates due at t, evaluated on the state after step 1 and
//      then applied together.
//   3. Time advances to t' = min(next event time, AdvanceTo's end, t + one
//      integrator step); continuous state is integrated over [t, t'] and
//      witness functions are checked; a crossing is localized to within the
//      witness time tolerance and t' becomes the time just after it.
//   4. Publish events at t': per-step publishes, then periodic publishes due
//      at t'. Updates due at t' run at the start of the next step, so
//      a publish sees the state *before* the updates of its own instant.
//   5. The interrupt flag (if set) or the monitor (if any) may stop the run;
//      real-time pacing sleeps, waking to look at the interrupt flag at least
//      every 50 ms, so a stop request is answered at any pacing rate.
// Initialize() runs the initialization events (unrestricted, then discrete,
// then publish) and then the per-step and periodic publishes due at the
// start time. AdvanceTo(t) never runs updates due exactly at t; the next
// AdvanceTo begins with them.
//
// Periodic event times are offset + k * period with integer k, so a 1 kHz
// and a 500 Hz event coincide exactly every 2 ms.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "systems/analysis/integrator.h"
#include "systems/framework/leaf_system.h"

namespace marlo::systems {

struct MonitorStatus {
  bool stop = false;
  std::string reason;
  static MonitorStatus Continue() { return {}; }
  static MonitorStatus Stop(std::string why) { return {true, std::move(why)}; }
};
using Monitor = std::function<MonitorStatus(const Context&)>;

struct SimulatorStatistics {
  long steps = 0;
  long integrator_steps = 0;
  long rejected_integrator_steps = 0;
  long discrete_updates = 0;
  long unrestricted_updates = 0;
  long publishes = 0;
  long witness_triggers = 0;
  double wall_time_s = 0;
  double simulated_time_s = 0;
  double realtime_factor() const { return wall_time_s > 0 ? simulated_time_s / wall_time_s : 0; }
};

struct AdvanceResult {
  double time = 0;
  bool stopped_by_monitor = false;
  std::string stop_reason;
  bool interrupted = false;  // the interrupt flag stopped the run
};

class Simulator {
 public:
  // Simulates `system` from `context` (a default context when null). The
  // system must outlive the simulator.
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr);
  ~Simulator();

  // Default: Dormand-Prince 4(5) with accuracy 1e-6 and max step 0.01 s.
  void set_integrator(std::unique_ptr<Integrator> integrator);
  Integrator& get_integrator() { return *integrator_; }
  // 0 (default) runs as fast as possible; 1 paces to the wall clock; any
  // finite rate > 0 paces (a tiny one all but stops the clock).
  void set_target_realtime_rate(double rate);
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }
  // When `*flag` becomes true (e.g. in a signal handler), AdvanceTo returns
  // after the current step, or within 50 ms of pacing sleep. Null: none.
  void set_interrupt_flag(const std::atomic<bool>* flag) { interrupt_ = flag; }
  void set_witness_time_tolerance(double tolerance);

  void Initialize();
  AdvanceResult AdvanceTo(double end_time);

  const Context& get_context() const { return *context_; }
  // After changing state through this, call Initialize() again if events
  // or witness functions depend on what was changed.
  Context& get_mutable_context() { return *context_; }
  const System& get_system() const { return system_; }
  const SimulatorStatistics& statistics() const { return stats_; }
  void ResetStatistics() { stats_ = {}; }

 private:
  struct TimedEvent {
    int leaf;
    const PeriodicEvent* event;
    long k;
    double time() const { return event->offset + static_cast<double>(k) * event->period; }
  };
  struct Witness {
    int leaf;
    const WitnessFunction* function;
    double value = 0;
  };

  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd* xdot);
  void GatherContinuousState(Eigen::VectorXd* x) const;
  void ScatterContinuousState(const Eigen::VectorXd& x);
  void RunUnrestrictedUpdates(const std::vector<const UnrestrictedUpdateCallback*>& callbacks,
                              const std::vector<int>& leaves);
  void RunDiscreteUpdates(const std::vector<const DiscreteUpdateCallback*>& callbacks,
                          const std::vector<int>& leaves);
  void HandleUpdatesDueNow();
  void HandlePublishesDueNow();
  double NextEventTime() const;
  // Integrates one step towards `target`; returns whether a witness fired.
  bool IntegrateStep(double target);
  bool Crossed(const Witness& w, double before, double after) const;
  void RefreshWitnessValues();
  bool IsDue(double event_time, double now) const;
  // Sleeps until the wall clock catches up with the simulated time at the
  // target rate; true if the interrupt flag was raised meanwhile.
  bool PaceUntilDue() const;

  const System& system_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<Integrator> integrator_;
  Monitor monitor_;
  const std::atomic<bool>* interrupt_ = nullptr;
  double realtime_rate_ = 0;
  double witness_tolerance_ = 1e-12;
  bool initialized_ = false;

  std::vector<LeafAndContext> leaves_;
  std::vector<int> continuous_offsets_;  // per leaf
  int num_continuous_ = 0;
  std::vector<TimedEvent> timed_;
  std::vector<Witness> witnesses_;
  std::vector<int> triggered_witnesses_;       // pending unrestricted updates
  std::vector<State> next_states_;             // per leaf, reused
  std::vector<DiscreteValues> next_discrete_;  // per leaf, reused
  std::vector<Eigen::VectorXd> derivative_buffers_;
  Eigen::VectorXd x_, x_start_;
  DerivativeFunction derivative_function_;

  SimulatorStatistics stats_;
  std::chrono::steady_clock::time_point pacing_wall_start_;
  double pacing_sim_start_ = 0;
};

}  // namespace marlo::systems
