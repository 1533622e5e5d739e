#include "plants/model/parallelogram_loop.h"

#include <stdexcept>
#include <vector>

#include "plants/model/forward_kinematics.h"

namespace marlo::plants {
namespace {

// The `depth` hinge joints from `link` upward, child first; empty if the
// chain is not exactly that many revolute or continuous joints.
std::vector<const Joint*> HingeChain(const RobotDescription& robot, std::string link, int depth) {
  std::vector<const Joint*> chain;
  for (int i = 0; i < depth; ++i) {
    const auto index = robot.parent_joint_index(link);
    if (!index) return {};
    const Joint& j = robot.joints[*index];
    if (j.type != Joint::Type::kRevolute && j.type != Joint::Type::kContinuous) return {};
    chain.push_back(&j);
    link = j.parent;
  }
  return chain;
}

}  // namespace

ParallelogramLoop FindParallelogramLoop(const RobotDescription& robot, const LoopClosure& loop) {
  const std::string where =
      "robot '" + robot.name + "' (" + robot.source_file + "): loop '" + loop.name + "'";
  const std::vector<const Joint*> chain1 = HingeChain(robot, loop.link1, 2);
  const std::vector<const Joint*> chain2 = HingeChain(robot, loop.link2, 2);
  if (chain1.size() != 2 || chain2.size() != 2 || chain1[1]->parent != chain2[1]->parent)
    throw std::invalid_argument(where +
                                " is not a parallelogram of four hinges below one link "
                                "(LoopClosureModel::kParallelogramCouplers); use kPointInPlane");
  const Joint& c = *chain1[0];
  const Joint& a = *chain1[1];
  const Joint& d = *chain2[0];
  const Joint& b = *chain2[1];
  // Axis signs, compared in the root frame at the zero pose.
  const std::vector<Eigen::Isometry3d> zero = LinkPosesInRoot(robot, {});
  auto axis_in_root = [&](const Joint& j) -> Eigen::Vector3d {
    return zero[robot.link_index(j.parent)].linear() * j.origin.linear() * j.axis;
  };
  const Eigen::Vector3d ref = axis_in_root(a);
  ParallelogramLoop out{a.name, b.name, c.name, d.name};
  double* signs[4] = {&out.sign_a, &out.sign_b, &out.sign_c, &out.sign_d};
  const Joint* joints[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d ax = axis_in_root(*joints[i]);
    if (ax.cross(ref).norm() > 1e-9)
      throw std::invalid_argument(where + ": joint '" + joints[i]->name + "' is not parallel to '" +
                                  a.name + "', so the loop is not a planar parallelogram");
    *signs[i] = ax.dot(ref) > 0 ? 1.0 : -1.0;
  }
  // Check the claim numerically: with these relations the loop must close.
  const double trials[3][2] = {{0.3, -0.4}, {-0.7, 0.9}, {1.1, 0.2}};
  for (const auto& t : trials) {
    const double qa = t[0], qb = t[1];
    const JointAngles angles = {
        {a.name, qa}, {b.name, qb}, {c.name, out.AngleC(qa, qb)}, {d.name, out.AngleD(qa, qb)}};
    const Eigen::Vector3d gap = LoopClosureGap(robot, LinkPosesInRoot(robot, angles), loop);
    if (gap.norm() > 1e-9)
      throw std::invalid_argument(where + " does not close as a parallelogram (gap " +
                                  std::to_string(gap.norm()) +
                                  " m at a test pose); use LoopClosureModel::kPointInPlane");
  }
  return out;
}

}  // namespace marlo::plants
