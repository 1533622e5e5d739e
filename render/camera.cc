#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace marlo::render {

CameraMode ParseCameraMode(std::string_view name) {
  if (name == "side") return CameraMode::kSide;
  if (name == "front") return CameraMode::kFront;
  if (name == "orbit") return CameraMode::kOrbit;
  throw std::invalid_argument("camera mode '" + std::string(name) +
                              "' is unknown; expected side, front or orbit");
}

std::string CameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::kSide:
      return "side";
    case CameraMode::kFront:
      return "front";
    case CameraMode::kOrbit:
      return "orbit";
  }
  return "unknown";
}

void CameraOptions::Validate() const {
  auto require = [](bool ok, const char* field, double value, const char* expected) {
    if (!ok) {
      std::ostringstream message;
      message << "camera option " << field << " is " << value << ", expected " << expected;
      throw std::invalid_argument(message.str());
    }
  };
  require(std::isfinite(distance) && distance > 0, "distance", distance, "a positive number");
  require(std::isfinite(height), "height", height, "a finite number");
  require(std::isfinite(target_height), "target_height", target_height, "a finite number");
  require(field_of_view_deg > 1 && field_of_view_deg < 170, "field_of_view_deg", field_of_view_deg,
          "between 1 and 170 degrees");
  require(std::isfinite(orbit_period) && orbit_period > 0, "orbit_period", orbit_period,
          "a positive number of seconds");
  require(near_plane > 0 && far_plane > near_plane && std::isfinite(far_plane), "near/far plane",
          near_plane, "0 < near < far");
}

Eigen::Matrix4d Camera::View() const {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Eigen::Matrix4d Camera::Projection() const {
  const double f = 1.0 / std::tan(0.5 * field_of_view_deg * std::numbers::pi / 180);
  const double aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  projection(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  projection(3, 2) = -1;
  return projection;
}

std::optional<Eigen::Vector2d> Camera::ProjectToPixel(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = Projection() * View() * world.homogeneous();
  if (clip.w() <= 0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1 || ndc.z() > 1) return std::nullopt;
  // Normalized device x, y in [-1, 1] cover the viewport; GL's y points up,
  // image rows go down.
  return Eigen::Vector2d(0.5 * (ndc.x() + 1) * width, 0.5 * (1 - ndc.y()) * height);
}

Camera FollowCamera(const CameraOptions& options, const Eigen::Vector3d& torso_position,
                    double time, int width, int height) {
  options.Validate();
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.field_of_view_deg = options.field_of_view_deg;
  camera.near_plane = options.near_plane;
  camera.far_plane = options.far_plane;
  camera.target = torso_position + Eigen::Vector3d(0, 0, options.target_height);
  // Direction from the target to the eye, in the horizontal plane.
  double azimuth = 0;
  switch (options.mode) {
    case CameraMode::kSide:
      azimuth = -std::numbers::pi / 2;
      break;
    case CameraMode::kFront:
      azimuth = 0;
      break;
    case CameraMode::kOrbit:
      azimuth = -std::numbers::pi / 2 + 2 * std::numbers::pi * time / options.orbit_period;
      break;
  }
  camera.eye =
      camera.target + Eigen::Vector3d(options.distance * std::cos(azimuth),
                                      options.distance * std::sin(azimuth), options.height);
  return camera;
}

}  // namespace marlo::render
