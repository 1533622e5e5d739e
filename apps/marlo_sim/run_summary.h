#pragma once
// What a walking run achieved, computed from its log (the VectorLog of the
// simulation's log sink, columns diagrams::WalkingLogColumns()) and from what
// the simulator reported; and the fall test shared by the summary and the
// fall monitor (apps/marlo_sim/fall_monitor.h).
//
// Speed tracking: the commanded-speed profile is split into segments (one
// per profile entry, ending where the next starts or the run ends). In each
// segment only the samples from start + settle_time on are counted, so the
// controller has time to reach the new speed; each counted sample compares
// v_measured (the average speed of the last step) with the segment's
// commanded speed. Samples are taken at the log period, so these are time
// averages.

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "diagrams/walking_simulation.h"
#include "systems/primitives/vector_log_sink.h"

namespace marlo::sim {

// The robot has fallen when its torso (the torso frame origin, midway
// between the hip hinges) is closer to the terrain under it than
// min_torso_height, or its pitch or roll exceeds max_tilt_deg. Walking keeps
// the hips at 0.7-0.9 m and the torso within a few degrees of upright.
struct FallCriteria {
  double min_torso_height = 0.55;  // m above Terrain::Height under the torso
  double max_tilt_deg = 60;        // |pitch| and |roll|
};

// Pitch (the right-hand rotation about world y: positive leans the torso
// forward, towards +x) and roll (about x) of a torso orientation, as the
// Z-Y-X (yaw, pitch, roll) decomposition gives them, in degrees.
struct TorsoTilt {
  double pitch_deg = 0;
  double roll_deg = 0;
};
TorsoTilt TiltOf(const Eigen::Quaterniond& orientation);
// Heading (yaw about world z, the Z-Y-X decomposition's first angle), rad.
double YawOf(const Eigen::Quaterniond& orientation);

// nullopt when upright; else why the robot counts as fallen, with numbers.
std::optional<std::string> DetectFall(double torso_height_above_terrain,
                                      const Eigen::Quaterniond& orientation,
                                      const FallCriteria& criteria = {});

// What the simulator said about the run.
struct RunInfo {
  double end_time = 0;  // s, simulated time reached
  bool stopped_by_monitor = false;
  std::string stop_reason;
  bool fall_detected = false;  // the fall monitor stopped the run
  double wall_time_s = 0;
  double realtime_factor = 0;
  std::string error;  // an exception that ended the run early, or "interrupted"
};

struct SummaryOptions {
  double settle_time = 3.0;  // s at the start of each segment not counted
  FallCriteria fall;
};

struct SegmentSummary {
  double start = 0, end = 0;   // s
  double commanded_speed = 0;  // m/s
  double counted_from = 0;     // s, start + settle_time
  int samples = 0;             // counted samples (0: the segment was too short)
  double mean_error_mps = 0;   // mean of v_measured - v_cmd over the counted samples
  double rmse_mps = 0;
  double max_abs_error_mps = 0;
  double commanded_heading_deg = 0;
  // Largest |torso yaw - commanded heading| over the counted samples (deg).
  double max_heading_error_deg = 0;
};

struct RunSummary {
  std::string scenario;  // its name, for the reader of summary.json
  bool fell = false;
  std::string fall_reason;     // empty unless fell
  double fall_time_s = -1;     // first log time a fall was seen (-1: none)
  double duration_s = 0;       // simulated time covered
  double distance_m = 0;       // torso displacement along world x (signed, forward +)
  double lateral_drift_m = 0;  // torso displacement along world y
  int steps = 0;
  double mean_speed_mps = 0;  // distance_m / the time the log covers
  double speed_rmse_mps = 0;  // over the counted samples of all segments; NaN if none
  int speed_samples = 0;
  std::vector<SegmentSummary> segments;
  double max_motor_torque_nm = 0;  // largest |tau| of any motor, motor side
  double min_torso_height_m = 0;   // above the terrain under the torso
  double max_tilt_deg = 0;         // largest |pitch| or |roll|
  // Largest |torso yaw - commanded heading| over the whole run, and the
  // torso's yaw at its end (deg; ground truth, wrapped to +-180).
  double max_heading_error_deg = 0;
  double final_heading_deg = 0;
  double max_push_force_n = 0;
  double realtime_factor = 0;
  double wall_time_s = 0;
  int log_samples = 0;
  bool stopped_by_monitor = false;
  std::string stop_reason;
  std::string error;  // empty when the run ended normally
  // --benchmark only: wall time of one control period of the closed loop.
  std::optional<double> tick_p50_us, tick_p99_us;
};

// The summary built one sample at a time, so a run of any length is
// summarized without keeping its log (RunScenario streams it to disk).
// Add throws std::invalid_argument naming a column that the log lacks or a
// sample of the wrong size; `columns` as SummarizeRun's.
class RunSummaryAccumulator {
 public:
  RunSummaryAccumulator(std::vector<std::string> columns,
                        std::vector<diagrams::SpeedSegment> speed_profile,
                        SummaryOptions options = {});
  void Add(double time, const Eigen::VectorXd& values);
  // The summary of the samples added so far and of what the simulator said.
  RunSummary Finish(const RunInfo& info) const;
  long samples() const { return samples_; }

 private:
  struct Indices {
    int base_x, base_y, base_z, qw, qx, qy, qz, step, v_measured, terrain, push_x, push_y, push_z;
    std::vector<int> torques;
  };
  std::vector<std::string> columns_;
  std::vector<diagrams::SpeedSegment> profile_;
  SummaryOptions options_;
  std::optional<Indices> index_;  // set by the first sample
  long samples_ = 0;
  Eigen::VectorXd first_, last_;
  double first_time_ = 0, last_time_ = 0;
  // Per profile segment: counted samples, sums of errors and squares, max |error|.
  std::vector<int> segment_samples_;
  std::vector<double> sum_error_, sum_squared_, max_abs_error_;
  std::vector<double> max_heading_error_;                 // deg, over the counted samples
  double max_heading_error_all_ = 0, final_heading_ = 0;  // deg
  double total_squared_ = 0;
  int speed_samples_ = 0;
  bool fell_ = false;
  std::string fall_reason_;
  double fall_time_ = -1;
  double min_height_ = std::numeric_limits<double>::infinity();
  double max_tilt_ = 0, max_torque_ = 0, max_push_ = 0;
};

// Throws std::invalid_argument naming a column that the log lacks or a
// sample of the wrong size. `columns` names the log's values, one per
// element ("time", when it comes first and the values are one shorter, is the
// log's time stamps).
RunSummary SummarizeRun(const systems::VectorLog& log, const std::vector<std::string>& columns,
                        const std::vector<diagrams::SpeedSegment>& speed_profile,
                        const RunInfo& info, const SummaryOptions& options = {});

// JSON text (non-finite numbers become null).
std::string SummaryToJson(const RunSummary& summary, int indent = 2);
// One line, for the terminal.
std::string SummaryToLine(const RunSummary& summary);

}  // namespace marlo::sim
