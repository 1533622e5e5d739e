#include "apps/marlo_sim/run_summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace marlo::sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// Column name -> index into a sample's values.
class Columns {
 public:
  Columns(const std::vector<std::string>& names, std::size_t sample_size) {
    std::size_t first = 0;
    if (names.size() == sample_size + 1 && !names.empty() && names.front() == "time") first = 1;
    if (names.size() - first != sample_size) {
      throw std::invalid_argument("SummarizeRun: the log has samples of size " +
                                  std::to_string(sample_size) + " but " +
                                  std::to_string(names.size()) + " column names");
    }
    for (std::size_t i = first; i < names.size(); ++i)
      index_[names[i]] = static_cast<int>(i - first);
  }
  int operator()(const std::string& name) const {
    const auto found = index_.find(name);
    if (found == index_.end()) {
      throw std::invalid_argument("SummarizeRun: the log has no column '" + name + "'");
    }
    return found->second;
  }

 private:
  std::map<std::string, int> index_;
};

}  // namespace

double YawOf(const Eigen::Quaterniond& orientation) {
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

TorsoTilt TiltOf(const Eigen::Quaterniond& orientation) {
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  TorsoTilt tilt;
  tilt.pitch_deg = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) * kRadToDeg;
  tilt.roll_deg = std::atan2(r(2, 1), r(2, 2)) * kRadToDeg;
  return tilt;
}

std::optional<std::string> DetectFall(double torso_height_above_terrain,
                                      const Eigen::Quaterniond& orientation,
                                      const FallCriteria& criteria) {
  if (!std::isfinite(torso_height_above_terrain) || !orientation.coeffs().allFinite()) {
    return "the torso state is not finite";
  }
  if (torso_height_above_terrain < criteria.min_torso_height) {
    return "torso " + Fixed(torso_height_above_terrain, 3) + " m above the terrain, below " +
           Fixed(criteria.min_torso_height, 3) + " m";
  }
  const TorsoTilt tilt = TiltOf(orientation);
  if (std::abs(tilt.pitch_deg) > criteria.max_tilt_deg) {
    return "torso pitch " + Fixed(tilt.pitch_deg, 1) + " deg beyond +-" +
           Fixed(criteria.max_tilt_deg, 1) + " deg";
  }
  if (std::abs(tilt.roll_deg) > criteria.max_tilt_deg) {
    return "torso roll " + Fixed(tilt.roll_deg, 1) + " deg beyond +-" +
           Fixed(criteria.max_tilt_deg, 1) + " deg";
  }
  return std::nullopt;
}

RunSummary SummarizeRun(const systems::VectorLog& log, const std::vector<std::string>& columns,
                        const std::vector<diagrams::SpeedSegment>& speed_profile,
                        const RunInfo& info, const SummaryOptions& options) {
  RunSummary summary;
  summary.duration_s = info.end_time;
  summary.realtime_factor = info.realtime_factor;
  summary.wall_time_s = info.wall_time_s;
  summary.stopped_by_monitor = info.stopped_by_monitor;
  summary.stop_reason = info.stop_reason;
  summary.error = info.error;
  summary.log_samples = static_cast<int>(log.size());
  summary.speed_rmse_mps = std::numeric_limits<double>::quiet_NaN();
  if (info.fall_detected) {
    summary.fell = true;
    // The monitor's reason says "fall: <why>"; the summary says why.
    const std::string prefix = "fall: ";
    summary.fall_reason = info.stop_reason.rfind(prefix, 0) == 0
                              ? info.stop_reason.substr(prefix.size())
                              : info.stop_reason;
    summary.fall_time_s = info.end_time;
  }
  // Segments of the commanded profile, clipped to the run.
  for (std::size_t i = 0; i < speed_profile.size(); ++i) {
    SegmentSummary segment;
    segment.start = speed_profile[i].start;
    segment.end = i + 1 < speed_profile.size() ? speed_profile[i + 1].start : info.end_time;
    segment.end = std::max(segment.start, std::min(segment.end, info.end_time));
    segment.commanded_speed = speed_profile[i].speed;
    segment.commanded_heading_deg = speed_profile[i].heading * kRadToDeg;
    segment.counted_from = segment.start + options.settle_time;
    summary.segments.push_back(segment);
  }
  summary.min_torso_height_m = std::numeric_limits<double>::quiet_NaN();
  if (log.size() == 0) return summary;

  const Columns column(columns, static_cast<std::size_t>(log.values.front().size()));
  const int base_x = column("base_x"), base_y = column("base_y"), base_z = column("base_z");
  const int qw = column("base_qw"), qx = column("base_qx"), qy = column("base_qy"),
            qz = column("base_qz");
  const int step = column("step"), v_measured = column("v_measured");
  const int terrain = column("terrain_under_torso");
  const int push_x = column("push_x"), push_y = column("push_y"), push_z = column("push_z");
  std::vector<int> torques;
  for (const std::string& name : columns) {
    if (name.rfind("tau_", 0) == 0) torques.push_back(column(name));
  }

  std::vector<double> sum_error(summary.segments.size(), 0.0);
  std::vector<double> sum_squared(summary.segments.size(), 0.0);
  double total_squared = 0;
  summary.min_torso_height_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < log.size(); ++k) {
    const double t = log.times[k];
    const Eigen::VectorXd& v = log.values[k];
    if (v.size() != log.values.front().size()) {
      throw std::invalid_argument("SummarizeRun: sample " + std::to_string(k) + " has size " +
                                  std::to_string(v.size()) + ", sample 0 has size " +
                                  std::to_string(log.values.front().size()));
    }
    const double height = v[base_z] - v[terrain];
    const Eigen::Quaterniond orientation(v[qw], v[qx], v[qy], v[qz]);
    summary.min_torso_height_m = std::min(summary.min_torso_height_m, height);
    double heading_deg = std::numeric_limits<double>::quiet_NaN();
    if (orientation.coeffs().allFinite() && orientation.norm() > 0) {
      const TorsoTilt tilt = TiltOf(orientation);
      summary.max_tilt_deg =
          std::max({summary.max_tilt_deg, std::abs(tilt.pitch_deg), std::abs(tilt.roll_deg)});
      heading_deg = YawOf(orientation) * kRadToDeg;
      summary.final_heading_deg = heading_deg;
    }
    if (!summary.fell) {
      if (auto fall = DetectFall(height, orientation, options.fall)) {
        summary.fell = true;
        summary.fall_reason = *fall;
        summary.fall_time_s = t;
      }
    }
    for (int index : torques) {
      if (std::isfinite(v[index]))
        summary.max_motor_torque_nm = std::max(summary.max_motor_torque_nm, std::abs(v[index]));
    }
    summary.max_push_force_n =
        std::max(summary.max_push_force_n, Eigen::Vector3d(v[push_x], v[push_y], v[push_z]).norm());

    // The segment holding t (the last one that started), counted after it settles.
    for (std::size_t s = summary.segments.size(); s-- > 0;) {
      SegmentSummary& segment = summary.segments[s];
      if (t < segment.start) continue;
      const double heading_error =
          std::abs(std::remainder(heading_deg - segment.commanded_heading_deg, 360.0));
      if (std::isfinite(heading_error)) {
        summary.max_heading_error_deg = std::max(summary.max_heading_error_deg, heading_error);
        if (t >= segment.counted_from) {
          segment.max_heading_error_deg = std::max(segment.max_heading_error_deg, heading_error);
        }
      }
      if (t >= segment.counted_from && std::isfinite(v[v_measured])) {
        const double error = v[v_measured] - segment.commanded_speed;
        ++segment.samples;
        sum_error[s] += error;
        sum_squared[s] += error * error;
        segment.max_abs_error_mps = std::max(segment.max_abs_error_mps, std::abs(error));
        total_squared += error * error;
        ++summary.speed_samples;
      }
      break;
    }
  }
  for (std::size_t s = 0; s < summary.segments.size(); ++s) {
    SegmentSummary& segment = summary.segments[s];
    if (segment.samples > 0) {
      segment.mean_error_mps = sum_error[s] / segment.samples;
      segment.rmse_mps = std::sqrt(sum_squared[s] / segment.samples);
    } else {
      segment.mean_error_mps = segment.rmse_mps = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (summary.speed_samples > 0)
    summary.speed_rmse_mps = std::sqrt(total_squared / summary.speed_samples);

  const Eigen::VectorXd& first = log.values.front();
  const Eigen::VectorXd& last = log.values.back();
  summary.distance_m = last[base_x] - first[base_x];
  summary.lateral_drift_m = last[base_y] - first[base_y];
  summary.steps = static_cast<int>(std::lround(last[step] - first[step]));
  const double covered = log.times.back() - log.times.front();
  summary.mean_speed_mps = covered > 0 ? summary.distance_m / covered : 0.0;
  return summary;
}

std::string SummaryToJson(const RunSummary& summary, int indent) {
  // nlohmann writes NaN and infinities as null.
  nlohmann::ordered_json segments = nlohmann::ordered_json::array();
  for (const SegmentSummary& segment : summary.segments) {
    segments.push_back({{"start_s", segment.start},
                        {"end_s", segment.end},
                        {"commanded_speed_mps", segment.commanded_speed},
                        {"counted_from_s", segment.counted_from},
                        {"samples", segment.samples},
                        {"mean_error_mps", segment.mean_error_mps},
                        {"rmse_mps", segment.rmse_mps},
                        {"max_abs_error_mps", segment.max_abs_error_mps},
                        {"commanded_heading_deg", segment.commanded_heading_deg},
                        {"max_heading_error_deg", segment.max_heading_error_deg}});
  }
  // The fields first, then the details.
  nlohmann::ordered_json json = {
      {"scenario", summary.scenario},
      {"fell", summary.fell},
      {"duration_s", summary.duration_s},
      {"distance_m", summary.distance_m},
      {"steps", summary.steps},
      {"mean_speed_mps", summary.mean_speed_mps},
      {"speed_rmse_mps", summary.speed_rmse_mps},
      {"max_motor_torque_nm", summary.max_motor_torque_nm},
      {"realtime_factor", summary.realtime_factor},
      {"wall_time_s", summary.wall_time_s},
      {"speed_samples", summary.speed_samples},
      {"segments", segments},
      {"lateral_drift_m", summary.lateral_drift_m},
      {"min_torso_height_m", summary.min_torso_height_m},
      {"max_tilt_deg", summary.max_tilt_deg},
      {"max_heading_error_deg", summary.max_heading_error_deg},
      {"final_heading_deg", summary.final_heading_deg},
      {"max_push_force_n", summary.max_push_force_n},
      {"log_samples", summary.log_samples},
      {"stopped_by_monitor", summary.stopped_by_monitor},
  };
  if (summary.fell) {
    json["fall_reason"] = summary.fall_reason;
    json["fall_time_s"] = summary.fall_time_s;
  }
  if (!summary.stop_reason.empty()) json["stop_reason"] = summary.stop_reason;
  if (!summary.error.empty()) json["error"] = summary.error;
  if (summary.tick_p50_us) json["tick_p50_us"] = *summary.tick_p50_us;
  if (summary.tick_p99_us) json["tick_p99_us"] = *summary.tick_p99_us;
  return json.dump(indent);
}

std::string SummaryToLine(const RunSummary& summary) { return SummaryToJson(summary, -1); }

}  // namespace marlo::sim
