#include "gait/gait_optimizer.h"

#include <nlopt.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <stdexcept>
#include <string>

namespace marlo::gait {
namespace {

constexpr double kLengthScale = 0.1;  // m, scales the landing-point equalities
// What an evaluation whose integration blew up reports: far from feasible,
// but finite, so that SLSQP's line search backs off instead of failing.
constexpr double kBlownUp = 1e6;

std::string ResultName(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "SUCCESS";
    case NLOPT_STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED:
      return "FTOL_REACHED";
    case NLOPT_XTOL_REACHED:
      return "XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    case NLOPT_FAILURE:
      return "FAILURE";
    case NLOPT_INVALID_ARGS:
      return "INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP:
      return "FORCED_STOP";
    default:
      return "UNKNOWN(" + std::to_string(static_cast<int>(r)) + ")";
  }
}

// Objective, equalities and inequalities at one point.
struct Values {
  double f = 0;
  std::vector<double> eq;
  std::vector<double> ineq;
};

// A problem NLopt sees through finite differences.
class Problem {
 public:
  virtual ~Problem() = default;
  virtual int size() const = 0;
  virtual int equality_count() const = 0;
  virtual int inequality_count() const = 0;
  // Fills v (sizes as declared); returns false if the simulation blew up.
  virtual bool Evaluate(const Eigen::VectorXd& x, Values& v) = 0;
};

// Values and finite-difference Jacobians at the last point NLopt asked for;
// SLSQP asks for the objective and each constraint set at the same point, so
// the whole differentiation runs once per point.
class DifferentiatedProblem {
 public:
  DifferentiatedProblem(Problem& problem, const OptimizerOptions& options)
      : problem_(problem), options_(options) {}

  void Ensure(const double* x_raw, bool need_gradient) {
    const int n = problem_.size();
    Eigen::Map<const Eigen::VectorXd> x(x_raw, n);
    const bool same = have_ && x_.size() == n && x_ == x;
    if (same && (have_gradient_ || !need_gradient)) return;
    x_ = x;
    ++evaluations_;
    Evaluate(x_, value_);
    have_ = true;
    have_gradient_ = false;
    if (!need_gradient) return;
    grad_f_.resize(n);
    jac_eq_.resize(problem_.equality_count(), n);
    jac_ineq_.resize(problem_.inequality_count(), n);
    Eigen::VectorXd xp = x_;
    for (int i = 0; i < n; ++i) {
      const bool central = options_.derivatives == FiniteDifference::kCentral;
      const double step = (central ? options_.central_step : options_.forward_step) *
                          std::max(1.0, std::abs(x_[i]));
      xp[i] = x_[i] + step;
      const double hp = xp[i] - x_[i];  // the step actually representable
      Evaluate(xp, plus_);
      if (central) {
        xp[i] = x_[i] - step;
        const double hm = x_[i] - xp[i];
        Evaluate(xp, minus_);
        const double width = hp + hm;
        grad_f_[i] = (plus_.f - minus_.f) / width;
        for (int r = 0; r < jac_eq_.rows(); ++r) {
          jac_eq_(r, i) = (plus_.eq[r] - minus_.eq[r]) / width;
        }
        for (int r = 0; r < jac_ineq_.rows(); ++r) {
          jac_ineq_(r, i) = (plus_.ineq[r] - minus_.ineq[r]) / width;
        }
      } else {
        grad_f_[i] = (plus_.f - value_.f) / hp;
        for (int r = 0; r < jac_eq_.rows(); ++r) {
          jac_eq_(r, i) = (plus_.eq[r] - value_.eq[r]) / hp;
        }
        for (int r = 0; r < jac_ineq_.rows(); ++r) {
          jac_ineq_(r, i) = (plus_.ineq[r] - value_.ineq[r]) / hp;
        }
      }
      xp[i] = x_[i];
    }
    have_gradient_ = true;
  }

  static double Objective(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<DifferentiatedProblem*>(data);
    self->Ensure(x, grad != nullptr);
    if (grad) std::memcpy(grad, self->grad_f_.data(), n * sizeof(double));
    return self->value_.f;
  }
  static void Equalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<DifferentiatedProblem*>(data);
    self->Ensure(x, grad != nullptr);
    std::memcpy(result, self->value_.eq.data(), m * sizeof(double));
    if (grad) CopyRowMajor(self->jac_eq_, grad, m, n);
  }
  static void Inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                           void* data) {
    auto* self = static_cast<DifferentiatedProblem*>(data);
    self->Ensure(x, grad != nullptr);
    std::memcpy(result, self->value_.ineq.data(), m * sizeof(double));
    if (grad) CopyRowMajor(self->jac_ineq_, grad, m, n);
  }

  int evaluations() const { return evaluations_; }

 private:
  static void CopyRowMajor(const Eigen::MatrixXd& j, double* out, unsigned m, unsigned n) {
    for (unsigned r = 0; r < m; ++r) {
      for (unsigned c = 0; c < n; ++c) out[r * n + c] = j(r, c);
    }
  }

  void Evaluate(const Eigen::VectorXd& x, Values& v) {
    v.eq.resize(problem_.equality_count());
    v.ineq.clear();
    v.ineq.reserve(problem_.inequality_count());
    const bool ok = problem_.Evaluate(x, v);
    v.ineq.resize(problem_.inequality_count(), kBlownUp);
    if (!ok || !std::isfinite(v.f)) {
      v.f = kBlownUp;
      std::fill(v.eq.begin(), v.eq.end(), kBlownUp);
      std::fill(v.ineq.begin(), v.ineq.end(), kBlownUp);
    }
    for (double& e : v.eq) {
      if (!std::isfinite(e)) e = kBlownUp;
    }
    for (double& g : v.ineq) {
      if (!std::isfinite(g)) g = kBlownUp;
    }
  }

  Problem& problem_;
  const OptimizerOptions& options_;
  Eigen::VectorXd x_;
  bool have_ = false;
  bool have_gradient_ = false;
  Values value_, plus_, minus_;
  Eigen::VectorXd grad_f_;
  Eigen::MatrixXd jac_eq_, jac_ineq_;
  int evaluations_ = 0;
};

struct NloptRun {
  Eigen::VectorXd x;
  nlopt_result result = NLOPT_FAILURE;
  int evaluations = 0;
  double seconds = 0;
  double cpu_seconds = 0;
};

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

NloptRun RunSlsqp(Problem& problem, const Eigen::VectorXd& start, const OptimizerOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const double cpu_begin = ThreadCpuSeconds();
  DifferentiatedProblem diff(problem, options);
  const int n = problem.size();
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
  nlopt_set_min_objective(opt, &DifferentiatedProblem::Objective, &diff);
  std::vector<double> eq_tol(problem.equality_count(), options.equality_tolerance);
  std::vector<double> ineq_tol(problem.inequality_count(), 0.0);
  nlopt_add_equality_mconstraint(opt, problem.equality_count(), &DifferentiatedProblem::Equalities,
                                 &diff, eq_tol.data());
  nlopt_add_inequality_mconstraint(opt, problem.inequality_count(),
                                   &DifferentiatedProblem::Inequalities, &diff, ineq_tol.data());
  nlopt_set_ftol_rel(opt, options.ftol_rel);
  nlopt_set_xtol_rel(opt, options.xtol_rel);
  nlopt_set_maxeval(opt, options.max_evaluations);
  NloptRun run;
  run.x = start;
  double minf = 0;
  run.result = nlopt_optimize(opt, run.x.data(), &minf);
  nlopt_destroy(opt);
  run.evaluations = diff.evaluations();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  run.cpu_seconds = ThreadCpuSeconds() - cpu_begin;
  return run;
}

bool Converged(nlopt_result r) {
  // SLSQP with finite-difference gradients often ends "roundoff limited" at
  // the optimum; such a point still has to pass the independent margin check.
  return r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED ||
         r == NLOPT_ROUNDOFF_LIMITED;
}

// What one step adds to the objective.
double StepObjective(const StepResult& step, const OptimizerOptions& options) {
  return step.cost + options.torso_pitch_weight * step.torso_pitch_integral;
}

// ---------------------------------------------------------------------------
// The periodic problem.

class PeriodicProblem : public Problem {
 public:
  PeriodicProblem(const GaitOptimizer& owner, double speed, double terrain_height)
      : owner_(owner),
        simulator_(owner.model(), owner.options().rk4_steps),
        speed_(speed),
        h_(terrain_height) {}

  int size() const override { return GaitOptimizer::kPeriodicDecisionSize; }
  int equality_count() const override { return 4; }
  int inequality_count() const override { return InequalityCount(simulator_.rk4_steps() + 1); }

  bool Evaluate(const Eigen::VectorXd& x, Values& v) override {
    const double period = owner_.options().step_duration;
    const StepState start = owner_.PeriodicInitialState(x);
    gait_ =
        simulator_.ActuatedGait(start.q, start.dq, GaitOptimizer::FreeFromDecision(x, 2), period);
    simulator_.Simulate(start.q, start.dq, gait_, step_);
    if (!step_.finite) return false;
    v.f = StepObjective(step_, owner_.options());
    const StepSample& end = step_.samples.back();
    v.eq[0] = end.q[kTheta] - x[0];
    v.eq[1] = end.dq[kTheta] - x[1];
    v.eq[2] = (end.swing_foot.x() - speed_ * period) / kLengthScale;
    v.eq[3] = (end.swing_foot.y() - h_) / kLengthScale;
    AppendInequalities(step_.samples, step_.impact, period, h_, owner_.options().limits,
                       owner_.options().backoff, v.ineq);
    return true;
  }

  const StepResult& step() const { return step_; }
  const BezierGait& gait() const { return gait_; }
  HzdStepSimulator& simulator() { return simulator_; }

 private:
  const GaitOptimizer& owner_;
  HzdStepSimulator simulator_;
  double speed_, h_;
  BezierGait gait_;
  StepResult step_;
};

// ---------------------------------------------------------------------------
// The multi-step problem.

class MultiStepProblem : public Problem {
 public:
  MultiStepProblem(const GaitOptimizer& owner, const StepState& initial, const StepState& target,
                   int steps, double terrain_height)
      : owner_(owner),
        simulator_(owner.model(), owner.options().rk4_steps),
        initial_(initial),
        target_(target),
        steps_(steps),
        h_(terrain_height),
        results_(steps),
        gaits_(steps) {}

  // Multiple shooting: each step has its own 18 variables, laid out as a
  // periodic decision vector (pre-impact theta, theta_dot, free
  // coefficients); a step starts in the impact of the previous step's
  // pre-impact variables, so no integration spans more than one step.
  int size() const override { return GaitOptimizer::kPeriodicDecisionSize * steps_; }
  // The last touchdown height is implied by the target state (whose
  // pre-impact configuration lands at h): stating it again would make the
  // constraint Jacobian rank-deficient, which SLSQP does not survive.
  int equality_count() const override { return 10 + 3 * steps_ - 1; }
  int inequality_count() const override {
    int count = 0;
    for (int s = 0; s < steps_; ++s) {
      count += InequalityCount(simulator_.rk4_steps() / Stride() + 1, Selection(s));
    }
    return count;
  }
  int Stride() const { return owner_.options().multi_step_constraint_stride; }
  // Every step's first configuration is given (step 0) or the previous
  // step's last one; the last step's pre-impact state and impact are fixed by
  // the target state, which a verified periodic gait reaches within its
  // bounds. See InequalitySelection.
  InequalitySelection Selection(int step) const {
    InequalitySelection selection;
    selection.first_configuration = false;
    if (step + 1 == steps_) {
      selection.last_configuration = false;
      selection.impact = false;
    }
    return selection;
  }

  bool Evaluate(const Eigen::VectorXd& x, Values& v) override {
    const double period = owner_.options().step_duration;
    constexpr int kStride = GaitOptimizer::kPeriodicDecisionSize;
    StepState state = initial_;
    v.f = 0;
    for (int s = 0; s < steps_; ++s) {
      const Eigen::VectorXd y = x.segment(kStride * s, kStride);
      gaits_[s] =
          simulator_.ActuatedGait(state.q, state.dq, GaitOptimizer::FreeFromDecision(y, 2), period);
      simulator_.Simulate(state.q, state.dq, gaits_[s], results_[s]);
      if (!results_[s].finite) return false;
      v.f += StepObjective(results_[s], owner_.options());
      const StepSample& end = results_[s].samples.back();
      v.eq[10 + 3 * s] = end.q[kTheta] - y[0];
      v.eq[11 + 3 * s] = end.dq[kTheta] - y[1];
      if (s + 1 < steps_) v.eq[12 + 3 * s] = (end.swing_foot.y() - h_) / kLengthScale;
      strided_.clear();
      for (std::size_t k = 0; k < results_[s].samples.size(); k += Stride()) {
        strided_.push_back(results_[s].samples[k]);
      }
      AppendInequalities(strided_, results_[s].impact, period, h_, owner_.options().limits,
                         owner_.options().backoff, v.ineq, Selection(s));
      state = owner_.PeriodicInitialState(y);
    }
    for (int i = 0; i < 5; ++i) {
      v.eq[i] = state.q[i] - target_.q[i];
      v.eq[5 + i] = state.dq[i] - target_.dq[i];
    }
    return true;
  }

  const std::vector<StepResult>& results() const { return results_; }
  const std::vector<BezierGait>& gaits() const { return gaits_; }
  HzdStepSimulator& simulator() { return simulator_; }

 private:
  const GaitOptimizer& owner_;
  HzdStepSimulator simulator_;
  StepState initial_, target_;
  int steps_;
  double h_;
  std::vector<StepResult> results_;
  std::vector<BezierGait> gaits_;
  std::vector<StepSample> strided_;
};

// Fills a record's gait, state, features, cost and margins from one step.
GaitRecord RecordFromStep(const StepResult& step, BezierGait gait, const StepTargets& targets,
                          const GaitLimits& limits, double previous_step_speed,
                          double commanded_speed) {
  GaitRecord r;
  r.theta_fit_error = FitTheta(step.samples, gait.step_duration, gait);
  r.alpha = gait.alpha;
  r.step_duration = gait.step_duration;
  r.q0 = step.samples.front().q;
  r.qdot0 = step.samples.front().dq;
  r.q_end = targets.q_target;
  r.qdot_end = targets.dq_target;
  r.features.stance_leg_angle = r.q0[kTheta] + r.q0[kStanceLegAngle];
  r.features.stance_leg_rate = r.qdot0[kTheta] + r.qdot0[kStanceLegAngle];
  r.features.previous_step_speed = previous_step_speed;
  r.features.commanded_speed = commanded_speed;
  r.features.terrain_height = targets.terrain_height;
  r.cost = step.cost;
  r.margins = EvaluateMargins(step.samples, step.impact, gait.step_duration, targets, limits);
  return r;
}

std::string MarginStatus(const std::vector<GaitRecord>& records) {
  for (const GaitRecord& r : records) {
    const WorstMargin w = Worst(r.margins);
    if (!(w.value >= 0)) {
      return "constraint_violated: " + std::string(kMarginNames[w.index]) + " margin " +
             std::to_string(w.value) + " at step " + std::to_string(r.step_index);
    }
  }
  return std::string(kStatusSolved);
}

// The run's bookkeeping in a solution, whatever its outcome.
void RecordRun(const NloptRun& run, GaitSolution& solution) {
  solution.decision = run.x;
  solution.solver_result = ResultName(run.result);
  solution.solve_time = run.seconds;
  solution.solve_cpu_time = run.cpu_seconds;
  solution.evaluations = run.evaluations;
}

// The final point could not be simulated.
GaitSolution BlownUpSolution(const NloptRun& run) {
  GaitSolution solution;
  RecordRun(run, solution);
  solution.status = "not_converged: simulation blew up";
  return solution;
}

void FinishSolution(const NloptRun& run, GaitSolution& solution) {
  RecordRun(run, solution);
  const std::string margins = MarginStatus(solution.records);
  if (!Converged(run.result)) {
    solution.status = "not_converged: " + solution.solver_result;
    if (margins != kStatusSolved) solution.status += "; " + margins;
  } else {
    solution.status = margins;
  }
  solution.valid = solution.status == kStatusSolved;
  for (GaitRecord& r : solution.records) {
    r.status = solution.status;
    r.solver_result = solution.solver_result;
    r.solve_time = solution.solve_time;
    r.solve_cpu_time = solution.solve_cpu_time;
    r.evaluations = solution.evaluations;
  }
}

}  // namespace

GaitOptimizer::GaitOptimizer(const plants::PlanarRigidModel& model, const OptimizerOptions& options)
    : model_(model), options_(options) {
  if (!(options.step_duration > 0)) {
    throw std::invalid_argument("GaitOptimizer: step_duration must be positive");
  }
  HzdStepSimulator check(model, options.rk4_steps);  // validates rk4_steps and B
  const int stride = options.multi_step_constraint_stride;
  if (stride < 1 || (options.rk4_steps / 4) % stride != 0) {
    throw std::invalid_argument("GaitOptimizer: multi_step_constraint_stride must divide " +
                                std::to_string(options.rk4_steps / 4) + ", found " +
                                std::to_string(stride));
  }
}

FreeCoefficients GaitOptimizer::FreeFromDecision(const Eigen::VectorXd& decision, int offset) {
  FreeCoefficients free;
  for (int a = 0; a < 4; ++a) {
    for (int k = 0; k < 4; ++k) free(a, k) = decision[offset + 4 * a + k];
  }
  return free;
}

void GaitOptimizer::FreeToDecision(const FreeCoefficients& free, int offset,
                                   Eigen::VectorXd& decision) {
  for (int a = 0; a < 4; ++a) {
    for (int k = 0; k < 4; ++k) decision[offset + 4 * a + k] = free(a, k);
  }
}

StepState GaitOptimizer::PeriodicInitialState(const Eigen::VectorXd& x) const {
  const FreeCoefficients free = FreeFromDecision(x, 2);
  plants::PlanarVector q_minus, dq_minus;
  q_minus[kTheta] = x[0];
  dq_minus[kTheta] = x[1];
  for (int a = 0; a < 4; ++a) {
    q_minus[a + 1] = free(a, 3);
    dq_minus[a + 1] = kBezierDegree * (free(a, 3) - free(a, 2)) / options_.step_duration;
  }
  const plants::ImpactResult impact = model_.Impact(q_minus, dq_minus);
  return StepState{impact.q, impact.dq};
}

Eigen::VectorXd GaitOptimizer::PeriodicDecisionFromRecord(const GaitRecord& record) {
  BezierGait gait;
  gait.alpha = record.alpha;
  gait.step_duration = record.step_duration;
  Eigen::VectorXd x(kPeriodicDecisionSize);
  // Impact and relabelling leave the torso pitch unchanged.
  x[0] = record.q0[kTheta];
  const BezierCoefficients theta = gait.coefficients(kTheta);
  x[1] = kBezierDegree * (theta[5] - theta[4]) / record.step_duration;
  FreeCoefficients free;
  for (int a = 0; a < 4; ++a) {
    const BezierCoefficients c = gait.coefficients(a + 1);
    for (int k = 0; k < 4; ++k) free(a, k) = c[k + 2];
  }
  FreeToDecision(free, 2, x);
  return x;
}

Eigen::VectorXd GaitOptimizer::NominalPeriodicGuess(double speed, double terrain_height) const {
  const double period = options_.step_duration;
  const double length = speed * period;
  const double h = terrain_height;
  // Pre-impact configuration by Newton's method on the model's kinematics:
  // hip halfway along the step, legs bent; unknowns (qLA_st, qLA_sw, qKA_st,
  // qKA_sw), equations hip (x, z) and swing foot (x, z).
  const Eigen::Vector2d hip_target(0.5 * length, 0.82 + 0.5 * h);
  const Eigen::Vector2d foot_target(length, h);
  plants::PlanarVector q;
  q << 0.0, 0.0, 0.0, 1.0, 1.0;
  auto residual = [&](const plants::PlanarVector& qq) {
    Eigen::Vector4d r;
    r.head<2>() = model_.HipPosition(qq) - hip_target;
    r.tail<2>() = model_.SwingFootPosition(qq) - foot_target;
    return r;
  };
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector4d r = residual(q);
    if (r.norm() < 1e-12) break;
    Eigen::Matrix4d j;
    for (int c = 0; c < 4; ++c) {
      plants::PlanarVector qp = q;
      qp[c + 1] += 1e-7;
      j.col(c) = (residual(qp) - r) / 1e-7;
    }
    q.tail<4>() -= j.fullPivLu().solve(r);
  }
  // After touchdown the legs swap roles: the start of the step.
  const plants::PlanarVector q_start = plants::PlanarRigidModel::Relabel(q);
  FreeCoefficients free;
  for (int a = 0; a < 4; ++a) {
    const double c0 = q_start[a + 1], c5 = q[a + 1];
    for (int k = 2; k <= 5; ++k) free(a, k - 2) = c0 + (c5 - c0) * k / 5.0;
  }
  // Fold the swing knee in mid-step until the swing foot clears the terrain.
  const double needed = options_.limits.min_clearance + std::max(0.0, h) + 0.05;
  const double fold_limit = options_.limits.knee_max - 0.1;
  for (double fold = 0; fold < 2.0; fold += 0.05) {
    plants::PlanarVector mid;
    mid[kTheta] = 0;
    BezierCoefficients c;
    for (int a = 0; a < 4; ++a) {
      c[0] = q_start[a + 1];
      c[1] = q_start[a + 1];
      for (int k = 2; k <= 5; ++k) c[k] = free(a, k - 2);
      if (a == 3) {
        c[2] += fold;
        c[3] += fold;
      }
      mid[a + 1] = EvaluateBezier(c, 0.5).value;
    }
    if (model_.SwingFootPosition(mid).y() >= needed || mid[kSwingKneeAngle] > fold_limit) {
      free(3, 0) += fold;
      free(3, 1) += fold;
      break;
    }
  }
  Eigen::VectorXd x(kPeriodicDecisionSize);
  x[0] = 0.0;
  x[1] = 0.0;
  FreeToDecision(free, 2, x);
  return x;
}

GaitSolution GaitOptimizer::SolvePeriodic(double speed, double terrain_height,
                                          const Eigen::VectorXd* warm_start) const {
  if (!std::isfinite(speed) || !std::isfinite(terrain_height)) {
    throw std::invalid_argument("SolvePeriodic: speed and terrain height must be finite");
  }
  const Eigen::VectorXd start =
      warm_start ? *warm_start : NominalPeriodicGuess(speed, terrain_height);
  if (start.size() != kPeriodicDecisionSize) {
    throw std::invalid_argument("SolvePeriodic: warm start has " + std::to_string(start.size()) +
                                " entries, expected 18");
  }
  PeriodicProblem problem(*this, speed, terrain_height);
  const NloptRun run = RunSlsqp(problem, start, options_);
  // Re-evaluate at the final point (the last point NLopt evaluated need not
  // be the one it returns).
  Values v;
  v.eq.resize(problem.equality_count());
  GaitSolution solution;
  if (!problem.Evaluate(run.x, v)) return BlownUpSolution(run);
  StepTargets targets;
  targets.terrain_height = terrain_height;
  targets.speed = speed;
  targets.has_state = true;
  targets.q_target = problem.step().samples.front().q;
  targets.dq_target = problem.step().samples.front().dq;
  GaitRecord record =
      RecordFromStep(problem.step(), problem.gait(), targets, options_.limits, speed, speed);
  record.kind = GaitKind::kPeriodic;
  solution.records.push_back(record);
  solution.steps.push_back(problem.step());
  FinishSolution(run, solution);
  return solution;
}

GaitSolution GaitOptimizer::SolveMultiStep(const StepState& initial, const StepState& target,
                                           int steps, double terrain_height,
                                           const Eigen::VectorXd& warm_start) const {
  if (steps < 1) throw std::invalid_argument("SolveMultiStep: steps must be >= 1");
  if (warm_start.size() != kPeriodicDecisionSize * steps) {
    throw std::invalid_argument("SolveMultiStep: warm start has " +
                                std::to_string(warm_start.size()) + " entries, expected " +
                                std::to_string(kPeriodicDecisionSize * steps));
  }
  MultiStepProblem problem(*this, initial, target, steps, terrain_height);
  // SLSQP can stop "converged" at an infeasible point of this longer, more
  // sensitive shooting problem; restarting from there (a fresh quasi-Newton
  // Hessian) usually gets it to a feasible one.
  NloptRun run = RunSlsqp(problem, warm_start, options_);
  for (int restart = 0; restart < options_.multi_step_restarts; ++restart) {
    Values check;
    check.eq.resize(problem.equality_count());
    if (!problem.Evaluate(run.x, check)) break;
    double violation = 0;
    for (double e : check.eq) violation = std::max(violation, std::abs(e));
    for (double g : check.ineq) violation = std::max(violation, g);
    // Restart after an infeasible stop, "converged" or a line-search failure.
    if (violation < 1e-8 || run.result == NLOPT_MAXEVAL_REACHED) break;
    NloptRun again = RunSlsqp(problem, run.x, options_);
    again.seconds += run.seconds;
    again.cpu_seconds += run.cpu_seconds;
    again.evaluations += run.evaluations;
    run = again;
  }
  Values v;
  v.eq.resize(problem.equality_count());
  GaitSolution solution;
  if (!problem.Evaluate(run.x, v)) return BlownUpSolution(run);
  const double period = options_.step_duration;
  for (int s = 0; s < steps; ++s) {
    const StepResult& step = problem.results()[s];
    StepTargets targets;
    targets.terrain_height = terrain_height;
    targets.speed = std::numeric_limits<double>::quiet_NaN();
    // Each step must land in the next step's initial state: by construction
    // for the inner steps, and the target for the last.
    targets.has_state = true;
    if (s + 1 < steps) {
      targets.q_target = problem.results()[s + 1].samples.front().q;
      targets.dq_target = problem.results()[s + 1].samples.front().dq;
    } else {
      targets.q_target = target.q;
      targets.dq_target = target.dq;
    }
    const double previous = s == 0
                                ? std::numeric_limits<double>::quiet_NaN()
                                : problem.results()[s - 1].samples.back().swing_foot.x() / period;
    GaitRecord r = RecordFromStep(step, problem.gaits()[s], targets, options_.limits, previous,
                                  std::numeric_limits<double>::quiet_NaN());
    r.step_index = s;
    r.step_count = steps;
    solution.records.push_back(r);
    solution.steps.push_back(step);
  }
  FinishSolution(run, solution);
  return solution;
}

}  // namespace marlo::gait
