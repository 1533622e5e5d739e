#pragma once
// The paper's Table I constraints plus the gait's own (speed, step height,
// knee range, periodicity), evaluated on samples of a simulated step. The
// optimizer and the independent verifier evaluate the same definitions, the
// optimizer on its RK4 nodes with a small back-off, the verifier densely on its
// own trajectory against the exact limits.
//
// Terrain (docs/gait-design.md): the stance foot stands on a tread at height 0;
// the swing foot leaves a tread at -h and lands on one at +h (a staircase, or
// a constant slope, for periodic gaits: periodicity is in the relabelled joint
// state). The tread edges are taken where the swing foot is at t = T/4 and
// t = 3T/4, so the terrain under the swing foot is -h on [0, T/4), 0 on
// [T/4, 3T/4) and +h on [3T/4, T]; that is defined for stepping in place too.
// Mid-step clearance is measured from max(0, h), the higher of the two treads
// the swing foot may be over at t = T/2 wherever the edge between the feet is.

#include <vector>

#include "gait/gait_record.h"
#include "gait/hzd_step.h"

namespace marlo::gait {

struct GaitLimits {
  double motor_torque = 5.0;          // N m, motor side (Table I)
  double friction_coefficient = 0.6;  // |F_t| <= mu F_n (Table I)
  double min_normal_force = 300.0;    // N (Table I)
  double max_impact_impulse = 15.0;   // N s (Table I)
  double min_clearance = 0.18;        // m, at t = T/2 (Table I)
  // Knee range: 30 deg either side of the singular straight (0) and folded
  // (180 deg) linkage, inside ATRIAS's 25.5 .. 160 deg mechanical limits and
  // wider than the lab's 55 .. 90 deg, which cannot give 0.18 m of clearance.
  double knee_min = 30.0 * 3.14159265358979323846 / 180.0;
  double knee_max = 150.0 * 3.14159265358979323846 / 180.0;
  // Torso pitch bound: without it the torque-optimal gaits lean the torso by
  // up to 110 deg (measured), which is no way for MARLO to walk.
  double torso_pitch_max = 0.2;      // rad, about 11.5 deg
  double equality_tolerance = 1e-6;  // speed, step height, periodicity
};

// What the step should achieve.
struct StepTargets {
  double terrain_height = 0;  // h, m
  // Average speed = swing-foot x at touchdown / T; NaN = unconstrained.
  double speed = 0;
  // Post-impact state the step must reach (the gait's own initial state for a
  // periodic gait, the next gait's for a transition); unchecked if !has_state.
  bool has_state = false;
  Vector5d q_target = Vector5d::Zero();
  Vector5d dq_target = Vector5d::Zero();
};

// Terrain height under the swing foot at time t of a step of duration T (at
// an edge time, the higher of the two treads).
double TerrainUnderSwingFoot(double t, double step_duration, double terrain_height);

// Margins (>= 0 satisfied) of one step from its samples (t from 0 to T; the
// last sample is the pre-impact state) and impact.
ConstraintMargins EvaluateMargins(const std::vector<StepSample>& samples,
                                  const plants::ImpactResult& impact, double step_duration,
                                  const StepTargets& targets, const GaitLimits& limits);

// Which of a step's inequalities to state. A multi-step problem leaves out
// those that are functions of a state other constraints already fix: the
// first sample's configuration (the given initial state, or the previous
// step's last sample relabelled) and, on the last step, the pre-impact
// configuration and the impact (fixed by the target state). Stated twice or
// fixed by equalities, such a constraint is active at every solution that
// ends in a periodic gait (the periodic gaits sit on these bounds), with a
// gradient in the span of the others: the active-set Jacobian is then rank
// deficient, and SLSQP does not converge on it.
struct InequalitySelection {
  bool first_configuration = true;  // knee and torso bounds at the first sample
  bool last_configuration = true;   // knee and torso bounds at the last sample
  bool impact = true;               // impulse, impact friction cone, lift-off
};

// The sample-wise inequality constraints g <= 0 that the optimizer hands to
// NLopt, scaled to O(1), with the limits tightened by `backoff` (a fraction,
// e.g. 0.01) so that a dense re-check against the exact limits still passes
// between samples. Appends to g.
void AppendInequalities(const std::vector<StepSample>& samples, const plants::ImpactResult& impact,
                        double step_duration, double terrain_height, const GaitLimits& limits,
                        double backoff, std::vector<double>& g,
                        const InequalitySelection& selection = {});

// The number AppendInequalities appends for `sample_count` samples.
int InequalityCount(int sample_count, const InequalitySelection& selection = {});

}  // namespace marlo::gait
