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

RunSummaryAccumulator::RunSummaryAccumulator(std::vector<std::string> columns,
                                             std::vector<diagrams::SpeedSegment> speed_profile,
                                             SummaryOptions options)
    : columns_(std::move(columns)),
      profile_(std::move(speed_profile)),
      options_(options),
      segment_samples_(profile_.size(), 0),
      sum_error_(profile_.size(), 0.0),
      sum_squared_(profile_.size(), 0.0),
      max_abs_error_(profile_.size(), 0.0),
      max_heading_error_(profile_.size(), 0.0) {}

void RunSummaryAccumulator::Add(double t, const Eigen::VectorXd& v) {
  if (!index_) {
    const Columns column(columns_, static_cast<std::size_t>(v.size()));
    Indices index{column("base_x"),     column("base_y"),
                  column("base_z"),     column("base_qw"),
                  column("base_qx"),    column("base_qy"),
                  column("base_qz"),    column("step"),
                  column("v_measured"), column("terrain_under_torso"),
                  column("push_x"),     column("push_y"),
                  column("push_z"),     {}};
    for (const std::string& name : columns_) {
      if (name.rfind("tau_", 0) == 0) index.torques.push_back(column(name));
    }
    index_ = std::move(index);
    first_ = v;
    first_time_ = t;
  } else if (v.size() != first_.size()) {
    throw std::invalid_argument("SummarizeRun: sample " + std::to_string(samples_) + " has size " +
                                std::to_string(v.size()) + ", sample 0 has size " +
                                std::to_string(first_.size()));
  }
  const Indices& i = *index_;
  ++samples_;
  last_ = v;
  last_time_ = t;
  const double height = v[i.base_z] - v[i.terrain];
  const Eigen::Quaterniond orientation(v[i.qw], v[i.qx], v[i.qy], v[i.qz]);
  min_height_ = std::min(min_height_, height);
  double heading_deg = std::numeric_limits<double>::quiet_NaN();
  if (orientation.coeffs().allFinite() && orientation.norm() > 0) {
    const TorsoTilt tilt = TiltOf(orientation);
    max_tilt_ = std::max({max_tilt_, std::abs(tilt.pitch_deg), std::abs(tilt.roll_deg)});
    heading_deg = YawOf(orientation) * kRadToDeg;
    final_heading_ = heading_deg;
  }
  if (!fell_) {
    if (auto fall = DetectFall(height, orientation, options_.fall)) {
      fell_ = true;
      fall_reason_ = *fall;
      fall_time_ = t;
    }
  }
  for (int index : i.torques) {
    if (std::isfinite(v[index])) max_torque_ = std::max(max_torque_, std::abs(v[index]));
  }
  max_push_ = std::max(max_push_, Eigen::Vector3d(v[i.push_x], v[i.push_y], v[i.push_z]).norm());

  // The segment holding t (the last one that started), counted after it settles.
  for (std::size_t s = profile_.size(); s-- > 0;) {
    if (t < profile_[s].start) continue;
    const bool counted = t >= profile_[s].start + options_.settle_time;
    const double heading_error =
        std::abs(std::remainder(heading_deg - profile_[s].heading * kRadToDeg, 360.0));
    if (std::isfinite(heading_error)) {
      max_heading_error_all_ = std::max(max_heading_error_all_, heading_error);
      if (counted) max_heading_error_[s] = std::max(max_heading_error_[s], heading_error);
    }
    if (counted && std::isfinite(v[i.v_measured])) {
      const double error = v[i.v_measured] - profile_[s].speed;
      ++segment_samples_[s];
      sum_error_[s] += error;
      sum_squared_[s] += error * error;
      max_abs_error_[s] = std::max(max_abs_error_[s], std::abs(error));
      total_squared_ += error * error;
      ++speed_samples_;
    }
    break;
  }
}

RunSummary RunSummaryAccumulator::Finish(const RunInfo& info) const {
  RunSummary summary;
  summary.duration_s = info.end_time;
  summary.realtime_factor = info.realtime_factor;
  summary.wall_time_s = info.wall_time_s;
  summary.stopped_by_monitor = info.stopped_by_monitor;
  summary.stop_reason = info.stop_reason;
  summary.error = info.error;
  summary.log_samples = static_cast<int>(samples_);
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
  for (std::size_t i = 0; i < profile_.size(); ++i) {
    SegmentSummary segment;
    segment.start = profile_[i].start;
    segment.end = i + 1 < profile_.size() ? profile_[i + 1].start : info.end_time;
    segment.end = std::max(segment.start, std::min(segment.end, info.end_time));
    segment.commanded_speed = profile_[i].speed;
    segment.commanded_heading_deg = profile_[i].heading * kRadToDeg;
    segment.counted_from = segment.start + options_.settle_time;
    summary.segments.push_back(segment);
  }
  summary.min_torso_height_m = std::numeric_limits<double>::quiet_NaN();
  if (samples_ == 0) return summary;

  const Indices& index = *index_;
  summary.min_torso_height_m = min_height_;
  summary.max_tilt_deg = max_tilt_;
  summary.max_motor_torque_nm = max_torque_;
  summary.max_push_force_n = max_push_;
  summary.max_heading_error_deg = max_heading_error_all_;
  summary.final_heading_deg = final_heading_;
  if (!summary.fell && fell_) {
    summary.fell = true;
    summary.fall_reason = fall_reason_;
    summary.fall_time_s = fall_time_;
  }
  for (std::size_t s = 0; s < summary.segments.size(); ++s) {
    SegmentSummary& segment = summary.segments[s];
    segment.samples = segment_samples_[s];
    segment.max_abs_error_mps = max_abs_error_[s];
    segment.max_heading_error_deg = max_heading_error_[s];
    if (segment.samples > 0) {
      segment.mean_error_mps = sum_error_[s] / segment.samples;
      segment.rmse_mps = std::sqrt(sum_squared_[s] / segment.samples);
    } else {
      segment.mean_error_mps = segment.rmse_mps = std::numeric_limits<double>::quiet_NaN();
    }
  }
  summary.speed_samples = speed_samples_;
  if (speed_samples_ > 0) summary.speed_rmse_mps = std::sqrt(total_squared_ / speed_samples_);

  summary.distance_m = last_[index.base_x] - first_[index.base_x];
  summary.lateral_drift_m = last_[index.base_y] - first_[index.base_y];
  summary.steps = static_cast<int>(std::lround(last_[index.step] - first_[index.step]));
  const double covered = last_time_ - first_time_;
  summary.mean_speed_mps = covered > 0 ? summary.distance_m / covered : 0.0;
  return summary;
}

RunSummary SummarizeRun(const systems::VectorLog& log, const std::vector<std::string>& columns,
                        const std::vector<diagrams::SpeedSegment>& speed_profile,
                        const RunInfo& info, const SummaryOptions& options) {
  RunSummaryAccumulator accumulator(columns, speed_profile, options);
  for (std::size_t k = 0; k < log.size(); ++k) accumulator.Add(log.times[k], log.values[k]);
  return accumulator.Finish(info);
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
