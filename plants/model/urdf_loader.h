#pragma once
// Reads a URDF file, plus the project's <loop>, <actuator> and <contact>
// extension elements (docs/model.md), into a RobotDescription. Not specific to
// MARLO: any tree URDF with revolute, continuous, prismatic, fixed, floating or
// planar joints loads.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "plants/model/robot_description.h"

namespace marlo::plants {

// Every loading error. The message starts with the file path, then names the
// element (with its XML line where known) and says what was expected and what
// was found, e.g.
//   models/x.urdf: <link name="upper"> (line 12) <inertial>: mass must be > 0, found -1
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where package://NAME/PATH mesh names are looked up: each folder F (the
// `package_path` folders first, then the entries of the ROS_PACKAGE_PATH
// environment variable, ':'-separated) gives F/NAME/PATH, or F/PATH when F's
// own name is NAME.
struct UrdfLoadOptions {
  std::vector<std::filesystem::path> package_path;
};

// Loads and validates `urdf`. Checks, each an UrdfError: the file exists and
// is well-formed XML with a <robot> root; link and joint names are unique;
// every joint names existing parent and child links; the links form one tree
// (one root, each link the child of at most one joint, no cycle); every
// number in an <inertial> is one urdfdom reads (its own message is passed
// on); every <inertial> has a mass > 0 and an inertia that is symmetric
// positive definite and satisfies the triangle inequality on its principal
// moments, or a zero mass and an all-zero inertia (a massless frame, the same
// as no <inertial>); no joint has a negative damping or a <dynamics
// friction> other than 0 (joint friction is not modelled; damping is); every
// extension element names existing links/joints and has valid numbers.
// Relative mesh file names are resolved against the URDF's folder and
// package:// names through `options`; a visual mesh that is not found loads
// with a warning (RobotDescription::warnings, naming the link and the file)
// and VisualShape::mesh_missing.
RobotDescription LoadRobotDescription(const std::filesystem::path& urdf,
                                      const UrdfLoadOptions& options = {});

// The same from URDF text; `source_name` stands in for the file path in
// messages and in RobotDescription::source_file, and relative mesh paths are
// resolved against the current directory.
RobotDescription ParseRobotDescription(const std::string& urdf_text, const std::string& source_name,
                                       const UrdfLoadOptions& options = {});

}  // namespace marlo::plants
