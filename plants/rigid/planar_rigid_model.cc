#include "plants/rigid/planar_rigid_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace marlo::plants {
namespace {

// Which absolute angle a link of the planar model turns with. The linkage has
// five: the torso's and one per leg motor (links parallel to a motor link turn
// with it), in the order of PlanarRigidModel's phi.
enum AngleIndex : int {
  kTorsoAngle = 0,
  kStanceAAngle = 1,
  kStanceBAngle = 2,
  kSwingAAngle = 3,
  kSwingBAngle = 4
};

// A joint axis closer than this to +-y (in the torso frame) is sagittal.
constexpr double kAxisTolerance = 1e-9;
// Largest loop-closure residual accepted for the parallelogram closed form, m.
constexpr double kLoopTolerance = 1e-6;

// Rotation about +y by `angle` acting on sagittal (x, z) vectors.
Eigen::Matrix2d PitchRotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, s, -s, c;
  return r;
}

// d/d(angle) of PitchRotation(angle) = PitchRotation(angle) * kQuarterTurn.
const Eigen::Matrix2d& QuarterTurn() {
  static const Eigen::Matrix2d s = (Eigen::Matrix2d() << 0, 1, -1, 0).finished();
  return s;
}

Eigen::Vector2d Sagittal(const Eigen::Vector3d& v) { return {v.x(), v.z()}; }

// phi = kAngleMap * q: the absolute angles from the paper's coordinates, with
// qA = qLA - qKA / 2 and qB = qLA + qKA / 2.
const PlanarMatrix& AngleMap() {
  static const PlanarMatrix t = [] {
    PlanarMatrix m = PlanarMatrix::Zero();
    using namespace planar_index;
    m(kTorsoAngle, kTorsoPitch) = 1;
    m(kStanceAAngle, kTorsoPitch) = 1;
    m(kStanceAAngle, kStanceLegAngle) = 1;
    m(kStanceAAngle, kStanceKneeAngle) = -0.5;
    m(kStanceBAngle, kTorsoPitch) = 1;
    m(kStanceBAngle, kStanceLegAngle) = 1;
    m(kStanceBAngle, kStanceKneeAngle) = 0.5;
    m(kSwingAAngle, kTorsoPitch) = 1;
    m(kSwingAAngle, kSwingLegAngle) = 1;
    m(kSwingAAngle, kSwingKneeAngle) = -0.5;
    m(kSwingBAngle, kTorsoPitch) = 1;
    m(kSwingBAngle, kSwingLegAngle) = 1;
    m(kSwingBAngle, kSwingKneeAngle) = 0.5;
    return m;
  }();
  return t;
}

// Trigonometry of the five absolute angles, shared by every evaluation.
struct AngleTrig {
  std::array<double, 5> c{}, s{};
  explicit AngleTrig(const PlanarVector& phi) {
    for (int k = 0; k < 5; ++k) {
      c[k] = std::cos(phi[k]);
      s[k] = std::sin(phi[k]);
    }
  }
  Eigen::Vector2d Rotate(int k, const Eigen::Vector2d& v) const {
    return {c[k] * v.x() + s[k] * v.y(), -s[k] * v.x() + c[k] * v.y()};
  }
  // PitchRotation(phi_k) * QuarterTurn() * v.
  Eigen::Vector2d RotateDerivative(int k, const Eigen::Vector2d& v) const {
    return {-s[k] * v.x() + c[k] * v.y(), -c[k] * v.x() - s[k] * v.y()};
  }
};

// ---------------------------------------------------------------------------
// Reading the description.

std::string Where(const RobotDescription& d) {
  return (d.source_file.empty() ? std::string("robot '") + d.name + "'" : d.source_file) + ": ";
}

[[noreturn]] void Fail(const RobotDescription& d, const std::string& what) {
  throw std::invalid_argument(Where(d) + what);
}

// Leg structure found in the description, by link and joint index.
struct LegTopology {
  std::size_t motor_joint_a = 0, motor_joint_b = 0;
  std::size_t link_a = 0, link_b = 0;
  std::size_t passive_joint_of_a = 0, passive_joint_of_b = 0;
  std::size_t four_bar_link = 0;   // child of A's passive joint, parallel to B
  std::size_t lower_leg_link = 0;  // child of B's passive joint, parallel to A
  std::size_t contact = 0;
  bool left = false;
};

// For one physical leg: where its motor angles go in phi.
struct LegAngles {
  int a = kStanceAAngle, b = kStanceBAngle;
};

}  // namespace

PlanarRigidModel::PlanarRigidModel(const RobotDescription& description,
                                   const PlanarRigidModelOptions& options)
    : options_(options) {
  const RobotDescription& d = description;
  if (!std::isfinite(options.gravity) || options.gravity < 0) {
    Fail(d, "gravity must be finite and >= 0, found " + std::to_string(options.gravity));
  }
  std::map<std::string, std::size_t> link_index;
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    link_index[d.links[i].name] = i;
    const Inertial& in = d.links[i].inertial;
    if (!std::isfinite(in.mass) || in.mass < 0 || !in.com.allFinite() ||
        !in.inertia_about_com.allFinite()) {
      std::ostringstream msg;
      msg << "<link name=\"" << d.links[i].name
          << "\"> <inertial>: expected a finite mass >= 0 and finite com and inertia, found mass "
          << in.mass;
      Fail(d, msg.str());
    }
  }
  auto find_link = [&](const std::string& name, const std::string& context) -> std::size_t {
    auto it = link_index.find(name);
    if (it == link_index.end())
      Fail(d, context + " names link '" + name + "', which does not exist");
    return it->second;
  };
  std::vector<std::optional<std::size_t>> parent_joint(d.links.size());
  std::vector<std::vector<std::size_t>> child_joints(d.links.size());
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const Joint& joint = d.joints[j];
    const std::string context = "<joint name=\"" + joint.name + "\">";
    const std::size_t parent = find_link(joint.parent, context);
    const std::size_t child = find_link(joint.child, context);
    parent_joint[child] = j;
    child_joints[parent].push_back(j);
  }

  // The torso: the root link, or the child of a massless root joined to it by a
  // floating or planar joint (a "world" link).
  std::size_t torso = 0;
  {
    std::optional<std::size_t> root;
    if (!d.root_link.empty()) {
      root = find_link(d.root_link, "root_link");
    } else {
      for (std::size_t i = 0; i < d.links.size(); ++i) {
        if (!parent_joint[i]) {
          root = i;
          break;
        }
      }
    }
    if (!root) Fail(d, "no root link found");
    torso = *root;
    if (child_joints[torso].size() == 1) {
      const Joint& j = d.joints[child_joints[torso][0]];
      if (j.type == Joint::Type::kFloating || j.type == Joint::Type::kPlanar) {
        torso = find_link(j.child, "<joint name=\"" + j.name + "\">");
      }
    }
  }

  // Poses of every link below the torso at the zero configuration, in the
  // torso frame; locked (non-sagittal) and fixed joints stay at zero.
  std::vector<Eigen::Isometry3d> pose(d.links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> below_torso(d.links.size(), false);
  std::vector<std::size_t> order;  // parents before children
  {
    std::vector<std::size_t> stack{torso};
    below_torso[torso] = true;
    while (!stack.empty()) {
      const std::size_t l = stack.back();
      stack.pop_back();
      order.push_back(l);
      for (std::size_t j : child_joints[l]) {
        const Joint& joint = d.joints[j];
        const std::size_t c = link_index.at(joint.child);
        pose[c] = pose[l] * joint.origin;
        below_torso[c] = true;
        stack.push_back(c);
      }
    }
  }

  // Classify the joints below the torso.
  enum class Role { kLocked, kMotor, kPassive };
  std::vector<Role> role(d.joints.size(), Role::kLocked);
  std::vector<double> axis_sign(d.joints.size(), 1.0);  // sign of the axis along torso +y
  for (std::size_t l : order) {
    for (std::size_t j : child_joints[l]) {
      const Joint& joint = d.joints[j];
      const std::string context = "<joint name=\"" + joint.name + "\">";
      if (joint.type == Joint::Type::kFixed) continue;
      if (joint.type != Joint::Type::kRevolute && joint.type != Joint::Type::kContinuous) {
        Fail(d, context +
                    ": the planar model supports only revolute, continuous and fixed "
                    "joints below the torso, found another type");
      }
      if (!joint.axis.allFinite() || joint.axis.norm() < 0.5) {
        Fail(d, context + " <axis>: expected a finite unit vector");
      }
      const Eigen::Vector3d axis =
          (pose[l].linear() * joint.origin.linear() * joint.axis.normalized()).eval();
      if (std::abs(std::abs(axis.y()) - 1.0) > kAxisTolerance) continue;  // locked at zero
      axis_sign[j] = axis.y() > 0 ? 1.0 : -1.0;
      bool actuated = false;
      for (const Actuator& a : d.actuators) actuated = actuated || a.joint == joint.name;
      role[j] = actuated ? Role::kMotor : Role::kPassive;
    }
  }

  // Group the motor joints by hip (their parent link) into legs.
  std::map<std::size_t, std::vector<std::size_t>> motors_by_hip;
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    if (role[j] == Role::kMotor) motors_by_hip[link_index.at(d.joints[j].parent)].push_back(j);
  }
  if (motors_by_hip.size() != 2) {
    Fail(d, "expected two legs (two links each carrying two actuated sagittal joints), found " +
                std::to_string(motors_by_hip.size()) + " such links");
  }
  auto subtree_contains = [&](std::size_t top, std::size_t link) {
    for (std::size_t l = link;;) {
      if (l == top) return true;
      if (!parent_joint[l]) return false;
      l = link_index.at(d.joints[*parent_joint[l]].parent);
    }
  };
  auto single_passive_child = [&](std::size_t link) -> std::size_t {
    std::optional<std::size_t> found;
    for (std::size_t j : child_joints[link]) {
      if (role[j] == Role::kLocked && d.joints[j].type != Joint::Type::kFixed) {
        Fail(d, "<joint name=\"" + d.joints[j].name +
                    "\">: a non-sagittal joint inside a leg cannot be planar");
      }
      if (role[j] == Role::kMotor) {
        Fail(d, "<joint name=\"" + d.joints[j].name +
                    "\">: an actuated joint below a leg motor is not a MARLO leg");
      }
      if (role[j] == Role::kPassive) {
        if (found) {
          Fail(d, "<link name=\"" + d.links[link].name +
                      "\">: expected one passive sagittal joint below a leg motor link, found "
                      "more");
        }
        found = j;
      }
    }
    if (!found) {
      Fail(d, "<link name=\"" + d.links[link].name +
                  "\">: expected a passive sagittal joint (the parallelogram) below this motor "
                  "link, found none");
    }
    return *found;
  };

  std::vector<LegTopology> legs;
  for (const auto& [hip, motors] : motors_by_hip) {
    if (motors.size() != 2) {
      Fail(d, "<link name=\"" + d.links[hip].name +
                  "\">: expected two actuated sagittal joints "
                  "(motors A and B), found " +
                  std::to_string(motors.size()));
    }
    if (!below_torso[hip])
      Fail(d, "<link name=\"" + d.links[hip].name + "\"> is not below the torso");
    LegTopology leg;
    // Motor B's branch ends in the lower leg, which carries the foot.
    std::optional<std::size_t> contact;
    std::optional<std::size_t> b_motor;
    for (std::size_t m : motors) {
      const std::size_t m_link = link_index.at(d.joints[m].child);
      for (std::size_t c = 0; c < d.contacts.size(); ++c) {
        const std::size_t contact_link =
            find_link(d.contacts[c].link, "<contact name=\"" + d.contacts[c].name + "\">");
        if (subtree_contains(m_link, contact_link) && contact_link != m_link) {
          if (contact && *contact != c) {
            Fail(d, "leg below <link name=\"" + d.links[hip].name +
                        "\">: expected one foot <contact>, found '" + d.contacts[*contact].name +
                        "' and '" + d.contacts[c].name + "'");
          }
          contact = c;
          b_motor = m;
        }
      }
    }
    if (!contact) {
      Fail(d, "leg below <link name=\"" + d.links[hip].name +
                  "\">: no <contact> sphere on its lower leg (the foot)");
    }
    leg.contact = *contact;
    leg.motor_joint_b = *b_motor;
    leg.motor_joint_a = motors[0] == *b_motor ? motors[1] : motors[0];
    leg.link_a = link_index.at(d.joints[leg.motor_joint_a].child);
    leg.link_b = link_index.at(d.joints[leg.motor_joint_b].child);
    leg.passive_joint_of_a = single_passive_child(leg.link_a);
    leg.passive_joint_of_b = single_passive_child(leg.link_b);
    leg.four_bar_link = link_index.at(d.joints[leg.passive_joint_of_a].child);
    leg.lower_leg_link = link_index.at(d.joints[leg.passive_joint_of_b].child);
    if (link_index.at(d.contacts[leg.contact].link) != leg.lower_leg_link) {
      Fail(d, "<contact name=\"" + d.contacts[leg.contact].name +
                  "\">: expected the foot on the lower leg '" + d.links[leg.lower_leg_link].name +
                  "', found it on '" + d.contacts[leg.contact].link + "'");
    }
    leg.left = pose[leg.link_b].translation().y() > 0;
    legs.push_back(leg);
  }
  if (legs[0].left == legs[1].left) {
    Fail(d,
         "expected one leg on each side of the torso (y > 0 left, y < 0 right), found both on "
         "the same side");
  }
  if (legs[0].left) std::swap(legs[0], legs[1]);  // legs[0]: right, legs[1]: left
  const bool right_is_stance = options.stance_side == StanceSide::kRight;

  // Actuators: one gear ratio, rotor inertia and torque limit for the four leg motors.
  {
    bool first = true;
    for (const LegTopology& leg : legs) {
      for (std::size_t m : {leg.motor_joint_a, leg.motor_joint_b}) {
        const Actuator* act = nullptr;
        for (const Actuator& a : d.actuators) {
          if (a.joint == d.joints[m].name) act = &a;
        }
        if (!(std::isfinite(act->gear_ratio) && act->gear_ratio > 0) ||
            !(std::isfinite(act->rotor_inertia) && act->rotor_inertia >= 0) ||
            !(std::isfinite(act->motor_torque_limit) && act->motor_torque_limit >= 0)) {
          Fail(d, "<actuator name=\"" + act->name +
                      "\">: expected a finite gear ratio > 0, rotor inertia >= 0 and torque limit "
                      ">= 0");
        }
        if (first) {
          gear_ratio_ = act->gear_ratio;
          rotor_inertia_ = act->rotor_inertia;
          motor_torque_limit_ = act->motor_torque_limit;
          first = false;
        } else if (act->gear_ratio != gear_ratio_ || act->rotor_inertia != rotor_inertia_ ||
                   act->motor_torque_limit != motor_torque_limit_) {
          Fail(d, "<actuator name=\"" + act->name +
                      "\">: the planar model expects the four leg actuators to share gear ratio, "
                      "rotor inertia and torque limit, found a different one");
        }
      }
    }
  }

  // Which absolute angle each link turns with, per physical leg.
  std::vector<int> angle_of(d.links.size(), -1);
  LegAngles leg_angles[2];
  leg_angles[right_is_stance ? 0 : 1] = {kStanceAAngle, kStanceBAngle};
  leg_angles[right_is_stance ? 1 : 0] = {kSwingAAngle, kSwingBAngle};
  for (std::size_t l : order) {
    if (l == torso) {
      angle_of[l] = kTorsoAngle;
      continue;
    }
    const Joint& joint = d.joints[*parent_joint[l]];
    const std::size_t parent = link_index.at(joint.parent);
    angle_of[l] = angle_of[parent];
    for (std::size_t s = 0; s < 2; ++s) {
      const LegTopology& leg = legs[s];
      if (l == leg.link_a || l == leg.lower_leg_link) angle_of[l] = leg_angles[s].a;
      if (l == leg.link_b || l == leg.four_bar_link) angle_of[l] = leg_angles[s].b;
    }
  }

  // Lever sets: a point p fixed in link l is at base + sum_k R(phi_k) v[k]
  // with base the torso origin. The chain: a link's origin is its parent's
  // origin plus the parent-rotated joint offset; the parent's rotation is
  // R(phi_parent) times its zero-configuration rotation.
  std::vector<LeverSet> origin_lever(d.links.size());
  for (LeverSet& s : origin_lever) s.fill(Eigen::Vector2d::Zero());
  for (const auto& [hip, motors] : motors_by_hip) {
    if (angle_of[hip] != kTorsoAngle) {
      Fail(d, "<link name=\"" + d.links[hip].name +
                  "\">: the leg motors' link must be rigid on the torso (hip abduction locked), "
                  "found a sagittal joint between it and the torso");
    }
  }
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    if (role[j] != Role::kPassive) continue;
    bool in_leg = false;
    for (const LegTopology& leg : legs) {
      in_leg = in_leg || j == leg.passive_joint_of_a || j == leg.passive_joint_of_b;
    }
    if (!in_leg) {
      Fail(d, "<joint name=\"" + d.joints[j].name +
                  "\">: a passive sagittal joint outside the legs' parallelograms is not part of "
                  "the planar model");
    }
  }
  for (std::size_t l : order) {
    if (l == torso) continue;
    const Joint& joint = d.joints[*parent_joint[l]];
    const std::size_t parent = link_index.at(joint.parent);
    origin_lever[l] = origin_lever[parent];
    origin_lever[l][angle_of[parent]] +=
        Sagittal(pose[parent].linear() * joint.origin.translation());
  }
  auto point_lever = [&](std::size_t l, const Eigen::Vector3d& p_in_link) {
    LeverSet s = origin_lever[l];
    s[angle_of[l]] += Sagittal(pose[l].linear() * p_in_link);
    return s;
  };
  auto evaluate = [](const LeverSet& s, const PlanarVector& phi) {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int k = 0; k < kNumAngles; ++k) p += PitchRotation(phi[k]) * s[k];
    return p;
  };

  // The parallelogram closed form holds only if each leg's loop closes at
  // every motor angle: check it at a few bent configurations.
  for (std::size_t s = 0; s < 2; ++s) {
    const LegTopology& leg = legs[s];
    const LoopClosure* loop = nullptr;
    for (const LoopClosure& c : d.loops) {
      const bool joins = (c.link1 == d.links[leg.four_bar_link].name &&
                          c.link2 == d.links[leg.lower_leg_link].name) ||
                         (c.link2 == d.links[leg.four_bar_link].name &&
                          c.link1 == d.links[leg.lower_leg_link].name);
      if (joins) loop = &c;
    }
    if (!loop) {
      Fail(d, "expected a <loop> joining '" + d.links[leg.four_bar_link].name + "' and '" +
                  d.links[leg.lower_leg_link].name + "' (the parallelogram), found none");
    }
    const LeverSet p1 = point_lever(find_link(loop->link1, "<loop>"), loop->point1);
    const LeverSet p2 = point_lever(find_link(loop->link2, "<loop>"), loop->point2);
    for (const auto& [qa, qb] : std::initializer_list<std::pair<double, double>>{
             {0.0, 0.0}, {-0.5, 0.6}, {0.3, 1.4}, {-1.1, -0.2}, {0.7, 2.5}}) {
      PlanarVector phi = PlanarVector::Zero();
      phi[leg_angles[s].a] = qa;
      phi[leg_angles[s].b] = qb;
      const double residual = (evaluate(p1, phi) - evaluate(p2, phi)).norm();
      if (!(residual <= kLoopTolerance)) {
        std::ostringstream msg;
        msg << "<loop name=\"" << loop->name << "\">: expected the parallelogram to close with '"
            << d.links[leg.four_bar_link].name << "' parallel to '" << d.links[leg.link_b].name
            << "' and '" << d.links[leg.lower_leg_link].name << "' parallel to '"
            << d.links[leg.link_a].name << "' (all links hanging straight down at zero joint "
            << "angles), found a gap of " << residual << " m at qA = " << qa << ", qB = " << qb;
        Fail(d, msg.str());
      }
    }
  }

  // Bodies: the torso with everything rigidly on it, then per leg (stance
  // first) A, four-bar, B, lower leg, each with its fixed children.
  struct Group {
    std::string name;
    std::vector<std::size_t> links;
  };
  std::vector<Group> groups;
  groups.push_back({d.links[torso].name, {}});
  const LegTopology& stance_leg = legs[right_is_stance ? 0 : 1];
  const LegTopology& swing_leg = legs[right_is_stance ? 1 : 0];
  for (const LegTopology* leg : {&stance_leg, &swing_leg}) {
    for (std::size_t l : {leg->link_a, leg->four_bar_link, leg->link_b, leg->lower_leg_link}) {
      groups.push_back({d.links[l].name, {}});
    }
  }
  auto group_root = [&](std::size_t l) {
    // The nearest ancestor (or self) that is the torso or a leg link.
    for (;;) {
      for (std::size_t g = 0; g < groups.size(); ++g) {
        if (groups[g].name == d.links[l].name) return g;
      }
      l = link_index.at(d.joints[*parent_joint[l]].parent);
    }
  };
  for (std::size_t l : order) groups[group_root(l)].links.push_back(l);

  total_mass_ = 0;
  bodies_.clear();
  body_levers_.clear();
  for (const Group& g : groups) {
    PlanarBody body;
    body.name = g.name;
    BodyLevers levers;
    levers.com.fill(Eigen::Vector2d::Zero());
    const std::size_t root_link = link_index.at(g.name);
    levers.angle = angle_of[root_link];
    const Eigen::Matrix3d& r0 = pose[root_link].linear();
    levers.pitch_offset = std::atan2(r0(0, 2), r0(0, 0));
    std::vector<std::pair<double, LeverSet>> parts;
    for (std::size_t l : g.links) {
      const Inertial& in = d.links[l].inertial;
      body.links.push_back(d.links[l].name);
      body.mass += in.mass;
      parts.emplace_back(in.mass, point_lever(l, in.com));
      const Eigen::Matrix3d r = pose[l].linear();
      body.inertia_yy += (r * in.inertia_about_com * r.transpose())(1, 1);
    }
    if (body.mass > 0) {
      for (const auto& [m, s] : parts) {
        for (int k = 0; k < kNumAngles; ++k) levers.com[k] += m / body.mass * s[k];
      }
    }
    // Parallel-axis shift of the lumped links to the body's centre of mass;
    // their offsets are rigid, so the zero configuration gives them.
    const Eigen::Vector2d com0 = evaluate(levers.com, PlanarVector::Zero());
    for (const auto& [m, s] : parts) {
      body.inertia_yy += m * (evaluate(s, PlanarVector::Zero()) - com0).squaredNorm();
    }
    levers.mass = body.mass;
    levers.inertia_yy = body.inertia_yy;
    total_mass_ += body.mass;
    bodies_.push_back(body);
    body_levers_.push_back(levers);
  }
  if (!(total_mass_ > 0)) Fail(d, "expected a positive total mass of the planar model, found 0");
  // The hip links' mass properties include their motors (the URDF's hip is
  // "motors + shaft"), so a spinning rotor takes its axial inertia out of its
  // housing rather than adding it twice; the housings are rigid on the torso.
  if (options.include_rotor_inertia) {
    const double rotors = 4 * rotor_inertia_;
    if (!(body_levers_[0].inertia_yy - rotors > 0)) {
      std::ostringstream msg;
      msg << "<link name=\"" << d.links[torso].name << "\"> with the hips: inertia about y "
          << body_levers_[0].inertia_yy << " kg m^2 cannot hold the four leg rotors' " << rotors
          << " kg m^2";
      Fail(d, msg.str());
    }
    body_levers_[0].inertia_yy -= rotors;
    bodies_[0].inertia_yy -= rotors;
  }

  const ContactSphere& stance_contact = d.contacts[stance_leg.contact];
  const ContactSphere& swing_contact = d.contacts[swing_leg.contact];
  stance_foot_ = point_lever(stance_leg.lower_leg_link, stance_contact.center);
  swing_foot_ = point_lever(swing_leg.lower_leg_link, swing_contact.center);
  foot_radius_ = stance_contact.radius;

  // Mirror symmetry: compare the legs' levers relative to the torso origin.
  sagittal_asymmetry_ = 0;
  for (int i = 1; i <= 4; ++i) {
    const BodyLevers& a = body_levers_[i];
    const BodyLevers& b = body_levers_[i + 4];
    sagittal_asymmetry_ = std::max(sagittal_asymmetry_, std::abs(a.mass - b.mass));
    sagittal_asymmetry_ = std::max(sagittal_asymmetry_, std::abs(a.inertia_yy - b.inertia_yy));
    for (int k = 0; k < 3; ++k) {
      // Stance angles 0, 1, 2 correspond to swing angles 0, 3, 4.
      const int k_swing = k == 0 ? 0 : k + 2;
      sagittal_asymmetry_ =
          std::max(sagittal_asymmetry_, (a.mass * a.com[k] - b.mass * b.com[k_swing]).norm());
    }
  }
  for (int k = 0; k < 3; ++k) {
    const int k_swing = k == 0 ? 0 : k + 2;
    sagittal_asymmetry_ =
        std::max(sagittal_asymmetry_, (stance_foot_[k] - swing_foot_[k_swing]).norm());
  }
  sagittal_asymmetry_ =
      std::max(sagittal_asymmetry_, std::abs(foot_radius_ - swing_contact.radius));

  // Input map: joint torque N u_m on q_m, with dq_m = (row of the motor-angle map) dq.
  const double n = gear_ratio_;
  {
    using namespace planar_index;
    using namespace planar_motor;
    PlanarInputMatrix b = PlanarInputMatrix::Zero();
    // q_A = qLA - qKA/2, q_B = qLA + qKA/2: B = N (d q_m / d q)^T.
    b(kStanceLegAngle, kStanceA) = n;
    b(kStanceKneeAngle, kStanceA) = -0.5 * n;
    b(kStanceLegAngle, kStanceB) = n;
    b(kStanceKneeAngle, kStanceB) = 0.5 * n;
    b(kSwingLegAngle, kSwingA) = n;
    b(kSwingKneeAngle, kSwingA) = -0.5 * n;
    b(kSwingLegAngle, kSwingB) = n;
    b(kSwingKneeAngle, kSwingB) = 0.5 * n;
    input_matrix_ = b;
    extended_input_matrix_.setZero();
    extended_input_matrix_.bottomRows<5>() = b;
  }
  // Rotors: 1/2 J_m (theta_dot + N qdot_m)^2 = 1/2 dq^T (J_m w w^T) dq with
  // w = e_theta + (d q_m / d q)^T N = e_theta + column m of B.
  rotor_mass_q_.setZero();
  if (options.include_rotor_inertia) {
    for (int m = 0; m < planar_motor::kSize; ++m) {
      PlanarVector w = input_matrix_.col(m);
      w[planar_index::kTorsoPitch] += 1;
      rotor_mass_q_ += rotor_inertia_ * w * w.transpose();
    }
  }
  BuildPatterns();
}

void PlanarRigidModel::BuildPatterns() {
  // M_phi(j, k) = sum_i m_i p_ij^T R(phi_k - phi_j) p_ik (+ I_i on the diagonal),
  // with R(d) = cos(d) I + sin(d) S: cos coefficient p_ij . p_ik, sin coefficient
  // p_ij^T S p_ik.
  auto build = [&](const LeverSet& base_shift, AnglePattern* pattern) {
    pattern->cos_coefficient.setZero();
    pattern->sin_coefficient.setZero();
    pattern->mass_lever.fill(Eigen::Vector2d::Zero());
    for (const BodyLevers& body : body_levers_) {
      LeverSet p;
      for (int k = 0; k < kNumAngles; ++k) p[k] = body.com[k] - base_shift[k];
      for (int j = 0; j < kNumAngles; ++j) {
        pattern->mass_lever[j] += body.mass * p[j];
        for (int k = 0; k < kNumAngles; ++k) {
          pattern->cos_coefficient(j, k) += body.mass * p[j].dot(p[k]);
          pattern->sin_coefficient(j, k) += body.mass * p[j].dot(QuarterTurn() * p[k]);
        }
      }
      pattern->cos_coefficient(body.angle, body.angle) += body.inertia_yy;
    }
  };
  LeverSet zero;
  zero.fill(Eigen::Vector2d::Zero());
  build(zero, &floating_);
  build(stance_foot_, &pinned_);
}

// ---------------------------------------------------------------------------
// Coordinate maps.

MotorVector PlanarRigidModel::MotorAngles(const PlanarVector& q) {
  using namespace planar_index;
  return MotorVector(q[kStanceLegAngle] - 0.5 * q[kStanceKneeAngle],
                     q[kStanceLegAngle] + 0.5 * q[kStanceKneeAngle],
                     q[kSwingLegAngle] - 0.5 * q[kSwingKneeAngle],
                     q[kSwingLegAngle] + 0.5 * q[kSwingKneeAngle]);
}

PlanarVector PlanarRigidModel::FromMotorAngles(double torso_pitch, const MotorVector& m) {
  using namespace planar_motor;
  PlanarVector q;
  q << torso_pitch, 0.5 * (m[kStanceA] + m[kStanceB]), 0.5 * (m[kSwingA] + m[kSwingB]),
      m[kStanceB] - m[kStanceA], m[kSwingB] - m[kSwingA];
  return q;
}

PlanarVector PlanarRigidModel::Relabel(const PlanarVector& q) {
  using namespace planar_index;
  PlanarVector r = q;
  std::swap(r[kStanceLegAngle], r[kSwingLegAngle]);
  std::swap(r[kStanceKneeAngle], r[kSwingKneeAngle]);
  return r;
}

// ---------------------------------------------------------------------------
// Evaluation helpers.

namespace {

// sum_k R(phi_k) v[k]
template <typename Levers>
Eigen::Vector2d LeverPoint(const AngleTrig& trig, const Levers& v) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < 5; ++k) p += trig.Rotate(k, v[k]);
  return p;
}

// sum_k R(phi_k) S v[k] dphi_k
template <typename Levers>
Eigen::Vector2d LeverVelocity(const AngleTrig& trig, const Levers& v, const PlanarVector& dphi) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < 5; ++k) p += trig.RotateDerivative(k, v[k]) * dphi[k];
  return p;
}

// d/dphi of sum_k R(phi_k) v[k]: column k = R(phi_k) S v[k]
template <typename Levers>
Eigen::Matrix<double, 2, 5> LeverJacobian(const AngleTrig& trig, const Levers& v) {
  Eigen::Matrix<double, 2, 5> j;
  for (int k = 0; k < 5; ++k) j.col(k) = trig.RotateDerivative(k, v[k]);
  return j;
}

// (d/dt of the Jacobian) dphi = -sum_k R(phi_k) v[k] dphi_k^2
template <typename Levers>
Eigen::Vector2d LeverJdotV(const AngleTrig& trig, const Levers& v, const PlanarVector& dphi) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < 5; ++k) p -= trig.Rotate(k, v[k]) * (dphi[k] * dphi[k]);
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------
// Single support.

Eigen::Vector2d PlanarRigidModel::HipPosition(const PlanarVector& q) const {
  const AngleTrig trig(AngleMap() * q);
  return -LeverPoint(trig, stance_foot_);
}

Eigen::Vector2d PlanarRigidModel::HipVelocity(const PlanarVector& q, const PlanarVector& dq) const {
  const AngleTrig trig(AngleMap() * q);
  return -LeverVelocity(trig, stance_foot_, AngleMap() * dq);
}

Eigen::Vector2d PlanarRigidModel::SwingFootPosition(const PlanarVector& q) const {
  const AngleTrig trig(AngleMap() * q);
  return LeverPoint(trig, swing_foot_) - LeverPoint(trig, stance_foot_);
}

Eigen::Vector2d PlanarRigidModel::SwingFootVelocity(const PlanarVector& q,
                                                    const PlanarVector& dq) const {
  const AngleTrig trig(AngleMap() * q);
  const PlanarVector dphi = AngleMap() * dq;
  return LeverVelocity(trig, swing_foot_, dphi) - LeverVelocity(trig, stance_foot_, dphi);
}

PlanarJacobian PlanarRigidModel::SwingFootJacobian(const PlanarVector& q) const {
  const AngleTrig trig(AngleMap() * q);
  return (LeverJacobian(trig, swing_foot_) - LeverJacobian(trig, stance_foot_)) * AngleMap();
}

Eigen::Vector2d PlanarRigidModel::CenterOfMass(const PlanarVector& q) const {
  const AngleTrig trig(AngleMap() * q);
  return LeverPoint(trig, pinned_.mass_lever) / total_mass_;
}

Eigen::Vector2d PlanarRigidModel::CenterOfMassVelocity(const PlanarVector& q,
                                                       const PlanarVector& dq) const {
  const AngleTrig trig(AngleMap() * q);
  return LeverVelocity(trig, pinned_.mass_lever, AngleMap() * dq) / total_mass_;
}

namespace {

// Mass matrix, velocity-product terms and gravity of an AnglePattern, in phi.
// With M_jk = C_jk cos(d) + S_jk sin(d), d = phi_k - phi_j, the Lagrangian gives
// (Christoffel symbols worked out in docs/rigid-model.md)
//   c_l = sum_k g_lk dphi_k^2,  g_lk = dM_lk/dd = -C_lk sin(d) + S_lk cos(d),
// and V = g sum_k [R(phi_k) mass_lever_k]_z.
struct PhiTerms {
  PlanarMatrix mass;
  PlanarVector velocity_product;
  PlanarVector gravity;
};

template <typename Pattern>
PhiTerms EvaluatePattern(const Pattern& pattern, const AngleTrig& trig, const PlanarVector& dphi,
                         double g) {
  PhiTerms t;
  const PlanarVector dphi2 = dphi.cwiseProduct(dphi);
  t.velocity_product.setZero();
  for (int j = 0; j < 5; ++j) {
    t.mass(j, j) = pattern.cos_coefficient(j, j);
    for (int k = j + 1; k < 5; ++k) {
      const double cos_d = trig.c[k] * trig.c[j] + trig.s[k] * trig.s[j];
      const double sin_d = trig.s[k] * trig.c[j] - trig.c[k] * trig.s[j];
      const double cc = pattern.cos_coefficient(j, k), sc = pattern.sin_coefficient(j, k);
      const double m = cc * cos_d + sc * sin_d;
      t.mass(j, k) = m;
      t.mass(k, j) = m;
      const double g_jk = -cc * sin_d + sc * cos_d;  // g_kj = -g_jk
      t.velocity_product[j] += g_jk * dphi2[k];
      t.velocity_product[k] -= g_jk * dphi2[j];
    }
    t.gravity[j] = g * trig.RotateDerivative(j, pattern.mass_lever[j]).y();
  }
  return t;
}

}  // namespace

SingleSupportDynamics PlanarRigidModel::SingleSupport(const PlanarVector& q,
                                                      const PlanarVector& dq) const {
  const PlanarMatrix& t = AngleMap();
  const AngleTrig trig(t * q);
  const PhiTerms phi = EvaluatePattern(pinned_, trig, t * dq, options_.gravity);
  SingleSupportDynamics out;
  out.mass.noalias() = t.transpose() * phi.mass * t;
  out.mass += rotor_mass_q_;
  out.gravity.noalias() = t.transpose() * phi.gravity;
  out.bias.noalias() = t.transpose() * phi.velocity_product;
  out.bias += out.gravity;
  return out;
}

PlanarVector PlanarRigidModel::Acceleration(const PlanarVector& q, const PlanarVector& dq,
                                            const MotorVector& u) const {
  const SingleSupportDynamics dyn = SingleSupport(q, dq);
  return dyn.mass.llt().solve(input_matrix_ * u - dyn.bias);
}

namespace {

// Newton for the whole robot: F + m g = m a_com, with m a_com from the lever
// form of the centre of mass (mass_lever, relative to the stance foot).
template <typename Levers>
Eigen::Vector2d StanceGroundForce(const AngleTrig& trig, const Levers& mass_lever,
                                  const PlanarVector& dphi, const PlanarVector& ddphi,
                                  double weight) {
  return LeverJacobian(trig, mass_lever) * ddphi + LeverJdotV(trig, mass_lever, dphi) +
         Eigen::Vector2d(0, weight);
}

}  // namespace

SingleSupportSolution PlanarRigidModel::SolveSingleSupport(const PlanarVector& q,
                                                           const PlanarVector& dq,
                                                           const MotorVector& u) const {
  const PlanarMatrix& t = AngleMap();
  const AngleTrig trig(t * q);
  const PlanarVector dphi = t * dq;
  const PhiTerms phi = EvaluatePattern(pinned_, trig, dphi, options_.gravity);
  PlanarMatrix mass = t.transpose() * phi.mass * t;
  mass += rotor_mass_q_;
  const PlanarVector bias = t.transpose() * (phi.velocity_product + phi.gravity);
  SingleSupportSolution out;
  out.ddq = mass.llt().solve(input_matrix_ * u - bias);
  out.ground_force = StanceGroundForce(trig, pinned_.mass_lever, dphi, t * out.ddq,
                                       total_mass_ * options_.gravity);
  return out;
}

Eigen::Vector2d PlanarRigidModel::GroundForce(const PlanarVector& q, const PlanarVector& dq,
                                              const PlanarVector& ddq) const {
  const PlanarMatrix& t = AngleMap();
  return StanceGroundForce(AngleTrig(t * q), pinned_.mass_lever, t * dq, t * ddq,
                           total_mass_ * options_.gravity);
}

Eigen::Vector2d PlanarRigidModel::GroundForceFromExtendedModel(const PlanarVector& q,
                                                               const PlanarVector& dq,
                                                               const MotorVector& u) const {
  ExtendedVector qe, dqe;
  ToExtended(q, dq, Eigen::Vector2d::Zero(), &qe, &dqe);
  const ExtendedDynamics dyn = Extended(qe, dqe);
  const ExtendedJacobian j = FootJacobian(qe, FootRole::kStance);
  const Eigen::LLT<ExtendedMatrix> llt(dyn.mass);
  const Eigen::Matrix<double, 7, 2> minv_jt = llt.solve(j.transpose());
  const ExtendedVector minv_rhs = llt.solve(extended_input_matrix_ * u - dyn.bias);
  const Eigen::Matrix2d schur = j * minv_jt;
  return -schur.inverse() *
         (j * minv_rhs + FootJacobianDotTimesVelocity(qe, dqe, FootRole::kStance));
}

double PlanarRigidModel::KineticEnergy(const PlanarVector& q, const PlanarVector& dq) const {
  return 0.5 * dq.dot(SingleSupport(q, dq).mass * dq);
}

double PlanarRigidModel::PotentialEnergy(const PlanarVector& q) const {
  const AngleTrig trig(AngleMap() * q);
  return options_.gravity * LeverPoint(trig, pinned_.mass_lever).y();
}

// ---------------------------------------------------------------------------
// Extended model.

namespace {
PlanarVector JointPart(const ExtendedVector& v) {
  return v.segment<5>(extended_index::kFirstJoint);
}
}  // namespace

ExtendedDynamics PlanarRigidModel::Extended(const ExtendedVector& qe,
                                            const ExtendedVector& dqe) const {
  const PlanarMatrix& t = AngleMap();
  const AngleTrig trig(t * JointPart(qe));
  const PlanarVector dphi = t * JointPart(dqe);
  const PhiTerms phi = EvaluatePattern(floating_, trig, dphi, options_.gravity);
  const double g = options_.gravity;
  ExtendedDynamics out;
  out.mass.setZero();
  out.mass.topLeftCorner<2, 2>() = total_mass_ * Eigen::Matrix2d::Identity();
  // Base-angle coupling: d(com velocity * m)/d(dphi_k) = R(phi_k) S mass_lever_k.
  const Eigen::Matrix<double, 2, 5> coupling = LeverJacobian(trig, floating_.mass_lever) * t;
  out.mass.block<2, 5>(0, 2) = coupling;
  out.mass.block<5, 2>(2, 0) = coupling.transpose();
  out.mass.bottomRightCorner<5, 5>() = t.transpose() * phi.mass * t + rotor_mass_q_;
  out.gravity.head<2>() = Eigen::Vector2d(0, total_mass_ * g);
  out.gravity.tail<5>() = t.transpose() * phi.gravity;
  out.bias = out.gravity;
  // The base rows gain d/dt of the coupling times dphi; the angle rows gain
  // nothing from the base velocity (its terms in d/dt dL/ddphi and dL/dphi cancel).
  out.bias.head<2>() += LeverJdotV(trig, floating_.mass_lever, dphi);
  out.bias.tail<5>() += t.transpose() * phi.velocity_product;
  return out;
}

ExtendedVector PlanarRigidModel::ExtendedAcceleration(const ExtendedVector& qe,
                                                      const ExtendedVector& dqe,
                                                      const MotorVector& u) const {
  const ExtendedDynamics dyn = Extended(qe, dqe);
  return dyn.mass.llt().solve(extended_input_matrix_ * u - dyn.bias);
}

Eigen::Vector2d PlanarRigidModel::FootPosition(const ExtendedVector& qe, FootRole foot) const {
  const AngleTrig trig(AngleMap() * JointPart(qe));
  return qe.head<2>() + LeverPoint(trig, foot == FootRole::kStance ? stance_foot_ : swing_foot_);
}

Eigen::Vector2d PlanarRigidModel::FootVelocity(const ExtendedVector& qe, const ExtendedVector& dqe,
                                               FootRole foot) const {
  const AngleTrig trig(AngleMap() * JointPart(qe));
  return dqe.head<2>() + LeverVelocity(trig, foot == FootRole::kStance ? stance_foot_ : swing_foot_,
                                       AngleMap() * JointPart(dqe));
}

ExtendedJacobian PlanarRigidModel::FootJacobian(const ExtendedVector& qe, FootRole foot) const {
  const AngleTrig trig(AngleMap() * JointPart(qe));
  ExtendedJacobian j;
  j.leftCols<2>().setIdentity();
  j.rightCols<5>() =
      LeverJacobian(trig, foot == FootRole::kStance ? stance_foot_ : swing_foot_) * AngleMap();
  return j;
}

Eigen::Vector2d PlanarRigidModel::FootJacobianDotTimesVelocity(const ExtendedVector& qe,
                                                               const ExtendedVector& dqe,
                                                               FootRole foot) const {
  const AngleTrig trig(AngleMap() * JointPart(qe));
  return LeverJdotV(trig, foot == FootRole::kStance ? stance_foot_ : swing_foot_,
                    AngleMap() * JointPart(dqe));
}

std::vector<PlanarBodyPose> PlanarRigidModel::BodyPoses(const ExtendedVector& qe,
                                                        const ExtendedVector& dqe) const {
  const PlanarVector phi = AngleMap() * JointPart(qe);
  const PlanarVector dphi = AngleMap() * JointPart(dqe);
  const AngleTrig trig(phi);
  std::vector<PlanarBodyPose> poses;
  poses.reserve(body_levers_.size());
  for (const BodyLevers& body : body_levers_) {
    PlanarBodyPose pose;
    pose.com = qe.head<2>() + LeverPoint(trig, body.com);
    pose.com_velocity = dqe.head<2>() + LeverVelocity(trig, body.com, dphi);
    pose.pitch = phi[body.angle] + body.pitch_offset;
    pose.pitch_rate = dphi[body.angle];
    poses.push_back(pose);
  }
  return poses;
}

// Both energies and the momentum sum over the bodies directly (not through the
// mass-matrix patterns), so they check the patterns independently.
double PlanarRigidModel::ExtendedKineticEnergy(const ExtendedVector& qe,
                                               const ExtendedVector& dqe) const {
  const std::vector<PlanarBodyPose> poses = BodyPoses(qe, dqe);
  double energy = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    energy += 0.5 * body_levers_[i].mass * poses[i].com_velocity.squaredNorm() +
              0.5 * body_levers_[i].inertia_yy * poses[i].pitch_rate * poses[i].pitch_rate;
  }
  const PlanarVector dq = JointPart(dqe);
  energy += 0.5 * dq.dot(rotor_mass_q_ * dq);
  return energy;
}

double PlanarRigidModel::ExtendedPotentialEnergy(const ExtendedVector& qe) const {
  const std::vector<PlanarBodyPose> poses = BodyPoses(qe, ExtendedVector::Zero());
  double energy = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    energy += body_levers_[i].mass * options_.gravity * poses[i].com.y();
  }
  return energy;
}

double PlanarRigidModel::AngularMomentum(const ExtendedVector& qe, const ExtendedVector& dqe,
                                         const Eigen::Vector2d& point) const {
  const std::vector<PlanarBodyPose> poses = BodyPoses(qe, dqe);
  double momentum = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector2d r = poses[i].com - point;
    const Eigen::Vector2d v = poses[i].com_velocity;
    // (r x m v)_y with (x, z) components: r_z v_x - r_x v_z.
    momentum += body_levers_[i].mass * (r.y() * v.x() - r.x() * v.y()) +
                body_levers_[i].inertia_yy * poses[i].pitch_rate;
  }
  // Rotors: J_m (theta_dot + N qdot_m) each; rotor_mass_q_'s theta row.
  const PlanarVector dq = JointPart(dqe);
  momentum += rotor_mass_q_.row(planar_index::kTorsoPitch).dot(dq);
  return momentum;
}

void PlanarRigidModel::ToExtended(const PlanarVector& q, const PlanarVector& dq,
                                  const Eigen::Vector2d& stance_foot, ExtendedVector* qe,
                                  ExtendedVector* dqe) const {
  const AngleTrig trig(AngleMap() * q);
  qe->head<2>() = stance_foot - LeverPoint(trig, stance_foot_);
  qe->tail<5>() = q;
  dqe->head<2>() = -LeverVelocity(trig, stance_foot_, AngleMap() * dq);
  dqe->tail<5>() = dq;
}

// ---------------------------------------------------------------------------
// Impact.

ImpactResult PlanarRigidModel::Impact(const PlanarVector& q_minus,
                                      const PlanarVector& dq_minus) const {
  ExtendedVector qe, dqe_minus;
  ToExtended(q_minus, dq_minus, Eigen::Vector2d::Zero(), &qe, &dqe_minus);
  const ExtendedDynamics dyn = Extended(qe, ExtendedVector::Zero());
  const ExtendedJacobian j = FootJacobian(qe, FootRole::kSwing);
  // M (dq+ - dq-) = J^T F, J dq+ = 0  =>  F = -(J M^-1 J^T)^-1 J dq-.
  const Eigen::LLT<ExtendedMatrix> llt(dyn.mass);
  const Eigen::Matrix<double, 7, 2> minv_jt = llt.solve(j.transpose());
  const Eigen::Matrix2d schur = j * minv_jt;
  const Eigen::Vector2d impulse = -schur.inverse() * (j * dqe_minus);
  const ExtendedVector dqe_plus = dqe_minus + minv_jt * impulse;
  ImpactResult out;
  out.q = Relabel(q_minus);
  out.dq = Relabel(JointPart(dqe_plus));
  out.impulse = impulse;
  out.lift_off_velocity = FootVelocity(qe, dqe_plus, FootRole::kStance);
  out.extended_velocity = dqe_plus;
  return out;
}

}  // namespace marlo::plants
