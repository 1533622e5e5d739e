#pragma once
// Independent check of a gait record: re-simulates its step on the rigid
// hybrid model with an integration of its own, not the optimizer's.
//
// The optimizer shoots the 2-state zero dynamics with fixed-step RK4. The
// verifier instead integrates the full 10-state single-support dynamics,
// ddq = M^-1 (B u - bias) (the model's forward dynamics), under an ideal
// computed-torque tracker of the record's virtual constraints (exact
// feedback linearization plus a stiff PD on any drift), with adaptive
// Dormand-Prince 5(4) steps of at most 1 ms, and localizes the touchdown as
// the event "swing-foot height = h" after mid-step, by bisection to 1e-12 s.
// The impact map then gives the post-impact state, compared with the one the
// record says the step ends in (periodicity, < 1e-6), and every Table I
// constraint is re-evaluated on the dense trajectory against the exact limits.

#include <string>
#include <vector>

#include "gait/gait_constraints.h"
#include "gait/gait_record.h"
#include "gait/hzd_step.h"

namespace marlo::gait {

struct VerifierOptions {
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-12;
  double max_step = 1e-3;             // s; also the sampling density of the checks
  double tracking_stiffness = 400.0;  // 1/s^2
  double tracking_damping = 40.0;     // 1/s
  // The step must touch down by this multiple of T.
  double max_duration_factor = 1.5;
  GaitLimits limits;
};

struct GaitVerification {
  bool passed = false;
  ConstraintMargins margins{};
  double periodicity_residual = 0;  // |x+ - x_end|_inf
  double touchdown_time = 0;        // s
  bool touched_down = false;
  std::vector<StepSample> samples;  // the dense trajectory (last = pre-impact)
  plants::ImpactResult impact;
  std::string message;  // empty when passed, else the worst violation
};

GaitVerification VerifyGait(const plants::PlanarRigidModel& model, const GaitRecord& record,
                            const VerifierOptions& options = {});

}  // namespace marlo::gait
