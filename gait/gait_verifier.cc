#include "gait/gait_verifier.h"

#include "systems/analysis/dormand_prince45_integrator.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace marlo::gait {
namespace {

using State = Eigen::Matrix<double, 10, 1>;

class ClosedLoop {
 public:
  ClosedLoop(const plants::PlanarRigidModel& model, const BezierGait& gait,
             const VerifierOptions& options)
      : model_(model), gait_(gait), options_(options) {}

  // Computed torque: the actuated accelerations follow q^d'' plus PD on the
  // tracking error; theta's acceleration is whatever the dynamics give.
  plants::MotorVector Torque(double t, const State& x) const {
    const Vector5d q = x.head<5>(), dq = x.tail<5>();
    const JointSample d = Desired(t);
    const Eigen::Vector4d v = d.qddot.tail<4>() +
                              options_.tracking_damping * (d.qdot - dq).tail<4>() +
                              options_.tracking_stiffness * (d.q - q).tail<4>();
    const plants::SingleSupportDynamics dyn = model_.SingleSupport(q, dq);
    // [M_:0, -B] (theta_dd, u) = -(M_:a v + bias)
    Eigen::Matrix<double, 5, 5> a;
    a.col(0) = dyn.mass.col(0);
    a.rightCols<4>() = -model_.InputMatrix();
    const Vector5d rhs = -(dyn.mass.rightCols<4>() * v + dyn.bias);
    const Vector5d solution = a.partialPivLu().solve(rhs);
    return solution.tail<4>();
  }

  // q^d(t). Past T the polynomial is continued rather than held: the
  // touchdown is located to within nanoseconds of T, and a hold would put a
  // velocity step (and a spurious PD torque spike) into the last sample.
  JointSample Desired(double t) const {
    if (t <= gait_.step_duration) return gait_.Evaluate(t);
    JointSample d;
    const double s = t / gait_.step_duration;
    const double inv = 1.0 / gait_.step_duration;
    for (int i = 0; i < kJointCount; ++i) {
      const BezierPoint p = EvaluateBezier(gait_.coefficients(i), s);
      d.q[i] = p.value;
      d.qdot[i] = p.d_ds * inv;
      d.qddot[i] = p.d2_ds2 * inv * inv;
    }
    return d;
  }

  State Derivative(double t, const State& x) const {
    const plants::MotorVector u = Torque(t, x);
    State dx;
    dx.head<5>() = x.tail<5>();
    dx.tail<5>() = model_.Acceleration(x.head<5>(), x.tail<5>(), u);
    return dx;
  }

  // One Dormand-Prince step; returns the 5th-order solution and the error
  // estimate.
  State Step(double t, const State& x, double h, State* error) const {
    return systems::DormandPrinceStep(
        [this](double time, const State& state) { return Derivative(time, state); }, t, x, h,
        error);
  }

  StepSample Sample(double t, const State& x) const {
    StepSample s;
    s.t = t;
    s.q = x.head<5>();
    s.dq = x.tail<5>();
    s.u = Torque(t, x);
    const plants::SingleSupportSolution sol = model_.SolveSingleSupport(s.q, s.dq, s.u);
    s.ddq = sol.ddq;
    s.ground_force = sol.ground_force;
    s.swing_foot = model_.SwingFootPosition(s.q);
    return s;
  }

  double SwingHeight(const State& x) const { return model_.SwingFootPosition(x.head<5>()).y(); }

 private:
  const plants::PlanarRigidModel& model_;
  const BezierGait& gait_;
  const VerifierOptions& options_;
};

}  // namespace

GaitVerification VerifyGait(const plants::PlanarRigidModel& model, const GaitRecord& record,
                            const VerifierOptions& options) {
  BezierGait gait;
  gait.alpha = record.alpha;
  gait.step_duration = record.step_duration;
  const double period = record.step_duration;
  const double h = record.features.terrain_height;
  const ClosedLoop loop(model, gait, options);

  GaitVerification out;
  State x;
  x.head<5>() = record.q0;
  x.tail<5>() = record.qdot0;
  double t = 0;
  double step = std::min(options.max_step, 1e-4);
  out.samples.push_back(loop.Sample(t, x));
  const double t_end = options.max_duration_factor * period;
  bool passed_mid = false;
  while (t < t_end) {
    double h_try = std::min(step, options.max_step);
    // Land exactly on mid-step: the clearance is measured there.
    if (!passed_mid && t + h_try > 0.5 * period) h_try = 0.5 * period - t;
    State error;
    const State x_new = loop.Step(t, x, h_try, &error);
    double norm = 0;
    for (int i = 0; i < 10; ++i) {
      const double scale =
          options.absolute_tolerance +
          options.relative_tolerance * std::max(std::abs(x[i]), std::abs(x_new[i]));
      norm = std::max(norm, std::abs(error[i]) / scale);
    }
    if (!x_new.allFinite()) {
      out.message = "simulation blew up at t = " + std::to_string(t);
      return out;
    }
    if (norm > 1.0) {
      step = h_try * std::max(0.2, 0.9 * std::pow(norm, -0.2));
      continue;
    }
    const double t_new = t + h_try;
    // Touchdown: the swing foot comes down through height h after mid-step.
    if (passed_mid && loop.SwingHeight(x) > h && loop.SwingHeight(x_new) <= h) {
      double lo = 0, hi = h_try;
      for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (loop.SwingHeight(loop.Step(t, x, mid, nullptr)) > h) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const State x_touch = loop.Step(t, x, hi, nullptr);
      out.touchdown_time = t + hi;
      out.touched_down = true;
      out.samples.push_back(loop.Sample(out.touchdown_time, x_touch));
      break;
    }
    t = t_new;
    x = x_new;
    if (std::abs(t - 0.5 * period) < 1e-15) passed_mid = true;
    if (t > 0.5 * period) passed_mid = true;
    out.samples.push_back(loop.Sample(t, x));
    step = h_try * std::min(5.0, std::max(0.2, 0.9 * std::pow(std::max(norm, 1e-10), -0.2)));
  }
  if (!out.touched_down) {
    out.message = "no touchdown within " + std::to_string(t_end) + " s";
    out.margins.fill(-1);
    return out;
  }
  const StepSample& last = out.samples.back();
  out.impact = model.Impact(last.q, last.dq);
  StepTargets targets;
  targets.terrain_height = h;
  targets.speed = record.kind == GaitKind::kPeriodic ? record.features.commanded_speed
                                                     : std::numeric_limits<double>::quiet_NaN();
  targets.has_state = true;
  targets.q_target = record.q_end;
  targets.dq_target = record.qdot_end;
  out.margins = EvaluateMargins(out.samples, out.impact, period, targets, options.limits);
  out.periodicity_residual = std::max((out.impact.q - record.q_end).cwiseAbs().maxCoeff(),
                                      (out.impact.dq - record.qdot_end).cwiseAbs().maxCoeff());
  const WorstMargin worst = Worst(out.margins);
  out.passed = worst.value >= 0;
  if (!out.passed) {
    std::ostringstream m;
    m << kMarginNames[worst.index] << " margin " << worst.value;
    out.message = m.str();
  }
  return out;
}

}  // namespace marlo::gait
