#pragma once
// A <loop> that is a planar parallelogram, as exact linear relations between
// its four hinge angles. Engine-free: the Simbody builder enforces them as
// coupler constraints, the joint-space engine (plants/tree) eliminates the two
// dependent hinges with them.
//
// link1 hangs on hinge c from link a's child (hinge a), link2 on hinge d from
// link b's child (hinge b), a and b from one parent. Closed as a
// parallelogram, link1 stays parallel to b's link and link2 to a's:
//   q_c = s_c (s_b q_b - s_a q_a),   q_d = s_d (s_a q_a - s_b q_b),
// with s the sign of each hinge axis along a's (MARLO's legs: four-bar hinge
// = q_B - q_A, lower-leg hinge = q_A - q_B).

#include <string>

#include "plants/model/robot_description.h"

namespace marlo::plants {

struct ParallelogramLoop {
  std::string joint_a, joint_b;  // the independent hinges (on the common parent)
  std::string joint_c, joint_d;  // the dependent ones (link1's and link2's)
  double sign_a = 1, sign_b = 1, sign_c = 1, sign_d = 1;

  // The dependent angles (or rates) from the independent ones.
  double AngleC(double q_a, double q_b) const { return sign_c * (sign_b * q_b - sign_a * q_a); }
  double AngleD(double q_a, double q_b) const { return sign_d * (sign_a * q_a - sign_b * q_b); }
};

// Throws std::invalid_argument naming the robot and the loop when the loop is
// not four hinges below one link, the axes are not parallel, or the relations
// do not close it (checked numerically at test poses).
ParallelogramLoop FindParallelogramLoop(const RobotDescription& robot, const LoopClosure& loop);

}  // namespace marlo::plants
