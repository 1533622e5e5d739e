#include "plants/tree/tree_multibody.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "plants/model/body_grouping.h"
#include "plants/model/parallelogram_loop.h"

namespace marlo::plants {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

std::string Where(const RobotDescription& robot) {
  return "robot '" + robot.name + "' (" + robot.source_file + ")";
}

Matrix3d Skew(const Vector3d& v) {
  Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

TreeMultibody::TreeMultibody(const RobotDescription& robot, const TreeMultibodyOptions& options)
    : options_(options) {
  options_.multibody.Validate();
  gravity_ = options_.multibody.gravity;
  Build(robot);
}

void TreeMultibody::Build(const RobotDescription& robot) {
  const MultibodyOptions& o = options_.multibody;
  if (robot.links.empty()) throw std::invalid_argument(Where(robot) + " has no links");
  if (!robot.loops.empty() && o.loops != LoopClosureModel::kParallelogramCouplers)
    throw std::invalid_argument("TreeMultibody: " + Where(robot) +
                                " has loops and the joint-space engine closes only parallelograms "
                                "(LoopClosureModel::kParallelogramCouplers)");
  const BodyGrouping grouping = GroupBodies(robot, o);
  const std::set<std::string>& locked = grouping.locked;
  total_mass_ = robot.total_mass();
  const auto& group_of = grouping.group_of;
  auto mobile = [&](const Joint& j) { return grouping.IsMobile(j); };
  const bool welded = o.root == RootMobility::kWelded;

  // Loops: the dependent hinges.
  std::map<std::string, std::pair<ParallelogramLoop, bool>> dependent;  // joint -> (loop, is c)
  for (const LoopClosure& loop : robot.loops) {
    for (const std::string& link : {loop.link1, loop.link2}) {
      bool exists = false;
      for (const Link& l : robot.links) exists = exists || l.name == link;
      if (!exists)
        throw std::invalid_argument(Where(robot) + ": loop '" + loop.name + "' names link '" +
                                    link + "', which does not exist");
    }
    const ParallelogramLoop p = FindParallelogramLoop(robot, loop);
    for (const std::string* name : {&p.joint_a, &p.joint_b, &p.joint_c, &p.joint_d})
      if (locked.count(*name))
        throw std::invalid_argument(Where(robot) + ": loop '" + loop.name + "': joint '" + *name +
                                    "' is locked");
    if (dependent.count(p.joint_a) || dependent.count(p.joint_b))
      throw std::invalid_argument("TreeMultibody: " + Where(robot) + ": loop '" + loop.name +
                                  "' hangs on a hinge another loop already drives");
    dependent[p.joint_c] = {p, true};
    dependent[p.joint_d] = {p, false};
  }

  // The root.
  floating_ = o.root == RootMobility::kFloating;
  const bool sagittal = o.root == RootMobility::kSagittalPlanar;
  const bool fixed_orientation = options_.root_orientation_fixed && !welded;
  std::map<std::string, int> body_of_owner;
  auto add_body = [&](Body b) {
    bodies_.push_back(b);
    return static_cast<int>(bodies_.size()) - 1;
  };
  auto set_mass = [&](Body& b, const std::string& owner) {
    const BodyMassProperties& mp = grouping.mass_of.at(owner);
    b.mass = mp.mass;
    b.first_moment = mp.first_moment;
    b.inertia = mp.inertia;
  };
  int tree_count = 0;
  if (!welded) {
    if (!(grouping.mass_of.at(robot.root_link).mass > 0))
      throw std::invalid_argument(Where(robot) + ": a moving root link '" + robot.root_link +
                                  "' needs a mass > 0");
    std::vector<Vector3d> slides;
    if (floating_ && !fixed_orientation) {
      Body b;
      b.kind = Kind::kFloating;
      b.tree_index = 0;
      tree_count = 6;
      set_mass(b, robot.root_link);
      root_body_ = add_body(b);
      root_nq_ = 7;
      root_nu_ = 6;
    } else {
      slides = floating_
                   ? std::vector<Vector3d>{Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()}
                   : std::vector<Vector3d>{Vector3d::UnitX(), Vector3d::UnitZ()};
      int parent = -1;
      for (std::size_t i = 0; i < slides.size(); ++i) {
        Body b;
        b.parent = parent;
        b.kind = Kind::kPrismatic;
        b.axis = slides[i];
        b.tree_index = tree_count++;
        parent = add_body(b);
      }
      if (sagittal && !fixed_orientation) {
        Body b;
        b.parent = parent;
        b.kind = Kind::kRevolute;
        b.axis = Vector3d::UnitY();
        b.tree_index = tree_count++;
        parent = add_body(b);
      }
      root_body_ = parent;  // the last of the chain carries the root link
      set_mass(bodies_[root_body_], robot.root_link);
      root_nq_ = root_nu_ = tree_count;
    }
    body_of_owner[robot.root_link] = root_body_;
  } else {
    body_of_owner[robot.root_link] = -1;
  }
  if (fixed_orientation) SetFixedRootOrientation(Matrix3d::Identity());

  // One body per mobile joint.
  std::map<std::string, int> body_of_joint;
  for (const Joint& joint : robot.joints) {
    if (!mobile(joint)) continue;
    const BodyGrouping::Group& parent_group = group_of.at(joint.parent);
    Body b;
    b.parent = body_of_owner.at(parent_group.owner);
    const Eigen::Isometry3d X_PJ = parent_group.X_BL * joint.origin;
    b.R_pj = X_PJ.linear();
    b.p_pj = X_PJ.translation();
    b.axis = joint.axis.normalized();
    b.kind = joint.type == Joint::Type::kPrismatic ? Kind::kPrismatic : Kind::kRevolute;
    set_mass(b, joint.child);
    if (!(b.mass > 0))
      throw std::invalid_argument(Where(robot) + ": link '" + joint.child + "' moves on joint '" +
                                  joint.name +
                                  "' but has no mass (with its fixed children): a massless "
                                  "moving body makes the mass matrix singular");
    b.tree_index = tree_count++;
    const bool ranged =
        (joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kPrismatic) &&
        joint.lower < joint.upper && o.joint_limits;
    if (ranged || joint.damping > 0)
      limits_.push_back({joint.lower, joint.upper, ranged, joint.damping, b.tree_index});
    const int index = add_body(b);
    body_of_owner[joint.child] = index;
    body_of_joint[joint.name] = index;
  }
  for (const Link& link : robot.links) {
    const BodyGrouping::Group& g = group_of.at(link.name);
    link_body_.push_back({link.name, body_of_owner.at(g.owner)});
    link_in_body_.push_back(g.X_BL);
  }
  std::vector<std::pair<int, double>> rotor_of;  // (rotor body, gear ratio)
  for (const BodyGrouping::Rotor& r : grouping.rotors) {
    Body b;
    b.parent = body_of_owner.at(r.housing);
    b.R_pj = r.X_HJ.linear();
    b.p_pj = r.X_HJ.translation();
    b.axis = r.joint->axis.normalized();
    b.kind = Kind::kRevolute;
    b.rotor = true;
    b.mass = kRotorMass;
    b.inertia = RotorInertia(r.actuator->rotor_inertia, b.axis);
    b.tree_index = tree_count++;
    rotor_of.push_back({add_body(b), r.actuator->gear_ratio});
  }
  nt_ = tree_count;

  // Independent coordinates: the root's, then the joints that are neither
  // dependent nor locked, in description order.
  int next = root_nu_;
  for (const Joint& joint : robot.joints) {
    if (!mobile(joint) || dependent.count(joint.name)) continue;
    coordinate_.push_back({joint.name, next++});
  }
  nu_ = next;
  nq_ = root_nq_ + (nu_ - root_nu_);

  // T: tree velocity rows in terms of the independent (body-axis) velocities.
  T_rows_.assign(nt_, {});
  for (int k = 0; k < root_nu_; ++k) T_rows_[k] = {{k, 1.0}};
  auto column_of = [&](const std::string& joint) {
    for (const auto& [name, index] : coordinate_)
      if (name == joint) return index;
    throw std::logic_error("TreeMultibody: no coordinate for joint '" + joint + "'");
  };
  for (const auto& [name, body] : body_of_joint) {
    const int row = bodies_[body].tree_index;
    const auto dep = dependent.find(name);
    if (dep == dependent.end()) {
      T_rows_[row] = {{column_of(name), 1.0}};
      continue;
    }
    const ParallelogramLoop& p = dep->second.first;
    const double s = dep->second.second ? p.sign_c : p.sign_d;
    const double sign = dep->second.second ? 1.0 : -1.0;  // c: s_b q_b - s_a q_a; d: the opposite
    T_rows_[row] = {{column_of(p.joint_b), s * sign * p.sign_b},
                    {column_of(p.joint_a), -s * sign * p.sign_a}};
  }
  for (std::size_t i = 0; i < grouping.rotors.size(); ++i) {
    const int joint_row = bodies_[body_of_joint.at(grouping.rotors[i].joint->name)].tree_index;
    for (const auto& [col, coef] : T_rows_[joint_row])
      T_rows_[bodies_[rotor_of[i].first].tree_index].push_back({col, coef * rotor_of[i].second});
  }

  cache_.assign(bodies_.size(), Cache{});
  qt_ = Eigen::VectorXd::Zero(nt_);
  ut_ = Eigen::VectorXd::Zero(nt_);
  u_body_ = Eigen::VectorXd::Zero(nu_);
  applied_ = Eigen::VectorXd::Zero(nu_);
  tree_force_ = Eigen::VectorXd::Zero(nt_);
  bias_tree_ = Eigen::VectorXd::Zero(nt_);
  rhs_ = Eigen::VectorXd::Zero(nu_);
  udot_body_ = Eigen::VectorXd::Zero(nu_);
  udot_ = Eigen::VectorXd::Zero(nu_);
  utdot_ = Eigen::VectorXd::Zero(nt_);
  M_tree_ = Eigen::MatrixXd::Zero(nt_, nt_);
  MT_ = Eigen::MatrixXd::Zero(nt_, nu_);
  M_ = Eigen::MatrixXd::Zero(nu_, nu_);
  // An Eigen LLT's status is unset until it has factorized something, and
  // copying the model (the plant copies its state) copies that status: start
  // from the identity's factorization so a copy never reads an unset value.
  llt_.compute(Eigen::MatrixXd::Identity(nu_, nu_));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  if (floating_ && root_nq_ == 7) q(3) = 1;
  SetState(q, Eigen::VectorXd::Zero(nu_));
}

bool TreeMultibody::IsCoordinate(const std::string& joint) const {
  for (const auto& c : coordinate_)
    if (c.first == joint) return true;
  return false;
}

int TreeMultibody::VelocityIndex(const std::string& joint) const {
  for (const auto& c : coordinate_)
    if (c.first == joint) return c.second;
  throw std::out_of_range("TreeMultibody: no coordinate named '" + joint +
                          "' (unknown, fixed, locked or closed by a loop)");
}

int TreeMultibody::PositionIndex(const std::string& joint) const {
  return root_nq_ + VelocityIndex(joint) - root_nu_;
}

int TreeMultibody::BodyOfLink(const std::string& link) const {
  for (const auto& l : link_body_)
    if (l.first == link) return l.second;
  throw std::out_of_range("TreeMultibody: no link named '" + link + "'");
}

const Eigen::Isometry3d& TreeMultibody::LinkInBody(const std::string& link) const {
  for (std::size_t i = 0; i < link_body_.size(); ++i)
    if (link_body_[i].first == link) return link_in_body_[i];
  throw std::out_of_range("TreeMultibody: no link named '" + link + "'");
}

Eigen::Vector3d TreeMultibody::BodyCenterOfMass(int body) const {
  const Body& b = bodies_[body];
  return b.mass > 0 ? Vector3d(b.first_moment / b.mass) : Vector3d::Zero();
}

void TreeMultibody::SetFixedRootOrientation(const Eigen::Matrix3d& world_from_root) {
  if (!options_.root_orientation_fixed || root_body_ < 0)
    throw std::logic_error(
        "TreeMultibody::SetFixedRootOrientation: the root's orientation is free");
  q_last_.resize(0);  // the kinematics change with it
  mass_valid_ = false;
  // The root link rides on the chain's last slide, which is along world z:
  // its frame is the held orientation and the slide keeps its direction.
  Body& b = bodies_[root_body_];
  b.R_pj = world_from_root;
  b.axis = world_from_root.transpose() * Vector3d::UnitZ();
}

void TreeMultibody::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  applied_.setZero();
  for (Cache& c : cache_) c.external = Spatial{};
  // The same state again (an engine reads its state before and after it
  // steps): the kinematics stand, and the mass matrix with them.
  if (q_last_.size() == q.size() && u_last_.size() == u.size() && q == q_last_ && u == u_last_)
    return;
  if (!(q_last_.size() == q.size() && q == q_last_)) mass_valid_ = false;
  q_last_ = q;
  u_last_ = u;
  // Tree coordinates from the independent ones.
  u_body_ = u;
  if (floating_ && root_nq_ == 7) {
    const Eigen::Quaterniond quat(q(3), q(4), q(5), q(6));
    const Matrix3d R = quat.toRotationMatrix();
    u_body_.segment<3>(0) = R.transpose() * u.segment<3>(0);
    u_body_.segment<3>(3) = R.transpose() * u.segment<3>(3);
    Cache& c = cache_[root_body_];
    c.R = R;
    c.p = q.segment<3>(0);
    c.E = R.transpose();
    c.r = c.p;
    c.velocity.w = u_body_.segment<3>(0);
    c.velocity.v = u_body_.segment<3>(3);
  }
  for (int row = (floating_ && root_nq_ == 7) ? 6 : 0; row < nt_; ++row) {
    double qv = 0, uv = 0;
    for (const auto& [col, coef] : T_rows_[row]) {
      uv += coef * u_body_(col);
      qv += coef * q(col < root_nu_ ? col : root_nq_ + col - root_nu_);
    }
    qt_(row) = qv;
    ut_(row) = uv;
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    Cache& c = cache_[i];
    if (b.kind == Kind::kFloating) continue;
    const double qi = b.rotor ? 0.0 : qt_(b.tree_index);
    const double qd = ut_(b.tree_index);
    Matrix3d R_pb;  // body in parent
    if (b.kind == Kind::kRevolute) {
      R_pb = b.R_pj * Eigen::AngleAxisd(qi, b.axis).toRotationMatrix();
      c.r = b.p_pj;
    } else {
      R_pb = b.R_pj;
      c.r = b.p_pj + b.R_pj * (b.axis * qi);
    }
    c.E = R_pb.transpose();
    Spatial vp;
    if (b.parent >= 0) {
      const Cache& p = cache_[b.parent];
      c.R = p.R * R_pb;
      c.p = p.p + p.R * c.r;
      vp = p.velocity;
    } else {
      c.R = R_pb;
      c.p = c.r;
    }
    c.velocity.w = c.E * vp.w;
    c.velocity.v = c.E * (vp.v - c.r.cross(vp.w));
    if (b.kind == Kind::kRevolute)
      c.velocity.w += b.axis * qd;
    else
      c.velocity.v += b.axis * qd;
  }
}

Eigen::Vector3d TreeMultibody::PointPosition(int body, const Eigen::Vector3d& station) const {
  const Cache& c = cache_[body];
  return c.p + c.R * station;
}

Eigen::Vector3d TreeMultibody::PointVelocity(int body, const Eigen::Vector3d& station) const {
  const Cache& c = cache_[body];
  return c.R * (c.velocity.v + c.velocity.w.cross(station));
}

Eigen::Vector3d TreeMultibody::AngularVelocity(int body) const {
  return cache_[body].R * cache_[body].velocity.w;
}

Eigen::Vector3d TreeMultibody::PointAcceleration(int body, const Eigen::Vector3d& station) const {
  const Cache& c = cache_[body];
  const Vector3d v_point = c.velocity.v + c.velocity.w.cross(station);
  return c.R * (c.acceleration.v + c.acceleration.w.cross(station) + c.velocity.w.cross(v_point));
}

Eigen::Vector3d TreeMultibody::CenterOfMass() const {
  Vector3d sum = Vector3d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    sum += bodies_[i].mass * cache_[i].p + cache_[i].R * bodies_[i].first_moment;
    mass += bodies_[i].mass;
  }
  return sum / mass;
}

Eigen::Vector3d TreeMultibody::CenterOfMassVelocity() const {
  Vector3d sum = Vector3d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Cache& c = cache_[i];
    // m v_com = m v_origin + w x h, body axes.
    sum += c.R * (bodies_[i].mass * c.velocity.v + c.velocity.w.cross(bodies_[i].first_moment));
    mass += bodies_[i].mass;
  }
  return sum / mass;
}

double TreeMultibody::KineticEnergy() const {
  double twice = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    const Spatial& v = cache_[i].velocity;
    twice += v.w.dot(b.inertia * v.w + b.first_moment.cross(v.v)) +
             v.v.dot(b.mass * v.v - b.first_moment.cross(v.w));
  }
  return twice / 2;
}

double TreeMultibody::PotentialEnergy() const {
  double energy = 0;
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    energy += gravity_ *
              (bodies_[i].mass * cache_[i].p.z() + (cache_[i].R * bodies_[i].first_moment).z());
  const double k = options_.multibody.joint_limit_stiffness;
  for (const Limit& l : limits_) {
    if (!l.has_range) continue;
    const double q = qt_(l.tree_index);
    const double x = q > l.upper ? q - l.upper : (q < l.lower ? q - l.lower : 0.0);
    energy += 0.5 * k * x * x;
  }
  return energy;
}

void TreeMultibody::AddBodyForce(int body, const Eigen::Vector3d& point,
                                 const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  Cache& c = cache_[body];
  c.external.v += c.R.transpose() * force;
  c.external.w += c.R.transpose() * (torque + (point - c.p).cross(force));
}

void TreeMultibody::PositionDerivative(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                       Eigen::VectorXd* qdot) const {
  qdot->resize(nq_);
  if (floating_ && root_nq_ == 7) {
    qdot->segment<3>(0) = u.segment<3>(3);
    // d/dt quat = 1/2 (0, w) * quat, w in world axes.
    const Eigen::Quaterniond quat(q(3), q(4), q(5), q(6));
    const Eigen::Quaterniond w(0, u(0), u(1), u(2));
    const Eigen::Quaterniond d = w * quat;
    (*qdot)(3) = 0.5 * d.w();
    (*qdot)(4) = 0.5 * d.x();
    (*qdot)(5) = 0.5 * d.y();
    (*qdot)(6) = 0.5 * d.z();
    qdot->tail(nq_ - 7) = u.tail(nu_ - 6);
  } else {
    *qdot = u;
  }
}

// Accelerations of every body from the parent's, a = X a_parent + S qdd +
// v x (S qd); the world's is `a0`.
void TreeMultibody::ForwardPass(bool with_gravity, const Eigen::VectorXd* tree_acceleration) {
  Spatial a0;
  if (with_gravity) a0.v = Vector3d(0, 0, gravity_);  // the world accelerates up: weight
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    Cache& c = cache_[i];
    const Spatial& ap = b.parent >= 0 ? cache_[b.parent].acceleration : a0;
    if (b.kind == Kind::kFloating) {
      c.acceleration.w = c.E * ap.w;
      c.acceleration.v = c.E * ap.v;
      if (tree_acceleration) {
        c.acceleration.w += tree_acceleration->segment<3>(b.tree_index);
        c.acceleration.v += tree_acceleration->segment<3>(b.tree_index + 3);
      }
      continue;
    }
    const double qd = ut_(b.tree_index);
    const double qdd = tree_acceleration ? (*tree_acceleration)(b.tree_index) : 0.0;
    c.acceleration.w = c.E * ap.w;
    c.acceleration.v = c.E * (ap.v - c.r.cross(ap.w));
    const Vector3d& w = c.velocity.w;
    const Vector3d& v = c.velocity.v;
    if (b.kind == Kind::kRevolute) {
      // v x (a qd, 0) = (w x a qd, v x a qd)
      c.acceleration.w += b.axis * qdd + w.cross(b.axis) * qd;
      c.acceleration.v += v.cross(b.axis) * qd;
    } else {
      c.acceleration.v += b.axis * qdd + w.cross(b.axis) * qd;
    }
  }
}

// Recursive Newton-Euler with zero joint accelerations: the tree's
// C(q, u) u + g(q) - (applied body forces), into bias_tree_.
void TreeMultibody::Bias() {
  ForwardPass(true, nullptr);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    Cache& c = cache_[i];
    const Spatial& a = c.acceleration;
    const Spatial& v = c.velocity;
    // I a
    Spatial f{b.inertia * a.w + b.first_moment.cross(a.v),
              b.mass * a.v - b.first_moment.cross(a.w)};
    // v x* (I v): (w x n + v x f, w x f)
    const Vector3d n_v = b.inertia * v.w + b.first_moment.cross(v.v);
    const Vector3d f_v = b.mass * v.v - b.first_moment.cross(v.w);
    f.w += v.w.cross(n_v) + v.v.cross(f_v) - c.external.w;
    f.v += v.w.cross(f_v) - c.external.v;
    c.force = f;
  }
  for (int i = static_cast<int>(bodies_.size()) - 1; i >= 0; --i) {
    const Body& b = bodies_[i];
    Cache& c = cache_[i];
    if (b.kind == Kind::kFloating) {
      bias_tree_.segment<3>(b.tree_index) = c.force.w;
      bias_tree_.segment<3>(b.tree_index + 3) = c.force.v;
    } else {
      bias_tree_(b.tree_index) =
          b.kind == Kind::kRevolute ? b.axis.dot(c.force.w) : b.axis.dot(c.force.v);
    }
    if (b.parent >= 0) {
      Cache& p = cache_[b.parent];
      const Vector3d f = c.E.transpose() * c.force.v;
      p.force.v += f;
      p.force.w += c.E.transpose() * c.force.w + c.r.cross(f);
    }
  }
}

// Composite rigid-body inertias (body axes, about the body origin).
void TreeMultibody::CompositeInertia() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    cache_[i].m = bodies_[i].mass;
    cache_[i].h = bodies_[i].first_moment;
    cache_[i].I = bodies_[i].inertia;
  }
  for (int i = static_cast<int>(bodies_.size()) - 1; i >= 0; --i) {
    const int parent = bodies_[i].parent;
    if (parent < 0) continue;
    const Cache& c = cache_[i];
    Cache& p = cache_[parent];
    const Matrix3d Et = c.E.transpose();  // parent from body
    const Vector3d h = Et * c.h;
    const Vector3d& r = c.r;
    p.I += Et * c.I * c.E + c.m * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose()) +
           2 * r.dot(h) * Matrix3d::Identity() - r * h.transpose() - h * r.transpose();
    p.h += h + c.m * r;
    p.m += c.m;
  }
}

const Eigen::MatrixXd& TreeMultibody::MassMatrix() {
  if (mass_valid_) return M_;
  CompositeInertia();
  M_tree_.setZero();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    const Cache& c = cache_[i];
    if (b.kind == Kind::kFloating) {
      // The 6x6 spatial inertia: [I, h x; -h x, m 1] (moment rows first).
      Eigen::Matrix<double, 6, 6> I6;
      I6.topLeftCorner<3, 3>() = c.I;
      I6.topRightCorner<3, 3>() = Skew(c.h);
      I6.bottomLeftCorner<3, 3>() = -Skew(c.h);
      I6.bottomRightCorner<3, 3>() = c.m * Matrix3d::Identity();
      M_tree_.block<6, 6>(b.tree_index, b.tree_index) = I6;
      continue;
    }
    // F = I^c S, then carried to each ancestor.
    Spatial F;
    if (b.kind == Kind::kRevolute) {
      F.w = c.I * b.axis;
      F.v = -c.h.cross(b.axis);
    } else {
      F.w = c.h.cross(b.axis);
      F.v = c.m * b.axis;
    }
    const int row = b.tree_index;
    M_tree_(row, row) = b.kind == Kind::kRevolute ? b.axis.dot(F.w) : b.axis.dot(F.v);
    int j = static_cast<int>(i);
    while (bodies_[j].parent >= 0) {
      const Cache& cj = cache_[j];
      const Vector3d f = cj.E.transpose() * F.v;
      F.w = cj.E.transpose() * F.w + cj.r.cross(f);
      F.v = f;
      j = bodies_[j].parent;
      const Body& bj = bodies_[j];
      if (bj.kind == Kind::kFloating) {
        M_tree_.block<3, 1>(bj.tree_index, row) = F.w;
        M_tree_.block<3, 1>(bj.tree_index + 3, row) = F.v;
        M_tree_.block<1, 3>(row, bj.tree_index) = F.w.transpose();
        M_tree_.block<1, 3>(row, bj.tree_index + 3) = F.v.transpose();
      } else {
        const double value = bj.kind == Kind::kRevolute ? bj.axis.dot(F.w) : bj.axis.dot(F.v);
        M_tree_(bj.tree_index, row) = value;
        M_tree_(row, bj.tree_index) = value;
      }
    }
  }
  // M = T^T M_tree T over T's sparse rows.
  MT_.setZero();
  for (int j = 0; j < nt_; ++j)
    for (const auto& [col, coef] : T_rows_[j]) MT_.col(col) += coef * M_tree_.col(j);
  M_.setZero();
  for (int j = 0; j < nt_; ++j)
    for (const auto& [col, coef] : T_rows_[j]) M_.row(col) += coef * MT_.row(j);
  llt_.compute(M_);
  mass_valid_ = true;
  return M_;
}

const Eigen::VectorXd& TreeMultibody::Accelerations() {
  // Joint limits and damping, on the tree coordinates.
  tree_force_.setZero();
  const double k = options_.multibody.joint_limit_stiffness;
  const double d = options_.multibody.joint_limit_dissipation;
  for (const Limit& l : limits_) {
    const double q = qt_(l.tree_index), qd = ut_(l.tree_index);
    double f = -l.damping * qd;
    if (l.has_range) {
      if (q > l.upper)
        f += std::min(0.0, -k * (q - l.upper) * (1 + d * qd));
      else if (q < l.lower)
        f += std::max(0.0, -k * (q - l.lower) * (1 - d * qd));
    }
    tree_force_(l.tree_index) = f;
  }
  Bias();
  tree_force_ -= bias_tree_;
  rhs_.setZero();
  for (int j = 0; j < nt_; ++j)
    for (const auto& [col, coef] : T_rows_[j]) rhs_(col) += coef * tree_force_(j);
  const bool quaternion_root = floating_ && root_nq_ == 7;
  if (quaternion_root) {
    // Generalized forces on the world-axis root rates, in body axes.
    const Matrix3d Rt = cache_[root_body_].E;
    rhs_.segment<3>(0) += Rt * applied_.segment<3>(0);
    rhs_.segment<3>(3) += Rt * applied_.segment<3>(3);
    rhs_.tail(nu_ - 6) += applied_.tail(nu_ - 6);
  } else {
    rhs_ += applied_;
  }
  MassMatrix();  // and its factorization, kept while q stays
  udot_body_ = llt_.solve(rhs_);
  utdot_.setZero();
  for (int j = 0; j < nt_; ++j)
    for (const auto& [col, coef] : T_rows_[j]) utdot_(j) += coef * udot_body_(col);
  ForwardPass(false, &utdot_);
  udot_ = udot_body_;
  if (quaternion_root) {
    const Cache& c = cache_[root_body_];
    udot_.segment<3>(0) = c.R * udot_body_.segment<3>(0);
    udot_.segment<3>(3) = c.R * (udot_body_.segment<3>(3) + c.velocity.w.cross(c.velocity.v));
  }
  return udot_;
}

}  // namespace marlo::plants
