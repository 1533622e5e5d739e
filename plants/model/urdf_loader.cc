#include "plants/model/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace marlo::plants {
namespace {

using tinyxml2::XMLElement;

// "<link name="upper"> (line 12)": how messages name an element.
std::string Describe(const XMLElement& element) {
  std::string text = "<" + std::string(element.Name());
  if (const char* name = element.Attribute("name")) text += " name=\"" + std::string(name) + "\"";
  return text + "> (line " + std::to_string(element.GetLineNum()) + ")";
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string FormatVector(const Eigen::Vector3d& v) {
  return "(" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " + FormatNumber(v.z()) + ")";
}

// Carries the source name so that every message starts with it.
class ErrorContext {
 public:
  explicit ErrorContext(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw UrdfError(source_ + ": " + where + ": " + what);
  }
  [[noreturn]] void Fail(const XMLElement& element, const std::string& what) const {
    Fail(Describe(element), what);
  }

 private:
  std::string source_;
};

// --- Attribute parsing for the extension elements (urdfdom parses the rest). ---

const char* RequiredAttribute(const ErrorContext& context, const XMLElement& element,
                              const char* attribute) {
  const char* value = element.Attribute(attribute);
  if (value == nullptr) context.Fail(element, std::string("missing attribute '") + attribute + "'");
  return value;
}

// Strict: the whole text must be one finite number ("1.5x" or "nan" is an error).
std::optional<double> ParseFiniteNumber(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return std::nullopt;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

double NumberAttribute(const ErrorContext& context, const XMLElement& element,
                       const char* attribute, std::optional<double> default_value) {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) {
    if (default_value) return *default_value;
    context.Fail(element, std::string("missing attribute '") + attribute + "'");
  }
  const std::optional<double> value = ParseFiniteNumber(text);
  if (!value) {
    context.Fail(element, std::string("attribute '") + attribute +
                              "': expected a finite number, found \"" + text + "\"");
  }
  return *value;
}

Eigen::Vector3d VectorAttribute(const ErrorContext& context, const XMLElement& element,
                                const char* attribute,
                                std::optional<Eigen::Vector3d> default_value) {
  const char* text = element.Attribute(attribute);
  if (text == nullptr) {
    if (default_value) return *default_value;
    context.Fail(element, std::string("missing attribute '") + attribute + "'");
  }
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  Eigen::Vector3d result;
  bool ok = words.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const std::optional<double> value = ParseFiniteNumber(words[i]);
    ok = value.has_value();
    if (ok) result[static_cast<Eigen::Index>(i)] = *value;
  }
  if (!ok) {
    context.Fail(element, std::string("attribute '") + attribute +
                              "': expected three finite numbers, found \"" + text + "\"");
  }
  return result;
}

// Typos in optional attributes ("gear-ratio") would otherwise be silently
// replaced by defaults.
void RejectUnknownAttributes(const ErrorContext& context, const XMLElement& element,
                             std::initializer_list<const char*> allowed) {
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* name) {
      return std::string(name) == a->Name();
    });
    if (!known) {
      std::string list;
      for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
      context.Fail(element,
                   std::string("unknown attribute '") + a->Name() + "' (expected: " + list + ")");
    }
  }
}

void RejectUnknownChildren(const ErrorContext& context, const XMLElement& element,
                           std::initializer_list<const char*> allowed) {
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* name) {
      return std::string(name) == child->Name();
    });
    if (!known) {
      std::string list;
      for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
      context.Fail(element, "unknown child element <" + std::string(child->Name()) +
                                "> (expected: " + (list.empty() ? "none" : list) + ")");
    }
  }
}

const XMLElement& RequiredChild(const ErrorContext& context, const XMLElement& element,
                                const char* child_name) {
  const XMLElement* child = element.FirstChildElement(child_name);
  if (child == nullptr)
    context.Fail(element, std::string("missing child element <") + child_name + ">");
  if (child->NextSiblingElement(child_name) != nullptr) {
    context.Fail(element, std::string("more than one <") + child_name + "> element");
  }
  return *child;
}

Eigen::Vector3d UnitAxis(const ErrorContext& context, const XMLElement& element,
                         const Eigen::Vector3d& axis) {
  if (axis.norm() < 1e-12)
    context.Fail(element, "axis must be non-zero, found " + FormatVector(axis));
  return axis.normalized();
}

// --- The tree, checked on the XML before urdfdom sees it, for messages that
// name the offending element (urdfdom logs and returns null). ---

struct TreeElements {
  const XMLElement* robot = nullptr;
  std::vector<const XMLElement*> links;   // file order
  std::vector<const XMLElement*> joints;  // file order
  std::map<std::string, const XMLElement*> link_by_name;
  std::map<std::string, const XMLElement*> joint_by_name;
  std::map<std::string, std::string> parent_of_joint, child_of_joint;
  std::string root;
};

std::string LinkReference(const ErrorContext& context, const XMLElement& joint, const char* role) {
  const XMLElement& reference = RequiredChild(context, joint, role);
  return RequiredAttribute(context, reference, "link");
}

TreeElements CheckTree(const ErrorContext& context, const XMLElement& robot) {
  TreeElements tree;
  tree.robot = &robot;
  for (const XMLElement* e = robot.FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const std::string name = RequiredAttribute(context, *e, "name");
    if (auto [it, inserted] = tree.link_by_name.emplace(name, e); !inserted) {
      context.Fail(*e, "duplicate link name '" + name + "' (first defined at line " +
                           std::to_string(it->second->GetLineNum()) + ")");
    }
    tree.links.push_back(e);
  }
  if (tree.links.empty()) context.Fail(robot, "no <link> element: a robot needs at least one link");

  std::map<std::string, std::string> parent_joint_of_link;
  for (const XMLElement* e = robot.FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const std::string name = RequiredAttribute(context, *e, "name");
    if (auto [it, inserted] = tree.joint_by_name.emplace(name, e); !inserted) {
      context.Fail(*e, "duplicate joint name '" + name + "' (first defined at line " +
                           std::to_string(it->second->GetLineNum()) + ")");
    }
    const std::string parent = LinkReference(context, *e, "parent");
    const std::string child = LinkReference(context, *e, "child");
    for (const auto& [role, link] : {std::pair{"parent", parent}, std::pair{"child", child}}) {
      if (!tree.link_by_name.count(link)) {
        context.Fail(*e,
                     std::string("<") + role + "> names link '" + link + "', which is not defined");
      }
    }
    if (parent == child) context.Fail(*e, "parent and child are the same link '" + child + "'");
    if (auto [it, inserted] = parent_joint_of_link.emplace(child, name); !inserted) {
      context.Fail(*e, "link '" + child + "' is already the child of joint '" + it->second +
                           "': a link can have only one parent joint (the links must form a tree)");
    }
    tree.parent_of_joint[name] = parent;
    tree.child_of_joint[name] = child;
    tree.joints.push_back(e);
  }

  std::vector<std::string> roots;
  for (const XMLElement* e : tree.links) {
    const std::string name = e->Attribute("name");
    if (!parent_joint_of_link.count(name)) roots.push_back(name);
  }
  if (roots.empty()) {
    context.Fail(robot,
                 "no root link: every link is the child of a joint, so the joints form a cycle");
  }
  if (roots.size() > 1) {
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
    context.Fail(robot, "more than one root link (" + list +
                            "): the links must form one tree connected by joints");
  }
  tree.root = roots.front();
  // Every link reachable from the root. Checked here, before urdfdom sees the
  // file: a cycle of joints apart from the root makes urdfdom's links own
  // each other (shared pointers in a ring), which it never frees.
  std::set<std::string> reached{tree.root};
  for (std::vector<std::string> frontier{tree.root}; !frontier.empty();) {
    const std::string link = frontier.back();
    frontier.pop_back();
    for (const XMLElement* joint : tree.joints) {
      const std::string name = joint->Attribute("name");
      if (tree.parent_of_joint.at(name) == link &&
          reached.insert(tree.child_of_joint.at(name)).second)
        frontier.push_back(tree.child_of_joint.at(name));
    }
  }
  if (reached.size() != tree.links.size()) {
    std::string list;
    for (const XMLElement* e : tree.links) {
      const std::string name = e->Attribute("name");
      if (!reached.count(name)) list += (list.empty() ? "'" : ", '") + name + "'";
    }
    context.Fail(robot, "links " + list + " are not connected to the root link '" + tree.root +
                            "' (their joints form a cycle)");
  }
  return tree;
}

// --- urdfdom ---

// urdfdom reports problems through console_bridge and returns null; collect
// the messages to put them into the exception.
class MessageCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(text);
  }
  const std::vector<std::string>& messages() const { return messages_; }
  std::string Joined() const {
    std::string all;
    for (const std::string& m : messages_) all += (all.empty() ? "" : "; ") + m;
    return all;
  }

 private:
  std::vector<std::string> messages_;
};

struct UrdfdomResult {
  urdf::ModelInterfaceSharedPtr model;
  // What urdfdom logged while still returning a model: it drops a bad
  // <inertial> number to a zeroed inertial, logging the number and then
  // "Could not parse inertial element for Link [NAME]".
  std::map<std::string, std::string> inertial_error_of_link;
  std::vector<std::string> other_messages;
};

UrdfdomResult ParseWithUrdfdom(const ErrorContext& context, const std::string& text) {
  // console_bridge's handler is process-global.
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  MessageCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    exception_text = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string what = collector.Joined();
    if (!exception_text.empty()) what += (what.empty() ? "" : "; ") + exception_text;
    context.Fail("URDF parser", what.empty() ? "the file is not a valid URDF" : what);
  }
  UrdfdomResult result;
  result.model = model;
  const std::string inertial_marker = "Could not parse inertial element for Link [";
  std::string pending;
  for (const std::string& message : collector.messages()) {
    pending += (pending.empty() ? "" : "; ") + message;
    const std::size_t at = message.find(inertial_marker);
    const std::size_t end = message.rfind(']');
    if (at != std::string::npos && end != std::string::npos && end > at) {
      const std::size_t begin = at + inertial_marker.size();
      result.inertial_error_of_link[message.substr(begin, end - begin)] = pending;
      pending.clear();
    }
  }
  if (!pending.empty()) result.other_messages.push_back(pending);
  return result;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

// A zero mass with an all-zero inertia: a massless frame (tool0, a foot
// frame), the same as a link without <inertial>.
bool IsMassless(const urdf::Inertial& in) {
  return in.mass == 0 && in.ixx == 0 && in.iyy == 0 && in.izz == 0 && in.ixy == 0 && in.ixz == 0 &&
         in.iyz == 0;
}

Inertial ConvertInertial(const ErrorContext& context, const XMLElement& link_element,
                         const urdf::Inertial& in) {
  const std::string where = Describe(link_element) + " <inertial>";
  if (!std::isfinite(in.mass) || in.mass <= 0) {
    context.Fail(where, "mass must be > 0, found " + FormatNumber(in.mass));
  }
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!inertia.allFinite()) context.Fail(where, "inertia has a non-finite element");
  // The six URDF numbers give a symmetric matrix by construction; what can be
  // wrong is definiteness and the triangle inequality of a real body
  // (each principal moment at most the sum of the other two).
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (moments.minCoeff() <= 0) {
    context.Fail(where, "inertia is not positive definite: principal moments " +
                            FormatVector(moments) + " kg m^2, expected all > 0");
  }
  // Eigenvalues come sorted ascending. A thin rod sits exactly on the
  // boundary, so allow round-off.
  const double slack = 1e-9 * moments[2];
  if (moments[0] + moments[1] < moments[2] - slack) {
    context.Fail(where, "inertia violates the triangle inequality: principal moments " +
                            FormatVector(moments) + " kg m^2, but " + FormatNumber(moments[0]) +
                            " + " + FormatNumber(moments[1]) + " < " + FormatNumber(moments[2]));
  }
  Inertial result;
  result.mass = in.mass;
  const Eigen::Isometry3d origin = ToIsometry(in.origin);
  result.com = origin.translation();
  result.inertia_about_com = origin.linear() * inertia * origin.linear().transpose();
  return result;
}

// Mesh look-up: the URDF's folder for relative names, the package path for
// package:// names.
struct MeshSearch {
  std::filesystem::path base_dir;
  std::vector<std::filesystem::path> package_path;
};

std::vector<std::filesystem::path> PackagePath(const UrdfLoadOptions& options) {
  std::vector<std::filesystem::path> folders = options.package_path;
  if (const char* ros = std::getenv("ROS_PACKAGE_PATH"); ros != nullptr) {
    std::string entries = ros;
    for (std::size_t begin = 0; begin <= entries.size();) {
      const std::size_t end = std::min(entries.find(':', begin), entries.size());
      if (end > begin) folders.emplace_back(entries.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  return folders;
}

// The resolved mesh, or nullopt with `why` saying where it was looked for.
std::optional<std::filesystem::path> ResolveMeshPath(const std::string& file_name,
                                                     const MeshSearch& search, std::string& why) {
  namespace fs = std::filesystem;
  std::error_code error;
  std::string name = file_name;
  const std::string file_scheme = "file://";
  const std::string package_scheme = "package://";
  if (name.rfind(file_scheme, 0) == 0) name = name.substr(file_scheme.size());
  if (name.rfind(package_scheme, 0) == 0) {
    const std::string rest = name.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::string tried;
    for (const fs::path& folder : search.package_path) {
      std::vector<fs::path> candidates{folder / package / inside};
      if (folder.filename() == package ||
          (folder.filename().empty() && folder.parent_path().filename() == package))
        candidates.push_back(folder / inside);
      for (const fs::path& candidate : candidates) {
        const fs::path path = fs::absolute(candidate).lexically_normal();
        if (fs::is_regular_file(path, error)) return path;
        tried += (tried.empty() ? "" : ", ") + path.string();
      }
    }
    why = search.package_path.empty()
              ? "no package path to look in (ROS_PACKAGE_PATH, or the package path option)"
              : "not found as " + tried;
    return std::nullopt;
  }
  if (name.find("://") != std::string::npos) {
    why = "only plain paths, file:// and package:// are looked up";
    return std::nullopt;
  }
  fs::path path(name);
  if (path.is_relative()) path = fs::absolute(search.base_dir / path);
  path = path.lexically_normal();
  if (fs::is_regular_file(path, error)) return path;
  why = "no such file " + path.string();
  return std::nullopt;
}

std::vector<VisualShape> ConvertVisuals(const urdf::Link& link, const MeshSearch& search,
                                        std::vector<std::string>& warnings) {
  std::vector<VisualShape> shapes;
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    VisualShape shape;
    shape.origin = ToIsometry(visual->origin);
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    switch (visual->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*visual->geometry);
        shape.kind = VisualShape::Kind::kBox;
        shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual->geometry);
        shape.kind = VisualShape::Kind::kCylinder;
        shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(*visual->geometry);
        shape.kind = VisualShape::Kind::kSphere;
        shape.size = Eigen::Vector3d(sphere.radius, 0, 0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
        shape.kind = VisualShape::Kind::kMesh;
        shape.size = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        std::string why;
        if (const auto path = ResolveMeshPath(mesh.filename, search, why)) {
          shape.mesh_file = path->string();
        } else {
          shape.mesh_file = mesh.filename;
          shape.mesh_missing = true;
          warnings.push_back("link '" + link.name + "': visual mesh \"" + mesh.filename +
                             "\" not found (" + why +
                             "); the dynamics do not need it, rendering draws a placeholder");
        }
        break;
      }
    }
    shapes.push_back(shape);
  }
  return shapes;
}

Joint ConvertJoint(const ErrorContext& context, const XMLElement& joint_element,
                   const urdf::Joint& in) {
  Joint joint;
  joint.name = in.name;
  joint.parent = in.parent_link_name;
  joint.child = in.child_link_name;
  joint.origin = ToIsometry(in.parent_to_joint_origin_transform);
  switch (in.type) {
    case urdf::Joint::REVOLUTE:
      joint.type = Joint::Type::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = Joint::Type::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.type = Joint::Type::kPrismatic;
      break;
    case urdf::Joint::FIXED:
      joint.type = Joint::Type::kFixed;
      break;
    case urdf::Joint::FLOATING:
      joint.type = Joint::Type::kFloating;
      break;
    case urdf::Joint::PLANAR:
      joint.type = Joint::Type::kPlanar;
      break;
    default:
      context.Fail(joint_element,
                   "unknown joint type (expected revolute, continuous, prismatic, fixed, floating "
                   "or planar)");
  }
  const Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
  const bool has_axis = joint.type == Joint::Type::kRevolute ||
                        joint.type == Joint::Type::kContinuous ||
                        joint.type == Joint::Type::kPrismatic || joint.type == Joint::Type::kPlanar;
  joint.axis = has_axis ? UnitAxis(context, joint_element, axis) : Eigen::Vector3d::UnitX();
  if (in.limits) {
    joint.lower = in.limits->lower;
    joint.upper = in.limits->upper;
    joint.effort = in.limits->effort;
    joint.velocity = in.limits->velocity;
    const bool bounded =
        joint.type == Joint::Type::kRevolute || joint.type == Joint::Type::kPrismatic;
    if (bounded && !(joint.lower <= joint.upper)) {
      context.Fail(Describe(joint_element) + " <limit>",
                   "lower must be <= upper, found lower " + FormatNumber(joint.lower) +
                       " > upper " + FormatNumber(joint.upper));
    }
    if (joint.effort < 0 || joint.velocity < 0) {
      context.Fail(Describe(joint_element) + " <limit>",
                   "effort and velocity must be >= 0 (0 = no limit), found effort " +
                       FormatNumber(joint.effort) + ", velocity " + FormatNumber(joint.velocity));
    }
  }
  if (in.dynamics) {
    joint.damping = in.dynamics->damping;
    joint.friction = in.dynamics->friction;
    if (!(joint.damping >= 0) || !std::isfinite(joint.damping)) {
      context.Fail(Describe(joint_element) + " <dynamics>",
                   "damping must be a finite number >= 0, found " + FormatNumber(joint.damping));
    }
    // Neither engine models Coulomb joint friction; ignoring it would
    // simulate a different robot without a word.
    if (joint.friction != 0) {
      context.Fail(Describe(joint_element) + " <dynamics>",
                   "friction " + FormatNumber(joint.friction) +
                       " is not modelled (joint Coulomb friction; damping is): set it to 0 or "
                       "remove it");
    }
  }
  return joint;
}

// --- The extension elements. ---

template <typename Element>
void CheckUniqueName(const ErrorContext& context, const XMLElement& element,
                     const std::vector<Element>& existing, const std::string& name) {
  for (const Element& e : existing) {
    if (e.name == name) context.Fail(element, "duplicate name '" + name + "'");
  }
}

void CheckLinkExists(const ErrorContext& context, const XMLElement& element,
                     const TreeElements& tree, const std::string& link, const std::string& role) {
  if (!tree.link_by_name.count(link)) {
    context.Fail(element, role + " names link '" + link + "', which is not defined");
  }
}

LoopClosure ParseLoop(const ErrorContext& context, const XMLElement& element,
                      const TreeElements& tree) {
  RejectUnknownAttributes(context, element, {"name"});
  RejectUnknownChildren(context, element, {"link1", "link2", "axis"});
  LoopClosure loop;
  loop.name = RequiredAttribute(context, element, "name");
  const XMLElement& first = RequiredChild(context, element, "link1");
  const XMLElement& second = RequiredChild(context, element, "link2");
  const XMLElement& axis = RequiredChild(context, element, "axis");
  for (const XMLElement* end : {&first, &second}) {
    RejectUnknownAttributes(context, *end, {"link", "xyz"});
  }
  RejectUnknownAttributes(context, axis, {"xyz"});
  loop.link1 = RequiredAttribute(context, first, "link");
  loop.link2 = RequiredAttribute(context, second, "link");
  CheckLinkExists(context, element, tree, loop.link1, "<link1>");
  CheckLinkExists(context, element, tree, loop.link2, "<link2>");
  if (loop.link1 == loop.link2) {
    context.Fail(element, "<link1> and <link2> are the same link '" + loop.link1 + "'");
  }
  loop.point1 = VectorAttribute(context, first, "xyz", Eigen::Vector3d::Zero());
  loop.point2 = VectorAttribute(context, second, "xyz", Eigen::Vector3d::Zero());
  loop.axis = UnitAxis(context, axis, VectorAttribute(context, axis, "xyz", std::nullopt));
  return loop;
}

Actuator ParseActuator(const ErrorContext& context, const XMLElement& element,
                       const std::vector<Joint>& joints) {
  RejectUnknownAttributes(context, element,
                          {"name", "joint", "gear_ratio", "rotor_inertia", "motor_torque_limit"});
  RejectUnknownChildren(context, element, {});
  Actuator actuator;
  actuator.name = RequiredAttribute(context, element, "name");
  actuator.joint = RequiredAttribute(context, element, "joint");
  const auto joint = std::find_if(joints.begin(), joints.end(),
                                  [&](const Joint& j) { return j.name == actuator.joint; });
  if (joint == joints.end()) {
    context.Fail(element, "names joint '" + actuator.joint + "', which is not defined");
  }
  if (joint->type != Joint::Type::kRevolute && joint->type != Joint::Type::kContinuous &&
      joint->type != Joint::Type::kPrismatic) {
    context.Fail(element,
                 "joint '" + actuator.joint +
                     "' cannot be driven: expected a revolute, continuous or prismatic joint");
  }
  actuator.gear_ratio = NumberAttribute(context, element, "gear_ratio", 1.0);
  actuator.rotor_inertia = NumberAttribute(context, element, "rotor_inertia", 0.0);
  actuator.motor_torque_limit = NumberAttribute(context, element, "motor_torque_limit", 0.0);
  if (actuator.gear_ratio <= 0) {
    context.Fail(element, "gear_ratio must be > 0, found " + FormatNumber(actuator.gear_ratio));
  }
  if (actuator.rotor_inertia < 0) {
    context.Fail(element,
                 "rotor_inertia must be >= 0, found " + FormatNumber(actuator.rotor_inertia));
  }
  if (actuator.motor_torque_limit < 0) {
    context.Fail(element, "motor_torque_limit must be >= 0 (0 = no limit), found " +
                              FormatNumber(actuator.motor_torque_limit));
  }
  return actuator;
}

ContactSphere ParseContact(const ErrorContext& context, const XMLElement& element,
                           const TreeElements& tree) {
  RejectUnknownAttributes(context, element, {"name", "link", "xyz", "radius"});
  RejectUnknownChildren(context, element, {});
  ContactSphere contact;
  contact.name = RequiredAttribute(context, element, "name");
  contact.link = RequiredAttribute(context, element, "link");
  CheckLinkExists(context, element, tree, contact.link, "'link'");
  contact.center = VectorAttribute(context, element, "xyz", Eigen::Vector3d::Zero());
  contact.radius = NumberAttribute(context, element, "radius", std::nullopt);
  if (contact.radius <= 0) {
    context.Fail(element, "radius must be > 0, found " + FormatNumber(contact.radius));
  }
  return contact;
}

RobotDescription Parse(const std::string& text, const std::string& source,
                       const std::filesystem::path& base_dir, const UrdfLoadOptions& options) {
  const ErrorContext context(source);
  tinyxml2::XMLDocument document;
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    context.Fail("malformed XML", std::string(document.ErrorStr() ? document.ErrorStr() : "") +
                                      " (line " + std::to_string(document.ErrorLineNum()) + ")");
  }
  const XMLElement* robot = document.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    context.Fail("root element", std::string("expected <robot>, found <") +
                                     (robot ? robot->Name() : "nothing") + ">");
  }
  const TreeElements tree = CheckTree(context, *robot);
  const UrdfdomResult parsed = ParseWithUrdfdom(context, text);
  const urdf::ModelInterfaceSharedPtr& model = parsed.model;
  const MeshSearch search{base_dir, PackagePath(options)};

  RobotDescription description;
  for (const std::string& message : parsed.other_messages)
    description.warnings.push_back("URDF parser: " + message);
  description.name = model->getName();
  description.source_file = source;
  description.root_link = tree.root;

  auto add_link = [&](const std::string& name) {
    const XMLElement& element = *tree.link_by_name.at(name);
    const urdf::LinkConstSharedPtr in = model->getLink(name);
    if (!in) context.Fail(element, "the URDF parser dropped this link");
    Link link;
    link.name = name;
    if (const auto error = parsed.inertial_error_of_link.find(name);
        error != parsed.inertial_error_of_link.end()) {
      context.Fail(Describe(element) + " <inertial>", error->second);
    }
    if (in->inertial && !IsMassless(*in->inertial)) {
      link.has_inertial = true;
      link.inertial = ConvertInertial(context, element, *in->inertial);
    }
    link.visuals = ConvertVisuals(*in, search, description.warnings);
    description.links.push_back(std::move(link));
  };

  // Depth-first in file order: parents before children.
  std::function<void(const std::string&)> visit = [&](const std::string& link_name) {
    for (const XMLElement* joint_element : tree.joints) {
      const std::string joint_name = joint_element->Attribute("name");
      if (tree.parent_of_joint.at(joint_name) != link_name) continue;
      const urdf::JointConstSharedPtr in = model->getJoint(joint_name);
      if (!in) context.Fail(*joint_element, "the URDF parser dropped this joint");
      description.joints.push_back(ConvertJoint(context, *joint_element, *in));
      add_link(tree.child_of_joint.at(joint_name));
      visit(tree.child_of_joint.at(joint_name));
    }
  };
  add_link(tree.root);
  visit(tree.root);  // reaches every link (CheckTree)

  for (const XMLElement* e = robot->FirstChildElement("loop"); e;
       e = e->NextSiblingElement("loop")) {
    LoopClosure loop = ParseLoop(context, *e, tree);
    CheckUniqueName(context, *e, description.loops, loop.name);
    description.loops.push_back(std::move(loop));
  }
  for (const XMLElement* e = robot->FirstChildElement("actuator"); e;
       e = e->NextSiblingElement("actuator")) {
    Actuator actuator = ParseActuator(context, *e, description.joints);
    CheckUniqueName(context, *e, description.actuators, actuator.name);
    if (const Actuator* other = description.actuator_for_joint(actuator.joint)) {
      context.Fail(
          *e, "joint '" + actuator.joint + "' is already driven by actuator '" + other->name + "'");
    }
    description.actuators.push_back(std::move(actuator));
  }
  for (const XMLElement* e = robot->FirstChildElement("contact"); e;
       e = e->NextSiblingElement("contact")) {
    ContactSphere contact = ParseContact(context, *e, tree);
    CheckUniqueName(context, *e, description.contacts, contact.name);
    description.contacts.push_back(std::move(contact));
  }
  return description;
}

}  // namespace

RobotDescription LoadRobotDescription(const std::filesystem::path& urdf,
                                      const UrdfLoadOptions& options) {
  const std::string source = urdf.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(urdf, error)) {
    throw UrdfError(source + ": cannot read the URDF: " +
                    (std::filesystem::exists(urdf, error) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(urdf, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw UrdfError(source + ": cannot read the URDF: read error");
  return Parse(text.str(), source, urdf.parent_path().empty() ? "." : urdf.parent_path(), options);
}

RobotDescription ParseRobotDescription(const std::string& urdf_text, const std::string& source_name,
                                       const UrdfLoadOptions& options) {
  return Parse(urdf_text, source_name, std::filesystem::current_path(), options);
}

}  // namespace marlo::plants
