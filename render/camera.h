#pragma once
// A pinhole camera that follows the torso, and the matrices the renderer and
// the tests share: a test projects a known world point with the same Camera
// the renderer used and checks the pixel there.
//
// Modes, for a robot walking along +x (world x forward, y left, z up):
//   side   looks at the robot's right side from -y: walking goes left to right
//   front  looks back at the robot from +x ahead of it
//   orbit  circles the robot once every orbit_period seconds, starting at side

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>

namespace marlo::render {

enum class CameraMode { kSide, kFront, kOrbit };

// "side", "front" or "orbit"; throws std::invalid_argument naming the choices.
CameraMode ParseCameraMode(std::string_view name);
std::string CameraModeName(CameraMode mode);

struct CameraOptions {
  CameraMode mode = CameraMode::kSide;
  double distance = 3.0;                     // m, horizontal distance from the target
  double height = 0.5;                       // m, eye height above the target
  double target_height = -0.2;               // m, target height relative to the torso frame origin
  double field_of_view_deg = 45;             // vertical
  double orbit_period = 20;                  // s per revolution in orbit mode
  double near_plane = 0.05, far_plane = 60;  // m
  // Throws std::invalid_argument naming the field and its bad value.
  void Validate() const;
};

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, -3, 1);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double field_of_view_deg = 45;
  double near_plane = 0.05, far_plane = 60;
  int width = 640, height = 480;

  // OpenGL conventions: view maps world to eye coordinates (looking down -z),
  // projection maps eye coordinates to clip space.
  Eigen::Matrix4d View() const;
  Eigen::Matrix4d Projection() const;
  // The pixel (x right, y down from the image's top-left corner, pixel centres
  // at +0.5) where `world` appears, or nullopt behind the camera or outside
  // the near/far range.
  std::optional<Eigen::Vector2d> ProjectToPixel(const Eigen::Vector3d& world) const;
};

// The camera for one frame: the target is the torso position raised by
// target_height, the eye placed by the mode around it.
Camera FollowCamera(const CameraOptions& options, const Eigen::Vector3d& torso_position,
                    double time, int width, int height);

}  // namespace marlo::render
