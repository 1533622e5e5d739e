#pragma once
// Gait optimization with NLopt on the hybrid zero dynamics of the rigid
// planar model (docs/gait-design.md has the formulation in full).
//
// Periodic gait at speed v on terrain height h, decision variables (18):
//   x = (theta-, theta_dot-, c2..c5 of qLA_st, qLA_sw, qKA_st, qKA_sw)
// with x[2 + 4 a + (k - 2)] = coefficient k of actuated joint a (a = 0..3 in
// q's order after theta). The pre-impact state is (theta-, c5) with rates
// (theta_dot-, 5 (c5 - c4) / T); the impact map gives the post-impact state,
// which is the step's initial state and fixes c0, c1. Shooting the zero
// dynamics over [0, T] must return to theta-, theta_dot-: with the actuated
// coordinates periodic by construction, periodicity is 2 equalities, plus
// the landing point (v T, h): 4 equalities in all.
//
// Multi-step (transition) problems chain S steps from a given initial state,
// by multiple shooting: x = S periodic-style blocks of 18 (each step's
// pre-impact theta, theta_dot and free coefficients); step s + 1 starts in the
// impact of step s's pre-impact block; each step's integrated theta must meet
// its block (2 S equalities), every touchdown but the last is at height h
// (S - 1; the last is implied by the target), and the last impact must give
// the target state (10). Inequalities these fix (each step's first
// configuration, the last step's pre-impact configuration and impact) are
// left out: see InequalitySelection in gait_constraints.h.
//
// Cost: integral of the squared motor torques over each step (summed over
// steps). Inequalities: gait_constraints.h, sampled at every RK4 node with a
// back-off. Gradients: finite differences (forward by default).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gait/gait_constraints.h"
#include "gait/gait_record.h"
#include "gait/hzd_step.h"

namespace marlo::gait {

enum class FiniteDifference { kForward, kCentral };

struct OptimizerOptions {
  // Measured (docs/gait-design.md): 64 RK4 steps keep the verified
  // periodicity residual at 1.8e-7 at 1.2 m/s (48 steps: 6e-7, too close to
  // the 1e-6 bound); forward differences halve the cost of a gradient
  // against central ones for the same number of SLSQP iterations.
  int rk4_steps = 64;     // per step; a multiple of 4
  double backoff = 0.01;  // constraint tightening, see AppendInequalities
  int max_evaluations = 600;
  // Not looser: at 1e-7 SLSQP stops with the landing height 2e-7 m off,
  // which moves the verified touchdown by 4e-7 s and the periodicity
  // residual to 2e-5 (measured).
  double ftol_rel = 1e-10;
  double xtol_rel = 1e-9;
  double equality_tolerance = 1e-10;  // handed to NLopt
  FiniteDifference derivatives = FiniteDifference::kForward;
  // Relative step: h_i = step * max(1, |x_i|). eps^(1/3) for central,
  // eps^(1/2) for forward differences balance truncation and roundoff.
  double central_step = 6e-6;
  double forward_step = 1.5e-8;
  GaitLimits limits;
  // Objective = sum over steps of (cost + torso_pitch_weight * integral of
  // theta^2 dt), in (N m)^2 / rad^2. Without it the torque-optimal gaits lean
  // the torso onto its bound, one way for v >= 0 and the other for v < 0, so
  // the periodic family jumps at v = 0 (docs/gait-design.md). The records'
  // `cost` stays the torque integral alone.
  double torso_pitch_weight = 0;
  double step_duration = kStepDuration;
  // Multi-step problems: SLSQP restarts from an infeasible "converged" point.
  int multi_step_restarts = 6;
  // Multi-step problems sample the inequality constraints at every k-th RK4
  // node (a divisor of rk4_steps / 4, so T/4, T/2, 3T/4 stay sampled).
  int multi_step_constraint_stride = 4;
};

// The outcome of one optimization. For a periodic gait `records` has one
// entry, for an S-step problem S, in step order. A record's status is
// "solved" only if NLopt converged and the independent margin check passes.
struct GaitSolution {
  std::vector<GaitRecord> records;
  Eigen::VectorXd decision;  // final decision vector (for warm starts)
  std::vector<StepResult> steps;
  bool valid = false;
  std::string status;         // "solved" or the reason it is not
  std::string solver_result;  // NLopt's code
  double solve_time = 0;      // s, wall clock
  double solve_cpu_time = 0;  // s, CPU time of the calling thread
  int evaluations = 0;        // problem evaluations (each: all steps simulated once)
};

// A state just after an impact, at the start of a step.
struct StepState {
  Vector5d q = Vector5d::Zero();
  Vector5d dq = Vector5d::Zero();
};

class GaitOptimizer {
 public:
  static constexpr int kPeriodicDecisionSize = 18;

  GaitOptimizer(const plants::PlanarRigidModel& model, const OptimizerOptions& options = {});

  const OptimizerOptions& options() const { return options_; }
  const plants::PlanarRigidModel& model() const { return model_; }

  // A geometric starting point: legs by inverse kinematics on the model for
  // a step of length v T onto height h, torso upright, swing knee folded for
  // clearance.
  Eigen::VectorXd NominalPeriodicGuess(double speed, double terrain_height) const;
  // The decision vector of a solved periodic gait (theta_dot- from its theta
  // fit, so approximate: a warm start).
  static Eigen::VectorXd PeriodicDecisionFromRecord(const GaitRecord& record);

  // Solves the periodic gait; without a warm start, from NominalPeriodicGuess.
  GaitSolution SolvePeriodic(double speed, double terrain_height,
                             const Eigen::VectorXd* warm_start = nullptr) const;

  // Solves an S-step problem from `initial` to post-impact state `target`
  // (touchdowns at height h) from `warm_start` (18 S: one periodic decision
  // vector per step, e.g. the from and to gaits' blended).
  GaitSolution SolveMultiStep(const StepState& initial, const StepState& target, int steps,
                              double terrain_height, const Eigen::VectorXd& warm_start) const;

  // The initial (post-impact) state and free coefficients of a periodic
  // decision vector.
  StepState PeriodicInitialState(const Eigen::VectorXd& decision) const;
  static FreeCoefficients FreeFromDecision(const Eigen::VectorXd& decision, int offset);
  static void FreeToDecision(const FreeCoefficients& free, int offset, Eigen::VectorXd& decision);

 private:
  const plants::PlanarRigidModel& model_;
  OptimizerOptions options_;
};

}  // namespace marlo::gait
