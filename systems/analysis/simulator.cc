#include "systems/analysis/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "systems/analysis/dormand_prince45_integrator.h"

namespace marlo::systems {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Simulator::Simulator(const System& system, std::unique_ptr<Context> context)
    : system_(system),
      context_(context ? std::move(context) : system.CreateDefaultContext()),
      integrator_(std::make_unique<DormandPrince45Integrator>(1e-6, 0.01)) {
  system_.ValidateContext(*context_);
  derivative_function_ = [this](double t, const Eigen::VectorXd& x, Eigen::VectorXd* xdot) {
    Derivatives(t, x, xdot);
  };
}

Simulator::~Simulator() = default;

void Simulator::set_integrator(std::unique_ptr<Integrator> integrator) {
  if (!integrator) throw std::invalid_argument("Simulator: null integrator");
  integrator_ = std::move(integrator);
}

void Simulator::set_target_realtime_rate(double rate) {
  if (!(rate >= 0) || !std::isfinite(rate)) {
    throw std::invalid_argument("Simulator: target real-time rate must be >= 0, got " +
                                std::to_string(rate));
  }
  realtime_rate_ = rate;
}

void Simulator::set_witness_time_tolerance(double tolerance) {
  if (!(tolerance > 0)) {
    throw std::invalid_argument("Simulator: witness time tolerance must be positive");
  }
  witness_tolerance_ = tolerance;
}

bool Simulator::IsDue(double event_time, double now) const {
  return event_time <= now + 1e-12 * std::max(1.0, std::abs(now));
}

void Simulator::Initialize() {
  const auto wall_start = Clock::now();
  leaves_.clear();
  system_.CollectLeaves(context_.get(), &leaves_);
  continuous_offsets_.clear();
  num_continuous_ = 0;
  timed_.clear();
  witnesses_.clear();
  triggered_witnesses_.clear();
  next_states_.assign(leaves_.size(), State());
  next_discrete_.assign(leaves_.size(), DiscreteValues());
  derivative_buffers_.assign(leaves_.size(), Eigen::VectorXd());
  const double t0 = context_->get_time();
  for (int i = 0; i < static_cast<int>(leaves_.size()); ++i) {
    const LeafSystem& leaf = *leaves_[i].system;
    continuous_offsets_.push_back(num_continuous_);
    num_continuous_ += leaf.num_continuous_states();
    for (const PeriodicEvent& event : leaf.periodic_events()) {
      // The first k whose time is not before t0 (within rounding).
      long k = 0;
      if (t0 > event.offset) {
        k = static_cast<long>(std::ceil((t0 - event.offset) / event.period - 1e-9));
      }
      timed_.push_back(TimedEvent{i, &event, k});
    }
    for (const WitnessFunction& w : leaf.witness_functions()) witnesses_.push_back({i, &w, 0});
  }
  integrator_->Reset();

  // Initialization events: unrestricted, then discrete, then publish.
  std::vector<const UnrestrictedUpdateCallback*> unrestricted;
  std::vector<int> unrestricted_leaves;
  std::vector<const DiscreteUpdateCallback*> discrete;
  std::vector<int> discrete_leaves;
  for (int i = 0; i < static_cast<int>(leaves_.size()); ++i) {
    for (const EventHandler& handler : leaves_[i].system->initialization_events()) {
      if (handler.kind == EventKind::kUnrestrictedUpdate) {
        unrestricted.push_back(&handler.unrestricted);
        unrestricted_leaves.push_back(i);
      } else if (handler.kind == EventKind::kDiscreteUpdate) {
        discrete.push_back(&handler.discrete);
        discrete_leaves.push_back(i);
      }
    }
  }
  RunUnrestrictedUpdates(unrestricted, unrestricted_leaves);
  RunDiscreteUpdates(discrete, discrete_leaves);
  for (const LeafAndContext& leaf : leaves_) {
    for (const EventHandler& handler : leaf.system->initialization_events()) {
      if (handler.kind == EventKind::kPublish) {
        handler.publish(*leaf.context);
        ++stats_.publishes;
      }
    }
  }
  HandlePublishesDueNow();
  RefreshWitnessValues();
  initialized_ = true;
  stats_.wall_time_s += Seconds(Clock::now() - wall_start);
}

void Simulator::Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd* xdot) {
  context_->SetTime(t);
  ScatterContinuousState(x);
  xdot->resize(num_continuous_);
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    const int n = leaves_[i].system->num_continuous_states();
    if (n == 0) continue;
    leaves_[i].system->CalcTimeDerivatives(*leaves_[i].context, &derivative_buffers_[i]);
    xdot->segment(continuous_offsets_[i], n) = derivative_buffers_[i];
  }
}

void Simulator::GatherContinuousState(Eigen::VectorXd* x) const {
  x->resize(num_continuous_);
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    const int n = leaves_[i].system->num_continuous_states();
    if (n > 0) x->segment(continuous_offsets_[i], n) = leaves_[i].context->get_continuous_state();
  }
}

void Simulator::ScatterContinuousState(const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    const int n = leaves_[i].system->num_continuous_states();
    if (n > 0) {
      leaves_[i].context->get_mutable_continuous_state() = x.segment(continuous_offsets_[i], n);
    }
  }
}

// All handlers read the state before any of them is applied; handlers of
// one leaf write into the same next state, in declaration order.
void Simulator::RunUnrestrictedUpdates(
    const std::vector<const UnrestrictedUpdateCallback*>& callbacks,
    const std::vector<int>& leaves) {
  if (callbacks.empty()) return;
  std::vector<int> touched;
  for (std::size_t e = 0; e < callbacks.size(); ++e) {
    const int i = leaves[e];
    if (std::find(touched.begin(), touched.end(), i) == touched.end()) {
      next_states_[i].CopyFrom(leaves_[i].context->get_state());
      touched.push_back(i);
    }
    (*callbacks[e])(*leaves_[i].context, &next_states_[i]);
    ++stats_.unrestricted_updates;
  }
  for (int i : touched) leaves_[i].context->get_mutable_state().CopyFrom(next_states_[i]);
}

void Simulator::RunDiscreteUpdates(const std::vector<const DiscreteUpdateCallback*>& callbacks,
                                   const std::vector<int>& leaves) {
  if (callbacks.empty()) return;
  std::vector<int> touched;
  for (std::size_t e = 0; e < callbacks.size(); ++e) {
    const int i = leaves[e];
    if (std::find(touched.begin(), touched.end(), i) == touched.end()) {
      next_discrete_[i].CopyFrom(leaves_[i].context->get_state().get_discrete_state());
      touched.push_back(i);
    }
    (*callbacks[e])(*leaves_[i].context, &next_discrete_[i]);
    ++stats_.discrete_updates;
  }
  for (int i : touched) {
    leaves_[i].context->get_mutable_state().get_mutable_discrete_state().CopyFrom(
        next_discrete_[i]);
  }
}

void Simulator::HandleUpdatesDueNow() {
  const double now = context_->get_time();
  std::vector<const UnrestrictedUpdateCallback*> unrestricted;
  std::vector<int> unrestricted_leaves;
  for (int w : triggered_witnesses_) {
    if (witnesses_[w].function->on_trigger) {
      unrestricted.push_back(&witnesses_[w].function->on_trigger);
      unrestricted_leaves.push_back(witnesses_[w].leaf);
    }
  }
  triggered_witnesses_.clear();
  std::vector<TimedEvent*> due_discrete;
  for (TimedEvent& event : timed_) {
    if (event.event->handler.kind == EventKind::kPublish || !IsDue(event.time(), now)) continue;
    if (event.event->handler.kind == EventKind::kUnrestrictedUpdate) {
      unrestricted.push_back(&event.event->handler.unrestricted);
      unrestricted_leaves.push_back(event.leaf);
      ++event.k;
    } else {
      due_discrete.push_back(&event);
    }
  }
  RunUnrestrictedUpdates(unrestricted, unrestricted_leaves);
  std::vector<const DiscreteUpdateCallback*> discrete;
  std::vector<int> discrete_leaves;
  for (TimedEvent* event : due_discrete) {
    discrete.push_back(&event->event->handler.discrete);
    discrete_leaves.push_back(event->leaf);
    ++event->k;
  }
  RunDiscreteUpdates(discrete, discrete_leaves);
  if (!unrestricted.empty()) integrator_->Reset();
}

void Simulator::HandlePublishesDueNow() {
  const double now = context_->get_time();
  for (const LeafAndContext& leaf : leaves_) {
    for (const PublishCallback& publish : leaf.system->per_step_publish_events()) {
      publish(*leaf.context);
      ++stats_.publishes;
    }
  }
  for (TimedEvent& event : timed_) {
    if (event.event->handler.kind != EventKind::kPublish) continue;
    while (IsDue(event.time(), now)) {
      event.event->handler.publish(*leaves_[event.leaf].context);
      ++stats_.publishes;
      ++event.k;
    }
  }
}

double Simulator::NextEventTime() const {
  double next = std::numeric_limits<double>::infinity();
  for (const TimedEvent& event : timed_) next = std::min(next, event.time());
  return next;
}

void Simulator::RefreshWitnessValues() {
  for (Witness& w : witnesses_) w.value = w.function->guard(*leaves_[w.leaf].context);
}

bool Simulator::Crossed(const Witness& w, double before, double after) const {
  switch (w.function->direction) {
    case WitnessDirection::kPositiveToNegative:
      return before > 0 && after <= 0;
    case WitnessDirection::kNegativeToPositive:
      return before < 0 && after >= 0;
    case WitnessDirection::kCrossesZero:
      return (before > 0 && after <= 0) || (before < 0 && after >= 0);
  }
  return false;
}

bool Simulator::IntegrateStep(double target) {
  const double t0 = context_->get_time();
  if (num_continuous_ == 0) {
    context_->SetTime(target);
  } else {
    GatherContinuousState(&x_);
    x_start_ = x_;
    const int rejected_before = integrator_->num_rejected_steps();
    const double taken = integrator_->Step(derivative_function_, t0, &x_, target - t0);
    stats_.rejected_integrator_steps += integrator_->num_rejected_steps() - rejected_before;
    ++stats_.integrator_steps;
    double t1 = (taken >= target - t0) ? target : t0 + taken;
    // Fixed steps that add up to an event time land a rounding error short
    // of it; snap instead of taking a step of 1e-17 s.
    if (target - t1 <= 1e-12 * std::max(1.0, std::abs(target))) t1 = target;
    context_->SetTime(t1);
    ScatterContinuousState(x_);
  }
  if (witnesses_.empty()) return false;

  auto crossed_set = [&](const std::vector<double>& after) {
    std::vector<int> crossed;
    for (int w = 0; w < static_cast<int>(witnesses_.size()); ++w) {
      if (Crossed(witnesses_[w], witnesses_[w].value, after[w])) crossed.push_back(w);
    }
    return crossed;
  };
  auto evaluate = [&]() {
    std::vector<double> values(witnesses_.size());
    for (std::size_t w = 0; w < witnesses_.size(); ++w) {
      values[w] = witnesses_[w].function->guard(*leaves_[witnesses_[w].leaf].context);
    }
    return values;
  };
  std::vector<double> after = evaluate();
  std::vector<int> crossed = crossed_set(after);
  if (crossed.empty()) {
    for (std::size_t w = 0; w < witnesses_.size(); ++w) witnesses_[w].value = after[w];
    return false;
  }

  // Bisect [lo, hi] for the first crossing, always integrating afresh from
  // the step's start so the localized state is as accurate as the step.
  const double t_end = context_->get_time();
  double lo = t0, hi = t_end;
  Eigen::VectorXd x_hi = x_;
  auto state_at = [&](double t) {
    context_->SetTime(t);
    if (num_continuous_ > 0) {
      x_ = x_start_;
      integrator_->Reset();
      integrator_->IntegrateTo(derivative_function_, t0, &x_, t);
      ScatterContinuousState(x_);
    }
  };
  while (hi - lo > witness_tolerance_) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    state_at(mid);
    std::vector<double> values = evaluate();
    std::vector<int> early = crossed_set(values);
    if (!early.empty()) {
      hi = mid;
      x_hi = x_;
      crossed = std::move(early);
    } else {
      lo = mid;
    }
  }
  context_->SetTime(hi);
  if (num_continuous_ > 0) ScatterContinuousState(x_hi);
  integrator_->Reset();
  triggered_witnesses_ = crossed;
  stats_.witness_triggers += static_cast<long>(crossed.size());
  return true;
}

bool Simulator::PaceUntilDue() const {
  // Compared in seconds as doubles: at a tiny rate the due time is past what
  // a clock duration holds (1e-300 gives infinity), and must still be waited for.
  constexpr double kSlice = 0.05;  // s between looks at the interrupt flag
  const double due = (context_->get_time() - pacing_sim_start_) / realtime_rate_;
  while (true) {
    if (interrupt_ != nullptr && interrupt_->load()) return true;
    const double ahead = due - Seconds(Clock::now() - pacing_wall_start_);
    if (!(ahead > 0)) return false;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(ahead, kSlice)));
  }
}

AdvanceResult Simulator::AdvanceTo(double end_time) {
  if (!initialized_) Initialize();
  const auto wall_start = Clock::now();
  const double sim_start = context_->get_time();
  if (end_time < sim_start) {
    throw std::invalid_argument("Simulator::AdvanceTo(" + std::to_string(end_time) +
                                "): the context is already at t = " + std::to_string(sim_start));
  }
  if (realtime_rate_ > 0) {
    pacing_wall_start_ = wall_start;
    pacing_sim_start_ = sim_start;
  }
  AdvanceResult result;
  while (context_->get_time() < end_time) {
    HandleUpdatesDueNow();
    RefreshWitnessValues();
    double target = std::min(end_time, NextEventTime());
    const double now = context_->get_time();
    if (target <= now) target = end_time;  // only publishes at `now`: already handled
    IntegrateStep(target);
    ++stats_.steps;
    HandlePublishesDueNow();
    if (interrupt_ != nullptr && interrupt_->load()) {
      result.interrupted = true;
      break;
    }
    if (monitor_) {
      MonitorStatus status = monitor_(*context_);
      if (status.stop) {
        result.stopped_by_monitor = true;
        result.stop_reason = std::move(status.reason);
        break;
      }
    }
    if (realtime_rate_ > 0 && PaceUntilDue()) {
      result.interrupted = true;
      break;
    }
  }
  result.time = context_->get_time();
  stats_.simulated_time_s += result.time - sim_start;
  stats_.wall_time_s += Seconds(Clock::now() - wall_start);
  return result;
}

}  // namespace marlo::systems
