#include "plants/model/robot_description.h"

#include <stdexcept>

namespace marlo::plants {
namespace {

// Every look-up failure says which robot, what kind of element and which name,
// and lists the names that do exist: a typo is then obvious from the message.
template <typename Element>
std::size_t IndexByName(const std::vector<Element>& elements, const std::string& name,
                        const char* kind, const RobotDescription& robot) {
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (elements[i].name == name) return i;
  }
  std::string known;
  for (const Element& e : elements) known += (known.empty() ? "" : ", ") + e.name;
  throw std::out_of_range("robot '" + robot.name + "' (" + robot.source_file + ") has no " + kind +
                          " named '" + name + "'; its " + kind +
                          "s are: " + (known.empty() ? "(none)" : known));
}

}  // namespace

const Link& RobotDescription::link(const std::string& link_name) const {
  return links[link_index(link_name)];
}

const Joint& RobotDescription::joint(const std::string& joint_name) const {
  return joints[joint_index(joint_name)];
}

const Actuator& RobotDescription::actuator(const std::string& actuator_name) const {
  return actuators[IndexByName(actuators, actuator_name, "actuator", *this)];
}

const LoopClosure& RobotDescription::loop(const std::string& loop_name) const {
  return loops[IndexByName(loops, loop_name, "loop", *this)];
}

const ContactSphere& RobotDescription::contact(const std::string& contact_name) const {
  return contacts[IndexByName(contacts, contact_name, "contact", *this)];
}

std::size_t RobotDescription::link_index(const std::string& link_name) const {
  return IndexByName(links, link_name, "link", *this);
}

std::size_t RobotDescription::joint_index(const std::string& joint_name) const {
  return IndexByName(joints, joint_name, "joint", *this);
}

const Actuator* RobotDescription::actuator_for_joint(const std::string& joint_name) const {
  for (const Actuator& a : actuators) {
    if (a.joint == joint_name) return &a;
  }
  return nullptr;
}

std::optional<std::size_t> RobotDescription::parent_joint_index(
    const std::string& link_name) const {
  link_index(link_name);  // throws for an unknown link rather than answering "root"
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].child == link_name) return i;
  }
  return std::nullopt;
}

double RobotDescription::total_mass() const {
  double mass = 0;
  for (const Link& l : links) mass += l.inertial.mass;
  return mass;
}

}  // namespace marlo::plants
