#pragma once
// A perturbation of a step's initial (post-impact) state, in the paper's
// coordinates (gait/bezier.h): the starts of the perturbed transition gaits
// (Section VII-B) and of a simulation that recovers from one. Angles in rad,
// rates in rad/s; the stance foot stays where it is (theta turns the robot
// about it, the leg angles are relative to the torso).

#include "gait/bezier.h"

namespace marlo::gait {

struct StatePerturbation {
  double d_theta = 0;            // torso pitch, rad (the robot turns about the stance foot)
  double d_theta_rate = 0;       // rad/s
  double d_stance_leg_rate = 0;  // rad/s, on qLA_stance
  double d_swing_leg_rate = 0;   // rad/s, on qLA_swing
  bool is_zero() const {
    return d_theta == 0 && d_theta_rate == 0 && d_stance_leg_rate == 0 && d_swing_leg_rate == 0;
  }
  // Adds the perturbation to a state (q, dq).
  void ApplyTo(Vector5d& q, Vector5d& dq) const {
    q[kTheta] += d_theta;
    dq[kTheta] += d_theta_rate;
    dq[kStanceLegAngle] += d_stance_leg_rate;
    dq[kSwingLegAngle] += d_swing_leg_rate;
  }
};

}  // namespace marlo::gait
