#include <cmath>
#include <set>
#include <stdexcept>

#include "plants/simbody/internal/simbody_model.h"

#include "plants/model/body_grouping.h"
#include "plants/model/parallelogram_loop.h"
#include "plants/simbody/internal/linear_mobility_constraint.h"

namespace marlo::plants::simbody_internal {
namespace {

using SimTK::Inertia;
using SimTK::MassProperties;
using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;

std::string Where(const RobotDescription& robot) {
  return "robot '" + robot.name + "' (" + robot.source_file + ")";
}

SimTK::Mat33 ToMat33(const Eigen::Matrix3d& m) {
  SimTK::Mat33 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

MassProperties ToMassProperties(const BodyMassProperties& mp) {
  if (mp.mass <= 0) return MassProperties(0, Vec3(0), Inertia(0));
  const SimTK::Mat33 sym = ToMat33((mp.inertia + mp.inertia.transpose()) / 2);
  return MassProperties(mp.mass, ToVec3(mp.center_of_mass()), Inertia(SimTK::SymMat33(sym)));
}

// A rotor of axial inertia J as a disk (transverse J/2), in its own frame
// whose z is the spin axis.
SimTK::Mat33 RotorInertiaAboutZ(double J) {
  return ToMat33(RotorInertia(J, Eigen::Vector3d::UnitZ()));
}

// A parallelogram loop (plants/model/parallelogram_loop.h) as two linear
// equations on its four hinge angles:
// s_c q_c + s_a q_a - s_b q_b = 0 and s_d q_d + s_b q_b - s_a q_a = 0.
void AddParallelogramEquations(const RobotDescription& robot, const LoopClosure& loop,
                               const SimbodyModel& model,
                               std::vector<SimTK::MobilizedBodyIndex>* mobilizers,
                               std::vector<LinearMobilityEquation>* equations) {
  const ParallelogramLoop p = FindParallelogramLoop(robot, loop);
  const int base = static_cast<int>(mobilizers->size());
  for (const std::string* name : {&p.joint_a, &p.joint_b, &p.joint_c, &p.joint_d}) {
    const auto it = model.joints.find(*name);
    if (it == model.joints.end() || it->second.locked)
      throw std::invalid_argument(Where(robot) + ": loop '" + loop.name + "': joint '" + *name +
                                  "' is locked");
    mobilizers->push_back(it->second.body);
  }
  // Indices base + 0..3 are a, b, c, d.
  equations->push_back({{base + 2, base + 0, base + 1}, {p.sign_c, p.sign_a, -p.sign_b}});
  equations->push_back({{base + 3, base + 1, base + 0}, {p.sign_d, p.sign_b, -p.sign_a}});
}

}  // namespace

SimTK::Transform ToTransform(const Eigen::Isometry3d& pose) {
  SimTK::Mat33 R = ToMat33(pose.rotation());
  return Transform(Rotation(R), ToVec3(pose.translation()));
}

Eigen::Isometry3d ToIsometry(const SimTK::Transform& X) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = X.R().asMat33()(r, c);
  pose.translation() = ToEigen(X.p());
  return pose;
}

std::unique_ptr<SimbodyModel> BuildSimbodyModel(const RobotDescription& robot,
                                                const MultibodyOptions& options) {
  options.Validate();
  if (robot.links.empty()) throw std::invalid_argument(Where(robot) + " has no links");
  // Bodies, their mass properties and the rotors: the same for both engines.
  const BodyGrouping grouping = GroupBodies(robot, options);
  const std::set<std::string>& locked = grouping.locked;

  auto model = std::make_unique<SimbodyModel>();
  model->applied = SimTK::Force::DiscreteForces(model->forces, model->matter);
  model->total_mass = robot.total_mass();

  SimTK::SimbodyMatterSubsystem& matter = model->matter;
  std::map<std::string, SimTK::MobilizedBodyIndex> body_of_owner;

  // The root.
  {
    const MassProperties mp = ToMassProperties(grouping.mass_of.at(robot.root_link));
    switch (options.root) {
      case RootMobility::kWelded:
        // A welded root is part of the ground: it cannot move, so its mass
        // plays no role in the dynamics.
        body_of_owner[robot.root_link] = SimTK::GroundIndex;
        break;
      case RootMobility::kFloating: {
        if (mp.getMass() <= 0)
          throw std::invalid_argument(Where(robot) + ": a floating root link '" + robot.root_link +
                                      "' needs a mass > 0");
        MobilizedBody::Free root(matter.Ground(), Transform(), SimTK::Body::Rigid(mp), Transform());
        body_of_owner[robot.root_link] = root.getMobilizedBodyIndex();
        model->joints["root"] = {root.getMobilizedBodyIndex(), false};
        break;
      }
      case RootMobility::kSagittalPlanar: {
        if (mp.getMass() <= 0)
          throw std::invalid_argument(Where(robot) + ": a planar root link '" + robot.root_link +
                                      "' needs a mass > 0");
        // Simbody's Planar mobilizer turns about its F frame's z and slides in
        // its x-y plane: tilt F so that z is world +y (pitch) and x-y is the
        // world x-z plane. The same rotation on the body side makes the root
        // frame coincide with the world at q = 0.
        // Exact entries (not a rotation by -pi/2, whose cosine is 6e-17):
        // the lateral position and roll/yaw must stay exactly zero.
        const Rotation R_sagittal(SimTK::Mat33(1, 0, 0,  //
                                               0, 0, 1,  //
                                               0, -1, 0),
                                  true);
        MobilizedBody::Planar root(matter.Ground(), Transform(R_sagittal), SimTK::Body::Rigid(mp),
                                   Transform(R_sagittal));
        body_of_owner[robot.root_link] = root.getMobilizedBodyIndex();
        model->joints["root"] = {root.getMobilizedBodyIndex(), false};
        break;
      }
    }
    model->root = body_of_owner[robot.root_link];
  }

  // Pass 2: one mobilizer per mobile joint.
  std::map<std::string, Transform> joint_frame_in_parent_body;  // X_PJ with z/x along the axis
  for (const Joint& joint : robot.joints) {
    const BodyGrouping::Group& parent_group = grouping.group_of.at(joint.parent);
    const SimTK::MobilizedBodyIndex parent_body = body_of_owner.at(parent_group.owner);
    if (joint.type == Joint::Type::kFixed) continue;
    if (locked.count(joint.name)) {
      model->joints[joint.name] = {parent_body, true};
      continue;
    }
    const MassProperties mp = ToMassProperties(grouping.mass_of.at(joint.child));
    const Transform X_PJ = ToTransform(parent_group.X_BL * joint.origin);
    const UnitVec3 axis(ToVec3(joint.axis));
    MobilizedBody& parent = matter.updMobilizedBody(parent_body);
    const SimTK::Body::Rigid body(mp);
    SimTK::MobilizedBodyIndex index;
    switch (joint.type) {
      case Joint::Type::kRevolute:
      case Joint::Type::kContinuous: {
        // Pin turns about its frames' z: align z with the URDF axis on both
        // sides, so the child frame is the joint frame at zero angle.
        const Rotation R_axis(axis, SimTK::ZAxis);
        MobilizedBody::Pin pin(parent, X_PJ * Transform(R_axis), body, Transform(R_axis));
        index = pin.getMobilizedBodyIndex();
        joint_frame_in_parent_body[joint.name] = X_PJ * Transform(R_axis);
        break;
      }
      case Joint::Type::kPrismatic: {
        const Rotation R_axis(axis, SimTK::XAxis);  // Slider moves along x
        MobilizedBody::Slider slider(parent, X_PJ * Transform(R_axis), body, Transform(R_axis));
        index = slider.getMobilizedBodyIndex();
        break;
      }
      case Joint::Type::kFloating: {
        MobilizedBody::Free free(parent, X_PJ, body, Transform());
        index = free.getMobilizedBodyIndex();
        break;
      }
      case Joint::Type::kPlanar: {
        const Rotation R_axis(axis, SimTK::ZAxis);  // the URDF axis is the plane normal
        MobilizedBody::Planar planar(parent, X_PJ * Transform(R_axis), body, Transform(R_axis));
        index = planar.getMobilizedBodyIndex();
        break;
      }
      case Joint::Type::kFixed:
        break;
    }
    if (mp.getMass() <= 0)
      throw std::invalid_argument(Where(robot) + ": link '" + joint.child + "' moves on joint '" +
                                  joint.name +
                                  "' but has no mass (with its fixed children): a massless "
                                  "moving body makes the mass matrix singular");
    body_of_owner[joint.child] = index;
    model->joints[joint.name] = {index, false};
    model->mobile_joint_names.push_back(joint.name);

    const bool limited =
        (joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kPrismatic) &&
        joint.lower < joint.upper;
    if (options.joint_limits && limited) {
      SimTK::Force::MobilityLinearStop(model->forces, matter.updMobilizedBody(index),
                                       SimTK::MobilizerQIndex(0), options.joint_limit_stiffness,
                                       options.joint_limit_dissipation, joint.lower, joint.upper);
    }
    if (joint.damping > 0 &&
        (joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kContinuous ||
         joint.type == Joint::Type::kPrismatic)) {
      SimTK::Force::MobilityLinearDamper(model->forces, matter.updMobilizedBody(index),
                                         SimTK::MobilizerUIndex(0), joint.damping);
    }
  }

  for (const Link& link : robot.links) {
    const BodyGrouping::Group& g = grouping.group_of.at(link.name);
    model->links[link.name] = {body_of_owner.at(g.owner), ToTransform(g.X_BL)};
  }

  // Rotors.
  std::vector<SimTK::MobilizedBodyIndex> gear_mobilizers;
  std::vector<LinearMobilityEquation> gear_equations;
  {
    for (const BodyGrouping::Rotor& r : grouping.rotors) {
      const Actuator& actuator = *r.actuator;
      const Joint& joint = *r.joint;
      const SimTK::Body::Rigid rotor_body(
          MassProperties(kRotorMass, Vec3(0),
                         Inertia(SimTK::SymMat33(RotorInertiaAboutZ(actuator.rotor_inertia)))));
      const SimTK::MobilizedBodyIndex housing = body_of_owner.at(r.housing);
      MobilizedBody::Pin rotor(matter.updMobilizedBody(housing),
                               joint_frame_in_parent_body.at(joint.name), rotor_body, Transform());
      gear_mobilizers.push_back(rotor.getMobilizedBodyIndex());
      gear_mobilizers.push_back(model->joints.at(joint.name).body);
      const int k = static_cast<int>(gear_mobilizers.size());
      gear_equations.push_back({{k - 2, k - 1}, {1.0, -actuator.gear_ratio}});
      model->rotors.push_back({actuator.name, rotor.getMobilizedBodyIndex()});
    }
    // u_rotor - N u_joint = 0 for every rotor, in one constraint object: only
    // a rotor's speed matters (it is round), so no rotor angle is projected.
    if (!gear_equations.empty()) {
      SimTK::Constraint::Custom(new LinearMobilityConstraint(
          matter, LinearMobilityConstraint::Level::kVelocity, gear_mobilizers, gear_equations));
    }
  }

  // Loop closures.
  std::vector<SimTK::MobilizedBodyIndex> coupler_mobilizers;
  std::vector<LinearMobilityEquation> coupler_equations;
  for (const LoopClosure& loop : robot.loops) {
    const auto l1 = model->links.find(loop.link1);
    const auto l2 = model->links.find(loop.link2);
    if (l1 == model->links.end() || l2 == model->links.end())
      throw std::invalid_argument(Where(robot) + ": loop '" + loop.name + "' names link '" +
                                  (l1 == model->links.end() ? loop.link1 : loop.link2) +
                                  "', which does not exist");
    if (l1->second.body == l2->second.body)
      throw std::invalid_argument(Where(robot) + ": loop '" + loop.name +
                                  "' joins two links of the same rigid body");
    MobilizedBody& body1 = matter.updMobilizedBody(l1->second.body);
    MobilizedBody& body2 = matter.updMobilizedBody(l2->second.body);
    const Vec3 p1 = l1->second.X_BL * ToVec3(loop.point1);
    const Vec3 p2 = l2->second.X_BL * ToVec3(loop.point2);
    model->loop_points.push_back({l1->second.body, p1, l2->second.body, p2});
    if (options.loops == LoopClosureModel::kParallelogramCouplers) {
      AddParallelogramEquations(robot, loop, *model, &coupler_mobilizers, &coupler_equations);
      model->loop_equations += 2;
    } else if (options.loops == LoopClosureModel::kBall) {
      SimTK::Constraint::Ball ball(body1, p1, body2, p2);
      model->loop_constraints.push_back(ball.getConstraintIndex());
      model->loop_equations += 3;
    } else {
      // The point of link2 stays on the line through link1's point along the
      // hinge axis: two planes containing that line.
      const UnitVec3 axis(l1->second.X_BL.R() * ToVec3(loop.axis));
      const UnitVec3 n1 = axis.perp();
      const UnitVec3 n2(SimTK::cross(axis, n1));
      for (const UnitVec3& n : {n1, n2}) {
        SimTK::Constraint::PointInPlane pip(body1, n, SimTK::dot(n, p1), body2, p2);
        model->loop_constraints.push_back(pip.getConstraintIndex());
        model->loop_equations += 1;
      }
    }
  }

  if (!coupler_equations.empty()) {
    // The relations are linear in q and each coordinate's qdot is its u, so
    // enforcing them on u keeps them on q (every integrator's update of q is
    // linear in the u it takes), and Simbody then skips both the position
    // projection and its generic q-to-u force conversion, half of the
    // plant's cost with the position-level form. What remains is roundoff
    // and the velocity-projection tolerance per step, measured in
    // bench/plants (Loop10s) and tested in tests/plants/simbody.
    SimTK::Constraint::Custom couplers(new LinearMobilityConstraint(
        matter, LinearMobilityConstraint::Level::kVelocity, coupler_mobilizers, coupler_equations));
    model->loop_constraints.push_back(couplers.getConstraintIndex());
  }

  for (const ContactSphere& contact : robot.contacts) {
    const LinkBody& lb = model->links.at(contact.link);
    model->contacts.push_back(
        {contact.name, lb.body, lb.X_BL * ToVec3(contact.center), contact.radius});
  }

  SimTK::Force::Gravity(model->forces, matter, -SimTK::ZAxis, options.gravity);
  return model;
}

SimTK::QIndex JointQIndex(const SimbodyModel& model, const SimTK::State& state,
                          const std::string& joint) {
  const auto it = model.joints.find(joint);
  if (it == model.joints.end() || it->second.locked || joint == "root")
    throw std::out_of_range("no mobile joint named '" + joint + "'");
  return model.matter.getMobilizedBody(it->second.body).getFirstQIndex(state);
}

SimTK::UIndex JointUIndex(const SimbodyModel& model, const SimTK::State& state,
                          const std::string& joint) {
  const auto it = model.joints.find(joint);
  if (it == model.joints.end() || it->second.locked || joint == "root")
    throw std::out_of_range("no mobile joint named '" + joint + "'");
  return model.matter.getMobilizedBody(it->second.body).getFirstUIndex(state);
}

void SetRootTransform(const SimbodyModel& model, SimTK::State& state,
                      const SimTK::Transform& X_GB) {
  if (model.root == SimTK::GroundIndex)
    throw std::logic_error("SetRootTransform: the root is welded to the world");
  const SimTK::MobilizedBody& root = model.matter.getMobilizedBody(model.root);
  // X_GB = X_GF X_FM X_MB, so the mobilizer's own transform is
  // X_FM = X_FG X_GB X_BM.
  const SimTK::Transform X_FM =
      ~root.getDefaultInboardFrame() * X_GB * root.getDefaultOutboardFrame();
  root.setQToFitTransform(state, X_FM);
}

void SetRootVelocity(const SimbodyModel& model, SimTK::State& state, const SimTK::Vec3& angular,
                     const SimTK::Vec3& linear) {
  if (model.root == SimTK::GroundIndex)
    throw std::logic_error("SetRootVelocity: the root is welded to the world");
  const SimTK::MobilizedBody& root = model.matter.getMobilizedBody(model.root);
  // The mobilizer wants both in its inboard frame F (which the planar root
  // tilts); its M origin is the body origin.
  const SimTK::Rotation R_GF = root.getDefaultInboardFrame().R();
  root.setUToFitAngularVelocity(state, ~R_GF * angular);
  root.setUToFitLinearVelocity(state, ~R_GF * linear);
}

double LoopConstraintError(const SimbodyModel& model, const SimTK::State& state) {
  model.system.realize(state, SimTK::Stage::Position);
  double worst = 0;
  for (const LoopPoints& loop : model.loop_points) {
    const Vec3 p1 =
        model.matter.getMobilizedBody(loop.body1).findStationLocationInGround(state, loop.point1);
    const Vec3 p2 =
        model.matter.getMobilizedBody(loop.body2).findStationLocationInGround(state, loop.point2);
    worst = std::max(worst, (p2 - p1).norm());
  }
  return worst;
}

}  // namespace marlo::plants::simbody_internal
