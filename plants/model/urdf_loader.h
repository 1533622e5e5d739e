#pragma once
// Reads a URDF file, plus the project's <loop>, <actuator> and <contact>
// extension elements (docs/model.md), into a RobotDescription. Not specific to
// MARLO: any tree URDF with revolute, continuous, prismatic, fixed, floating or
// planar joints loads.

#include <filesystem>
#include <stdexcept>
#include <string>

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

// Loads and validates `urdf`. Checks, each an UrdfError: the file exists and
// is well-formed XML with a <robot> root; link and joint names are unique;
// every joint names existing parent and child links; the links form one tree
// (one root, each link the child of at most one joint, no cycle); every
// <inertial> has a finite mass > 0 and an inertia that is symmetric positive
// definite and satisfies the triangle inequality on its principal moments;
// every extension element names existing links/joints and has valid numbers.
// Relative mesh file names are resolved against the URDF's folder.
RobotDescription LoadRobotDescription(const std::filesystem::path& urdf);

// The same from URDF text; `source_name` stands in for the file path in
// messages and in RobotDescription::source_file, and relative mesh paths are
// resolved against the current directory.
RobotDescription ParseRobotDescription(const std::string& urdf_text,
                                       const std::string& source_name);

}  // namespace marlo::plants
