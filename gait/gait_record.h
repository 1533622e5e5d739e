#pragma once
// One optimized step of walking, as a gait library stores it: the features a
// policy sees at the step's start, the virtual constraints alpha it should
// produce, and what the optimizer and the independent check found.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "gait/bezier.h"

namespace marlo::gait {

// The status of a valid gait; anything else says why it is not.
inline constexpr std::string_view kStatusSolved = "solved";

enum class GaitKind { kPeriodic, kTransition, kPerturbed };
std::string_view ToString(GaitKind kind);
// Throws std::invalid_argument naming the text and the accepted values.
GaitKind GaitKindFromString(std::string_view text);

// The policy's inputs at the start of a step (paper Sections IV-VI).
struct GaitFeatures {
  // Absolute stance-leg angle from the vertical, theta + qLA_stance, rad, and
  // its rate, rad/s, just after the impact that starts the step.
  double stance_leg_angle = 0;
  double stance_leg_rate = 0;
  // Average forward speed of the previous step (step length / T), m/s; for a
  // periodic gait the gait's own speed.
  double previous_step_speed = 0;
  double commanded_speed = 0;  // m/s
  double terrain_height = 0;   // next footfall above the stance foot, m
};
inline constexpr std::array<const char*, 5> kFeatureNames = {"stance_leg_angle", "stance_leg_rate",
                                                             "previous_step_speed",
                                                             "commanded_speed", "terrain_height"};

// Constraint margins, in each constraint's own unit; >= 0 means satisfied
// (by that much), < 0 means violated. Equalities are stored as
// tolerance - |residual|, so they too are satisfied when >= 0. How each is
// evaluated: docs/gait-design.md.
enum MarginIndex : int {
  kMarginTorque = 0,        // N m: 5 - max |u_motor| over the step
  kMarginFriction,          // 1: 0.6 - max |F_t| / F_n over the step
  kMarginNormalForce,       // N: min F_n - 300
  kMarginImpactImpulse,     // N s: 15 - |impulse| at touchdown
  kMarginClearance,         // m: mid-step swing-foot height above terrain - 0.18
  kMarginKnee,              // rad: distance of both knees to the knee bounds
  kMarginTorsoPitch,        // rad: 0.2 - max |theta| over the step
  kMarginSwingFootTerrain,  // m: min swing-foot height above terrain inside the step
  kMarginImpactFriction,    // 1: 0.6 - |I_t| / I_n of the touchdown impulse
  kMarginLiftOff,           // m/s: vertical velocity of the trailing foot after impact
  kMarginSpeed,             // m/s: 1e-6 - |step length / T - v|
  kMarginStepHeight,        // m: 1e-6 - |swing-foot height at T - h|
  kMarginPeriodicity,       // 1: 1e-6 - |x+ - x_target|_inf (rad, rad/s)
  kMarginCount,
};
inline constexpr std::array<const char*, kMarginCount> kMarginNames = {
    "torque", "friction",    "normal_force",       "impact_impulse",  "clearance",
    "knee",   "torso_pitch", "swing_foot_terrain", "impact_friction", "lift_off",
    "speed",  "step_height", "periodicity"};
using ConstraintMargins = std::array<double, kMarginCount>;

// The smallest margin and its index.
struct WorstMargin {
  double value = 0;
  int index = 0;
};
WorstMargin Worst(const ConstraintMargins& margins);

struct GaitRecord {
  // Stable id from the spec point, e.g. "periodic/v+0.200/h-0.050" or
  // "transition/v-0.200>v+0.400/p02/s1"; merge and resume key on it.
  std::string id;
  // Position in the build spec's task list; a library is sorted by
  // (task_index, step_index) whatever the sharding was.
  int task_index = 0;
  GaitKind kind = GaitKind::kPeriodic;
  int step_index = 0;  // 0-based step within a multi-step optimization
  int step_count = 1;  // steps in that optimization (1 for periodic gaits)
  // Periodic grids: indices into the spec's speed and height lists; -1 if n/a.
  int speed_index = -1;
  int height_index = -1;
  // Transitions: the periodic gaits' speed indices (from, to) and the
  // perturbation index (-1 = the unperturbed periodic start).
  int transition_from = -1;
  int transition_to = -1;
  int perturbation_index = -1;

  GaitFeatures features;
  Alpha alpha = Alpha::Zero();
  double step_duration = kStepDuration;
  // The exact state just after the impact that starts the step (the theta
  // Bezier is a fit; a simulation starts from these).
  Vector5d q0 = Vector5d::Zero();
  Vector5d qdot0 = Vector5d::Zero();
  // The post-impact state the step must end in (relabelled): q0, qdot0
  // themselves for a periodic gait, the next step's start for a transition.
  Vector5d q_end = Vector5d::Zero();
  Vector5d qdot_end = Vector5d::Zero();
  // Max |theta(t) - theta Bezier fit| over the step, rad.
  double theta_fit_error = 0;

  double cost = 0;  // integral of the squared motor torques over the step, N^2 m^2 s
  ConstraintMargins margins{};
  // "solved" for a valid gait; otherwise why not ("not_converged",
  // "constraint_violated: <name>", ...).
  std::string status;
  std::string solver_result;  // NLopt's result code as text
  double solve_time = 0;      // s, wall time of the optimizations that produced it
  // s, CPU time of the solving thread: the single-core cost, unaffected by
  // other processes sharing the machine.
  double solve_cpu_time = 0;
  // "cold" (from the geometric guess), "warm" (from the nearest solved gait),
  // "cold_after_warm" (the warm start failed, a cold one solved it) or
  // "warm_retry" (both failed; the 2nd or 3rd nearest solved gait worked).
  // solve_time and solve_cpu_time count every attempt.
  std::string start = "cold";
  int evaluations = 0;  // objective evaluations
};

}  // namespace marlo::gait
