#pragma once
// A simulation (or robot) log as the renderer reads it: a CSV file with a
// header row of column names, one row per sample. Columns used (any others
// are ignored):
//   time                                   s, non-decreasing
//   base_x base_y base_z                   torso frame origin in the world, m
//   base_qw base_qx base_qy base_qz        torso orientation, unit quaternion
//   q_right_motor_a q_right_motor_b q_right_hip
//   q_left_motor_a  q_left_motor_b  q_left_hip   rad, joint side
//   v_cmd v_measured                       optional, m/s; empty or nan = unknown

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/robot_pose.h"

namespace marlo::render {

struct RobotLogSample {
  double time = 0;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  MotorAngles motor_angles{};
  std::optional<double> commanded_speed;
  std::optional<double> measured_speed;

  Eigen::Isometry3d torso_pose() const;
};

class RobotLog {
 public:
  // The column names every log must have, in the order above.
  static const std::vector<std::string>& RequiredColumns();

  // Throws std::runtime_error whose message starts with the file name and
  // then says what is wrong: the file is missing or empty, which required
  // columns are missing (all of them named), a line with the wrong number of
  // fields, a field that is not a finite number (line and column named), a
  // zero quaternion, time going backwards, no data rows.
  static RobotLog ReadCsv(const std::filesystem::path& path);
  explicit RobotLog(std::vector<RobotLogSample> samples);  // throws if empty or unsorted

  double start_time() const { return samples_.front().time; }
  double end_time() const { return samples_.back().time; }
  const std::vector<RobotLogSample>& samples() const { return samples_; }

  // The state at `time`: positions and angles interpolated linearly,
  // orientation by slerp, speeds from the nearest earlier sample. Times
  // outside the log clamp to its ends.
  RobotLogSample At(double time) const;

 private:
  std::vector<RobotLogSample> samples_;
};

// Video frame times: start, start + 1/fps, ... up to and including end
// (within a microsecond). Throws std::invalid_argument for fps <= 0, end < start
// or more than 1e7 frames.
std::vector<double> FrameTimes(double start, double end, double fps);

}  // namespace marlo::render
