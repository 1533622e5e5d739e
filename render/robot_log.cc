#include "render/robot_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace marlo::render {
namespace {

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\"");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\"");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Parses a whole field as a double; nullopt for empty, "nan" or junk.
std::optional<double> ParseNumber(std::string_view field) {
  if (field.empty()) return std::nullopt;
  double value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

}  // namespace

Eigen::Isometry3d RobotLogSample::torso_pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = base_orientation.normalized().toRotationMatrix();
  pose.translation() = base_position;
  return pose;
}

const std::vector<std::string>& RobotLog::RequiredColumns() {
  static const std::vector<std::string> columns = {
      "time",        "base_x",         "base_y",         "base_z",          "base_qw",
      "base_qx",     "base_qy",        "base_qz",        "q_right_motor_a", "q_right_motor_b",
      "q_right_hip", "q_left_motor_a", "q_left_motor_b", "q_left_hip"};
  return columns;
}

RobotLog::RobotLog(std::vector<RobotLogSample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("RobotLog: no samples");
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    if (!(samples_[i].time >= samples_[i - 1].time)) {
      throw std::invalid_argument("RobotLog: time goes backwards at sample " + std::to_string(i));
    }
  }
}

RobotLog RobotLog::ReadCsv(const std::filesystem::path& path) {
  const std::string name = path.string();
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("log " + name + ": " + what);
  };
  std::ifstream file(path);
  if (!file) throw fail("cannot open (does it exist?)");
  std::string line;
  if (!std::getline(file, line)) throw fail("is empty, expected a header row of column names");
  const std::vector<std::string_view> header_views = SplitFields(line);
  const std::vector<std::string> header(header_views.begin(), header_views.end());
  auto column_of = [&](const std::string& column) -> std::optional<std::size_t> {
    const auto found = std::find(header.begin(), header.end(), column);
    if (found == header.end()) return std::nullopt;
    return static_cast<std::size_t>(found - header.begin());
  };
  std::vector<std::size_t> required;
  std::string missing;
  for (const std::string& column : RequiredColumns()) {
    const auto index = column_of(column);
    if (!index) {
      missing += (missing.empty() ? "" : ", ") + column;
    } else {
      required.push_back(*index);
    }
  }
  if (!missing.empty()) {
    throw fail("missing required column(s) " + missing + " (the header has " +
               std::to_string(header.size()) + " columns)");
  }
  const auto commanded_column = column_of("v_cmd");
  const auto measured_column = column_of("v_measured");

  std::vector<RobotLogSample> samples;
  int line_number = 1;
  while (std::getline(file, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != header.size()) {
      throw fail("line " + std::to_string(line_number) + " has " + std::to_string(fields.size()) +
                 " fields, the header has " + std::to_string(header.size()));
    }
    double values[14];
    for (std::size_t k = 0; k < required.size(); ++k) {
      const auto value = ParseNumber(fields[required[k]]);
      if (!value || !std::isfinite(*value)) {
        throw fail("line " + std::to_string(line_number) + ", column " + RequiredColumns()[k] +
                   ": expected a finite number, found '" + std::string(fields[required[k]]) + "'");
      }
      values[k] = *value;
    }
    RobotLogSample sample;
    sample.time = values[0];
    sample.base_position = {values[1], values[2], values[3]};
    sample.base_orientation = Eigen::Quaterniond(values[4], values[5], values[6], values[7]);
    if (sample.base_orientation.norm() < 1e-9) {
      throw fail("line " + std::to_string(line_number) +
                 ": base_qw..base_qz is the zero quaternion, expected a unit quaternion");
    }
    sample.base_orientation.normalize();
    for (int m = 0; m < 6; ++m) sample.motor_angles[m] = values[8 + m];
    auto optional_speed = [&](std::optional<std::size_t> column) -> std::optional<double> {
      if (!column) return std::nullopt;
      const auto value = ParseNumber(fields[*column]);
      if (value && std::isfinite(*value)) return value;
      return std::nullopt;
    };
    sample.commanded_speed = optional_speed(commanded_column);
    sample.measured_speed = optional_speed(measured_column);
    if (!samples.empty() && sample.time < samples.back().time) {
      throw fail("line " + std::to_string(line_number) + ": time " + std::to_string(sample.time) +
                 " is earlier than the previous row's " + std::to_string(samples.back().time));
    }
    samples.push_back(sample);
  }
  if (samples.empty()) throw fail("has a header but no data rows");
  return RobotLog(std::move(samples));
}

RobotLogSample RobotLog::At(double time) const {
  if (time <= samples_.front().time) return samples_.front();
  if (time >= samples_.back().time) return samples_.back();
  // First sample strictly after `time`; the one before it is at or before.
  const auto after =
      std::upper_bound(samples_.begin(), samples_.end(), time,
                       [](double t, const RobotLogSample& sample) { return t < sample.time; });
  const RobotLogSample& b = *after;
  const RobotLogSample& a = *(after - 1);
  const double span = b.time - a.time;
  const double s = span > 0 ? (time - a.time) / span : 1.0;
  RobotLogSample result = a;
  result.time = time;
  result.base_position = (1 - s) * a.base_position + s * b.base_position;
  result.base_orientation = a.base_orientation.slerp(s, b.base_orientation);
  for (int m = 0; m < 6; ++m) {
    result.motor_angles[m] = (1 - s) * a.motor_angles[m] + s * b.motor_angles[m];
  }
  return result;
}

std::vector<double> FrameTimes(double start, double end, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw std::invalid_argument("FrameTimes: fps must be positive, got " + std::to_string(fps));
  }
  if (!(end >= start)) {
    throw std::invalid_argument("FrameTimes: end time " + std::to_string(end) +
                                " is before start time " + std::to_string(start));
  }
  // Bounded before anything is allocated (a --fps of 1e9 asks for 1e10 frames).
  constexpr double kMaxFrames = 1e7;
  const double frames = std::floor((end - start) * fps + 1e-6) + 1;
  if (!(frames <= kMaxFrames)) {
    std::ostringstream message;
    message << "FrameTimes: " << frames << " frames for [" << start << ", " << end << "] s at "
            << fps << " fps, expected at most " << kMaxFrames << " (lower the fps or the window)";
    throw std::invalid_argument(message.str());
  }
  const auto count = static_cast<std::size_t>(frames);
  std::vector<double> times(count);
  for (std::size_t k = 0; k < count; ++k) times[k] = start + static_cast<double>(k) / fps;
  return times;
}

}  // namespace marlo::render
