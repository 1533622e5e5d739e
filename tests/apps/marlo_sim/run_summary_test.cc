#include "apps/marlo_sim/run_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

namespace marlo::sim {
namespace {

using ::testing::HasSubstr;

// The columns of diagrams::WalkingLogColumns(), as its header lists them.
std::vector<std::string> LogColumns() {
  std::vector<std::string> names = {"time",    "base_x",  "base_y",  "base_z",
                                    "base_qw", "base_qx", "base_qy", "base_qz"};
  const char* motors[] = {"right_motor_a", "right_motor_b", "right_hip",
                          "left_motor_a",  "left_motor_b",  "left_hip"};
  for (const char* prefix : {"q_", "dq_", "tau_"}) {
    for (const char* motor : motors) names.push_back(std::string(prefix) + motor);
  }
  for (const char* name : {"theta", "dtheta", "phase", "stance", "step", "v_cmd", "v_measured",
                           "v_hip", "push_x", "push_y", "push_z", "terrain_under_torso"}) {
    names.push_back(name);
  }
  return names;
}

// A synthetic walk sampled at 1 kHz: the torso at 0.85 m above the terrain
// moving at `speed(t)`, a step every 0.35 s, and v_measured as `measured(t)`.
class SyntheticWalk {
 public:
  SyntheticWalk() : names_(LogColumns()) {
    for (std::size_t i = 1; i < names_.size(); ++i) index_[names_[i]] = static_cast<int>(i - 1);
  }
  int at(const std::string& name) const { return index_.at(name); }

  systems::VectorLog Make(
      double duration, const std::function<double(double)>& speed,
      const std::function<double(double)>& measured,
      const std::function<double(double)>& terrain = [](double) { return 0.0; },
      const std::function<double(double)>& pitch_rad = [](double) { return 0.0; }) const {
    systems::VectorLog log;
    double x = 0.5;
    const double dt = 1e-3;
    const long samples = std::lround(duration / dt);
    for (long k = 0; k <= samples; ++k) {
      const double t = static_cast<double>(k) * dt;
      Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<int>(names_.size()) - 1);
      v[at("base_x")] = x;
      v[at("terrain_under_torso")] = terrain(x);
      v[at("base_z")] = terrain(x) + 0.85;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(pitch_rad(t), Eigen::Vector3d::UnitY()));
      v[at("base_qw")] = q.w();
      v[at("base_qx")] = q.x();
      v[at("base_qy")] = q.y();
      v[at("base_qz")] = q.z();
      v[at("tau_right_motor_a")] = 3.5 * std::sin(10 * t);
      v[at("tau_left_motor_b")] = 2.0;
      v[at("step")] = std::floor(t / 0.35);
      v[at("v_cmd")] = speed(t);
      v[at("v_measured")] = measured(t);
      log.times.push_back(t);
      log.values.push_back(v);
      x += speed(t) * dt;
    }
    return log;
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::map<std::string, int> index_;
};

RunInfo Finished(double end_time) {
  RunInfo info;
  info.end_time = end_time;
  info.wall_time_s = end_time / 150;
  info.realtime_factor = 150;
  return info;
}

TEST(TiltTest, PitchAndRollOfSimpleRotations) {
  const double deg = M_PI / 180;
  const TorsoTilt pitch =
      TiltOf(Eigen::Quaterniond(Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitY())));
  EXPECT_NEAR(pitch.pitch_deg, 30, 1e-9);
  EXPECT_NEAR(pitch.roll_deg, 0, 1e-9);
  const TorsoTilt roll =
      TiltOf(Eigen::Quaterniond(Eigen::AngleAxisd(-20 * deg, Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(roll.roll_deg, -20, 1e-9);
  EXPECT_NEAR(roll.pitch_deg, 0, 1e-9);
  // Yaw alone is no tilt.
  const TorsoTilt yaw =
      TiltOf(Eigen::Quaterniond(Eigen::AngleAxisd(80 * deg, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(yaw.pitch_deg, 0, 1e-9);
  EXPECT_NEAR(yaw.roll_deg, 0, 1e-9);
}

TEST(DetectFallTest, HeightAndTiltThresholds) {
  const double deg = M_PI / 180;
  const Eigen::Quaterniond upright = Eigen::Quaterniond::Identity();
  EXPECT_FALSE(DetectFall(0.85, upright));
  EXPECT_FALSE(DetectFall(0.56, upright));
  EXPECT_THAT(DetectFall(0.54, upright).value_or(""),
              HasSubstr("torso 0.540 m above the terrain, below 0.550 m"));
  EXPECT_FALSE(
      DetectFall(0.85, Eigen::Quaterniond(Eigen::AngleAxisd(59 * deg, Eigen::Vector3d::UnitY()))));
  EXPECT_THAT(
      DetectFall(0.85, Eigen::Quaterniond(Eigen::AngleAxisd(-61 * deg, Eigen::Vector3d::UnitY())))
          .value_or(""),
      HasSubstr("torso pitch -61.0 deg beyond +-60.0 deg"));
  EXPECT_THAT(
      DetectFall(0.85, Eigen::Quaterniond(Eigen::AngleAxisd(65 * deg, Eigen::Vector3d::UnitX())))
          .value_or(""),
      HasSubstr("torso roll 65.0 deg"));
  EXPECT_THAT(DetectFall(std::nan(""), upright).value_or(""), HasSubstr("not finite"));
  FallCriteria strict;
  strict.min_torso_height = 0.9;
  EXPECT_TRUE(DetectFall(0.85, upright, strict));
}

TEST(SummarizeRunTest, ConstantSpeedWalk) {
  SyntheticWalk walk;
  // The measured speed is off by +0.02 m/s once walking has settled, and far
  // off during the first 3 s, which the error must not count.
  const auto log = walk.Make(
      20, [](double) { return 0.8; }, [](double t) { return t < 3 ? 0.0 : 0.82; });
  const RunSummary s = SummarizeRun(log, walk.names(), {{0, 0.8}}, Finished(20));
  EXPECT_FALSE(s.fell);
  EXPECT_TRUE(s.fall_reason.empty());
  EXPECT_DOUBLE_EQ(s.duration_s, 20);
  EXPECT_NEAR(s.distance_m, 16.0, 1e-6);
  EXPECT_NEAR(s.mean_speed_mps, 0.8, 1e-6);
  EXPECT_EQ(s.steps, 57);  // floor(20 / 0.35)
  EXPECT_NEAR(s.speed_rmse_mps, 0.02, 1e-9);
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_DOUBLE_EQ(s.segments[0].counted_from, 3);
  EXPECT_EQ(s.segments[0].samples, 17001);  // t = 3.000 ... 20.000
  EXPECT_NEAR(s.segments[0].mean_error_mps, 0.02, 1e-9);
  EXPECT_NEAR(s.segments[0].max_abs_error_mps, 0.02, 1e-9);
  EXPECT_NEAR(s.max_motor_torque_nm, 3.5, 1e-3);
  EXPECT_NEAR(s.min_torso_height_m, 0.85, 1e-12);
  EXPECT_NEAR(s.max_tilt_deg, 0, 1e-9);
  EXPECT_DOUBLE_EQ(s.realtime_factor, 150);
  EXPECT_EQ(s.log_samples, 20001);
  EXPECT_TRUE(s.error.empty());
}

TEST(SummarizeRunTest, EachProfileSegmentSettlesBeforeItCounts) {
  SyntheticWalk walk;
  const std::vector<diagrams::SpeedSegment> profile = {{0, 0.0}, {5, 1.0}, {10, -0.5}, {15, 0.0}};
  // The measured speed lags each change by 2 s, then tracks with a
  // segment-specific offset.
  const auto speed = [&](double t) {
    double v = 0;
    for (const auto& segment : profile)
      if (t >= segment.start) v = segment.speed;
    return v;
  };
  const auto measured = [&](double t) {
    const double offsets[] = {0.01, -0.03, 0.04, 0.0};
    int segment = 0;
    for (int i = 0; i < 4; ++i)
      if (t >= profile[i].start) segment = i;
    if (t - profile[segment].start < 2.0) return segment > 0 ? profile[segment - 1].speed : 0.0;
    return profile[segment].speed + offsets[segment];
  };
  const RunSummary s =
      SummarizeRun(walk.Make(20, speed, measured), walk.names(), profile, Finished(20));
  ASSERT_EQ(s.segments.size(), 4u);
  EXPECT_NEAR(s.segments[0].mean_error_mps, 0.01, 1e-9);
  EXPECT_NEAR(s.segments[1].mean_error_mps, -0.03, 1e-9);
  EXPECT_NEAR(s.segments[2].mean_error_mps, 0.04, 1e-9);
  EXPECT_NEAR(s.segments[3].mean_error_mps, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.segments[1].start, 5);
  EXPECT_DOUBLE_EQ(s.segments[1].end, 10);
  EXPECT_DOUBLE_EQ(s.segments[3].end, 20);
  // 2000 samples in each of the first three segments (t in [start + 3, start + 5)),
  // 2001 in the last (its end, t = 20, is logged).
  EXPECT_EQ(s.segments[0].samples, 2000);
  EXPECT_EQ(s.segments[3].samples, 2001);
  EXPECT_EQ(s.speed_samples, 8001);
  const double expected_rmse =
      std::sqrt((2000 * (0.01 * 0.01 + 0.03 * 0.03 + 0.04 * 0.04)) / 8001.0);
  EXPECT_NEAR(s.speed_rmse_mps, expected_rmse, 1e-9);
  EXPECT_FALSE(s.fell);
}

TEST(SummarizeRunTest, ShortSegmentsCountNothing) {
  SyntheticWalk walk;
  const RunSummary s = SummarizeRun(walk.Make(
                                        2, [](double) { return 0.3; }, [](double) { return 0.3; }),
                                    walk.names(), {{0, 0.3}}, Finished(2));
  EXPECT_EQ(s.speed_samples, 0);
  EXPECT_TRUE(std::isnan(s.speed_rmse_mps));
  EXPECT_TRUE(std::isnan(s.segments[0].mean_error_mps));
  const auto json = nlohmann::json::parse(SummaryToJson(s));
  EXPECT_TRUE(json["speed_rmse_mps"].is_null());
}

TEST(SummarizeRunTest, FallFromTheLogHeightAboveTheTerrain) {
  SyntheticWalk walk;
  const int z = walk.at("base_z");
  auto log = walk.Make(
      10, [](double) { return 0.5; }, [](double) { return 0.5; });
  for (std::size_t k = 6000; k < log.size(); ++k) log.values[k][z] = 0.3;
  const RunSummary s = SummarizeRun(log, walk.names(), {{0, 0.5}}, Finished(10));
  EXPECT_TRUE(s.fell);
  EXPECT_NEAR(s.fall_time_s, 6.0, 1e-9);
  EXPECT_THAT(s.fall_reason, HasSubstr("torso 0.300 m above the terrain, below 0.550 m"));
  EXPECT_NEAR(s.min_torso_height_m, 0.3, 1e-12);
}

TEST(SummarizeRunTest, SlopesCountHeightAboveTheTerrainNotAboveZero) {
  SyntheticWalk walk;
  const double slope = std::tan(10 * M_PI / 180);
  const auto uphill = [slope](double x) { return x < 2 ? 0.0 : (x - 2) * slope; };
  // Climbing 1.4 m with the torso 0.85 m above the slope: no fall.
  const auto climb = walk.Make(
      20, [](double) { return 0.5; }, [](double) { return 0.5; }, uphill);
  EXPECT_FALSE(SummarizeRun(climb, walk.names(), {{0, 0.5}}, Finished(20)).fell);
  // Downhill, the torso 0.85 m above the slope is far below z = 0.55: no fall either.
  const auto downhill = [slope](double x) { return x < 2 ? 0.0 : -(x - 2) * slope; };
  const auto descent = walk.Make(
      20, [](double) { return 0.5; }, [](double) { return 0.5; }, downhill);
  const RunSummary s = SummarizeRun(descent, walk.names(), {{0, 0.5}}, Finished(20));
  EXPECT_FALSE(s.fell);
  EXPECT_NEAR(s.min_torso_height_m, 0.85, 1e-9);
}

TEST(SummarizeRunTest, FallFromTheTilt) {
  SyntheticWalk walk;
  const auto log = walk.Make(
      5, [](double) { return 0.0; }, [](double) { return 0.0; }, [](double) { return 0.0; },
      [](double t) { return t < 4 ? 0.0 : -1.2; });
  const RunSummary s = SummarizeRun(log, walk.names(), {{0, 0.0}}, Finished(5));
  EXPECT_TRUE(s.fell);
  EXPECT_NEAR(s.fall_time_s, 4.0, 1e-9);
  EXPECT_THAT(s.fall_reason, HasSubstr("torso pitch -68.8 deg"));
  EXPECT_NEAR(s.max_tilt_deg, 1.2 * 180 / M_PI, 1e-9);
}

TEST(SummarizeRunTest, MonitorStopsAndErrorsAreReported) {
  SyntheticWalk walk;
  const auto log = walk.Make(
      3, [](double) { return 0.4; }, [](double) { return 0.4; });
  RunInfo info = Finished(3);
  info.stopped_by_monitor = true;
  info.fall_detected = true;
  info.stop_reason = "fall: torso roll 70.0 deg beyond +-60.0 deg";
  const RunSummary fell = SummarizeRun(log, walk.names(), {{0, 0.4}, {10, 1.0}}, info);
  EXPECT_TRUE(fell.fell);
  EXPECT_EQ(fell.fall_reason, "torso roll 70.0 deg beyond +-60.0 deg");
  EXPECT_DOUBLE_EQ(fell.fall_time_s, 3);
  EXPECT_TRUE(fell.stopped_by_monitor);
  // The segment that never started is clipped to the run.
  ASSERT_EQ(fell.segments.size(), 2u);
  EXPECT_DOUBLE_EQ(fell.segments[1].start, 10);
  EXPECT_DOUBLE_EQ(fell.segments[1].end, 10);
  EXPECT_EQ(fell.segments[1].samples, 0);

  RunInfo crashed = Finished(1.5);
  crashed.error = "Simbody: constraint projection failed";
  const RunSummary s = SummarizeRun(log, walk.names(), {{0, 0.4}}, crashed);
  const auto json = nlohmann::json::parse(SummaryToJson(s));
  EXPECT_EQ(json["error"], "Simbody: constraint projection failed");
  EXPECT_EQ(json["fell"], false);
}

TEST(SummarizeRunTest, JsonHasTheIssueFields) {
  SyntheticWalk walk;
  RunSummary s = SummarizeRun(walk.Make(
                                  4, [](double) { return 0.4; }, [](double) { return 0.41; }),
                              walk.names(), {{0, 0.4}}, Finished(4));
  s.scenario = "planar_walk_0.4";
  s.tick_p50_us = 8.5;
  const auto json = nlohmann::json::parse(SummaryToJson(s));
  for (const char* key : {"fell", "duration_s", "distance_m", "steps", "mean_speed_mps",
                          "speed_rmse_mps", "max_motor_torque_nm", "realtime_factor", "segments",
                          "scenario", "min_torso_height_m", "max_tilt_deg"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_FALSE(json.contains("error"));
  EXPECT_FALSE(json.contains("tick_p99_us"));
  EXPECT_DOUBLE_EQ(json["tick_p50_us"].get<double>(), 8.5);
  EXPECT_NEAR(json["speed_rmse_mps"].get<double>(), 0.01, 1e-9);
  EXPECT_EQ(json["segments"][0]["samples"], 1001);
  // The terminal line is the same JSON on one line.
  const std::string line = SummaryToLine(s);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(line), json);
}

TEST(SummarizeRunTest, BadLogsAreErrorsNamingTheColumn) {
  SyntheticWalk walk;
  const auto log = walk.Make(
      1, [](double) { return 0.0; }, [](double) { return 0.0; });
  std::vector<std::string> names = walk.names();
  names[walk.at("v_measured") + 1] = "v_meas";
  EXPECT_THAT(
      [&] {
        SummarizeRun(log, names, {{0, 0}}, Finished(1));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("the log has no column 'v_measured'")));
  names.resize(names.size() - 2);
  EXPECT_THAT(
      [&] {
        SummarizeRun(log, names, {{0, 0}}, Finished(1));
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("the log has samples of size 37 but 36 column names")));
  // An empty log is a summary with nothing measured, not an error.
  const RunSummary empty = SummarizeRun({}, walk.names(), {{0, 0}}, Finished(0));
  EXPECT_EQ(empty.log_samples, 0);
  EXPECT_FALSE(empty.fell);
}

// The heading against a profile's commanded heading: the torso turns from 0
// to 30 deg over the first 10 s; the command is 0, then 30 deg from 5 s.
TEST(SummarizeRunTest, HeadingErrorAgainstTheCommand) {
  SyntheticWalk walk;
  auto log = walk.Make(
      20, [](double) { return 0.5; }, [](double) { return 0.5; });
  for (std::size_t k = 0; k < log.size(); ++k) {
    const double yaw = std::min(log.times[k] / 10.0, 1.0) * 30.0 * M_PI / 180;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    Eigen::VectorXd& v = log.values[k];
    v[walk.at("base_qw")] = q.w();
    v[walk.at("base_qx")] = q.x();
    v[walk.at("base_qy")] = q.y();
    v[walk.at("base_qz")] = q.z();
  }
  const RunSummary s =
      SummarizeRun(log, walk.names(), {{0, 0.5, 0.0}, {5, 0.5, 30.0 * M_PI / 180}}, Finished(20));
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_NEAR(s.segments[1].commanded_heading_deg, 30.0, 1e-12);
  // The first segment: up to 15 deg at 5 s (counted 3-5 s: 15 deg); the
  // second: 15 deg at its start (30 - 15), counted from 8 s: 30 - 24 = 6 deg.
  EXPECT_NEAR(s.segments[0].max_heading_error_deg, 15.0, 0.01);
  EXPECT_NEAR(s.segments[1].max_heading_error_deg, 6.0, 0.01);
  EXPECT_NEAR(s.max_heading_error_deg, 15.0, 0.01);
  EXPECT_NEAR(s.final_heading_deg, 30.0, 1e-9);
  const auto json = nlohmann::json::parse(SummaryToJson(s));
  EXPECT_NEAR(json["max_heading_error_deg"].get<double>(), 15.0, 0.01);
  EXPECT_NEAR(json["segments"][1]["max_heading_error_deg"].get<double>(), 6.0, 0.01);
}

}  // namespace
}  // namespace marlo::sim
