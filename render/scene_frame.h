#pragma once
// What the renderer needs to draw one instant: where every link is, where the
// torso is (the camera follows it), and the numbers for the overlay. Posing
// (motor angles to link poses) happens before, in robot_pose.h, so a diagram
// block or a replay can fill this from whatever it has.

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

namespace marlo::render {

struct SceneFrame {
  double time = 0;  // s, shown in the overlay and driving the orbit camera
  Eigen::Isometry3d torso_pose = Eigen::Isometry3d::Identity();  // in the world
  // World pose of each link frame, by URDF link name. Links not listed are
  // not drawn (an empty map draws no robot).
  std::map<std::string, Eigen::Isometry3d> link_poses;
  std::optional<double> commanded_speed;  // m/s, overlay only
  std::optional<double> measured_speed;   // m/s, overlay only
};

}  // namespace marlo::render
