#pragma once
// What a robot description holds and whether both engines agree on it: the
// report of `marlo-model inspect`, for people bringing their own URDF.
//
//   URDF file + UrdfLoadOptions --> InspectModel --> ModelInspection --> FormatInspection
//
// The engines are compared on the description's open tree (its <loop>
// closures cut, rotors and joint stops off, damping on) at random states:
// each engine's mass matrix and its accelerations under gravity and random
// joint forces, the largest difference relative to the largest entry.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "plants/model/multibody_options.h"
#include "plants/model/robot_description.h"
#include "plants/model/urdf_loader.h"

namespace marlo::apps {

struct InspectionOptions {
  plants::UrdfLoadOptions load;
  // kWelded (an arm on its base) or kFloating (a legged robot).
  plants::RootMobility root = plants::RootMobility::kWelded;
  int states = 5;         // random states compared, >= 1
  unsigned int seed = 1;  // of the random states (the same seed, the same states)
};

struct ModelInspection {
  plants::RobotDescription robot;
  plants::RootMobility root = plants::RootMobility::kWelded;
  int mobile_joints = 0;
  int fixed_joints = 0;
  int degrees_of_freedom = 0;  // of the open tree: the root's and the mobile joints'
  double total_mass = 0;       // kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // world, all coordinates 0
  int states = 0;
  double mass_matrix_difference = 0;   // max |M_simbody - M_tree| / max |M_simbody|
  double acceleration_difference = 0;  // max |a_simbody - a_tree| / max |a_simbody|
};

// Throws plants::UrdfError (the loader's message) for a file that does not
// load, std::invalid_argument naming the element for a model an engine
// refuses (e.g. a floating joint below the root), and for options out of range.
ModelInspection InspectModel(const std::filesystem::path& urdf, const InspectionOptions& options);

// The human-readable report: links, joints, degrees of freedom, mass and
// centre of mass, loops, actuators, warnings, the engines' agreement.
std::string FormatInspection(const ModelInspection& inspection);

}  // namespace marlo::apps
