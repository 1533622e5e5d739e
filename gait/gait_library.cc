#include "gait/gait_library.h"

#include "systems/framework/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace marlo::gait {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string StateName(const char* prefix, int i) {
  return std::string(prefix) + "_" + kJointNames[i];
}

// Every key of a record line, in the order written.
std::vector<std::string> RecordFieldNames() {
  std::vector<std::string> names = {"id",
                                    "task_index",
                                    "kind",
                                    "step_index",
                                    "step_count",
                                    "speed_index",
                                    "height_index",
                                    "transition_from",
                                    "transition_to",
                                    "perturbation_index"};
  for (const char* f : kFeatureNames) names.emplace_back(f);
  names.emplace_back("step_duration");
  for (int i = 0; i < kJointCount; ++i) names.push_back(StateName("q0", i));
  for (int i = 0; i < kJointCount; ++i) names.push_back(StateName("qdot0", i));
  for (int i = 0; i < kJointCount; ++i) names.push_back(StateName("q_end", i));
  for (int i = 0; i < kJointCount; ++i) names.push_back(StateName("qdot_end", i));
  names.emplace_back("theta_fit_error");
  names.emplace_back("cost");
  for (const char* m : kMarginNames) names.push_back(std::string("margin_") + m);
  for (const char* f :
       {"status", "solver_result", "solve_time", "solve_cpu_time", "start", "evaluations"}) {
    names.emplace_back(f);
  }
  for (const std::string& a : AlphaNames()) names.push_back(a);
  return names;
}

// Field readers that say which field is wrong and what was expected.
class FieldReader {
 public:
  FieldReader(const Json& object, const std::string& where) : object_(object), where_(where) {}

  const Json& Get(const std::string& key) const {
    auto it = object_.find(key);
    if (it == object_.end()) throw Error(key, "missing field");
    return *it;
  }
  double Number(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_number()) throw Error(key, "expected a finite number, found " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Error(key, "expected a finite number, found " + v.dump());
    return d;
  }
  // An integer in [lo, hi] (a wider one would wrap in an int).
  int Integer(const std::string& key, long long lo = std::numeric_limits<int>::min(),
              long long hi = std::numeric_limits<int>::max()) const {
    const Json& v = Get(key);
    if (!v.is_number_integer()) throw Error(key, "expected an integer, found " + v.dump());
    const bool in_range = v.is_number_unsigned()
                              ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                              : v.get<long long>() >= lo && v.get<long long>() <= hi;
    if (!in_range) {
      throw Error(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                           "], found " + v.dump());
    }
    return static_cast<int>(v.get<long long>());
  }
  // A finite number in [lo, hi], with its unit for messages.
  double Number(const std::string& key, double lo, double hi, const char* unit) const {
    const double d = Number(key);
    if (!(d >= lo && d <= hi)) {
      std::ostringstream out;
      out << "expected a number in [" << lo << ", " << hi << "] " << unit << ", found "
          << Get(key).dump();
      throw Error(key, out.str());
    }
    return d;
  }
  std::string Text(const std::string& key) const {
    const Json& v = Get(key);
    if (!v.is_string()) throw Error(key, "expected a string, found " + v.dump());
    return v.get<std::string>();
  }
  std::runtime_error Error(const std::string& key, const std::string& what) const {
    return std::runtime_error(where_ + ": field '" + key + "': " + what);
  }

 private:
  const Json& object_;
  const std::string& where_;
};

bool RecordLess(const GaitRecord& a, const GaitRecord& b) {
  if (a.task_index != b.task_index) return a.task_index < b.task_index;
  if (a.step_index != b.step_index) return a.step_index < b.step_index;
  return a.id < b.id;
}

}  // namespace

fs::path SidecarPath(const fs::path& library) {
  if (library.extension() != ".jsonl") {
    throw std::invalid_argument("gait library '" + library.string() +
                                "': expected a file name ending in .jsonl");
  }
  fs::path p = library;
  return p.replace_extension(".meta.json");
}

fs::path FailureLogPath(const fs::path& library) {
  SidecarPath(library);  // validates the extension
  fs::path p = library;
  return p.replace_extension(".failed.jsonl");
}

std::string GaitRecordToJsonLine(const GaitRecord& r) {
  Json j;
  j["id"] = r.id;
  j["task_index"] = r.task_index;
  j["kind"] = std::string(ToString(r.kind));
  j["step_index"] = r.step_index;
  j["step_count"] = r.step_count;
  j["speed_index"] = r.speed_index;
  j["height_index"] = r.height_index;
  j["transition_from"] = r.transition_from;
  j["transition_to"] = r.transition_to;
  j["perturbation_index"] = r.perturbation_index;
  j["stance_leg_angle"] = r.features.stance_leg_angle;
  j["stance_leg_rate"] = r.features.stance_leg_rate;
  j["previous_step_speed"] = r.features.previous_step_speed;
  j["commanded_speed"] = r.features.commanded_speed;
  j["terrain_height"] = r.features.terrain_height;
  j["step_duration"] = r.step_duration;
  for (int i = 0; i < kJointCount; ++i) j[StateName("q0", i)] = r.q0[i];
  for (int i = 0; i < kJointCount; ++i) j[StateName("qdot0", i)] = r.qdot0[i];
  for (int i = 0; i < kJointCount; ++i) j[StateName("q_end", i)] = r.q_end[i];
  for (int i = 0; i < kJointCount; ++i) j[StateName("qdot_end", i)] = r.qdot_end[i];
  j["theta_fit_error"] = r.theta_fit_error;
  j["cost"] = r.cost;
  for (int m = 0; m < kMarginCount; ++m) {
    j[std::string("margin_") + kMarginNames[m]] = r.margins[m];
  }
  j["status"] = r.status;
  j["solver_result"] = r.solver_result;
  j["solve_time"] = r.solve_time;
  j["solve_cpu_time"] = r.solve_cpu_time;
  j["start"] = r.start;
  j["evaluations"] = r.evaluations;
  const auto alpha_names = AlphaNames();
  for (int k = 0; k < kAlphaSize; ++k) j[alpha_names[k]] = r.alpha[k];
  // NaN would become null and be refused on reading: refuse it here already.
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_null() || (it->is_number_float() && !std::isfinite(it->get<double>()))) {
      throw std::invalid_argument("gait record '" + r.id + "': field '" + it.key() +
                                  "' is not a finite number");
    }
  }
  return j.dump();
}

GaitRecord GaitRecordFromJsonLine(std::string_view line, const std::string& where) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(where + ": not a JSON object: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(where + ": expected a JSON object per line");
  const FieldReader f(j, where);
  const std::vector<std::string> known = RecordFieldNames();
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
      throw f.Error(it.key(), "unknown field");
    }
  }
  GaitRecord r;
  r.id = f.Text("id");
  if (r.id.empty()) throw f.Error("id", "expected a non-empty id");
  r.task_index = f.Integer("task_index", 0, kMaxRecordIndex);
  try {
    r.kind = GaitKindFromString(f.Text("kind"));
  } catch (const std::invalid_argument& e) {
    throw f.Error("kind", e.what());
  }
  r.step_count = f.Integer("step_count", 1, kMaxStepCount);
  r.step_index = f.Integer("step_index", 0, r.step_count - 1);
  r.speed_index = f.Integer("speed_index", -1, kMaxRecordIndex);
  r.height_index = f.Integer("height_index", -1, kMaxRecordIndex);
  r.transition_from = f.Integer("transition_from", -1, kMaxRecordIndex);
  r.transition_to = f.Integer("transition_to", -1, kMaxRecordIndex);
  r.perturbation_index = f.Integer("perturbation_index", -1, kMaxRecordIndex);
  r.features.stance_leg_angle = f.Number("stance_leg_angle", -kMaxAngle, kMaxAngle, "rad");
  r.features.stance_leg_rate = f.Number("stance_leg_rate", -kMaxRate, kMaxRate, "rad/s");
  r.features.previous_step_speed = f.Number("previous_step_speed", -kMaxSpeed, kMaxSpeed, "m/s");
  r.features.commanded_speed = f.Number("commanded_speed", -kMaxSpeed, kMaxSpeed, "m/s");
  r.features.terrain_height =
      f.Number("terrain_height", -kMaxTerrainHeight, kMaxTerrainHeight, "m");
  r.step_duration = f.Number("step_duration", kMinStepDuration, kMaxStepDuration, "s");
  const auto angles = [&](const char* prefix, Vector5d& q) {
    for (int i = 0; i < kJointCount; ++i)
      q[i] = f.Number(StateName(prefix, i), -kMaxAngle, kMaxAngle, "rad");
  };
  const auto rates = [&](const char* prefix, Vector5d& qdot) {
    for (int i = 0; i < kJointCount; ++i)
      qdot[i] = f.Number(StateName(prefix, i), -kMaxRate, kMaxRate, "rad/s");
  };
  angles("q0", r.q0);
  rates("qdot0", r.qdot0);
  angles("q_end", r.q_end);
  rates("qdot_end", r.qdot_end);
  r.theta_fit_error = f.Number("theta_fit_error");
  r.cost = f.Number("cost");
  for (int m = 0; m < kMarginCount; ++m) {
    r.margins[m] = f.Number(std::string("margin_") + kMarginNames[m]);
  }
  r.status = f.Text("status");
  r.solver_result = f.Text("solver_result");
  r.solve_time = f.Number("solve_time");
  r.solve_cpu_time = f.Number("solve_cpu_time");
  r.start = f.Text("start");
  r.evaluations = f.Integer("evaluations", 0);
  const auto alpha_names = AlphaNames();
  // Bezier coefficients are joint angles: far outside a turn, a gait is no gait.
  for (int k = 0; k < kAlphaSize; ++k)
    r.alpha[k] = f.Number(alpha_names[k], -kMaxAngle, kMaxAngle, "rad");
  return r;
}

std::vector<GaitRecord> ReadGaitRecords(const fs::path& path, ReadReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("gait records '" + path.string() + "': cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<GaitRecord> records;
  ReadReport local;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    ++line_number;
    const std::size_t end = text.find('\n', begin);
    const bool last = end == std::string::npos || end + 1 >= text.size();
    const bool terminated = end != std::string::npos;
    const std::string_view line(text.data() + begin, (terminated ? end : text.size()) - begin);
    begin = terminated ? end + 1 : text.size();
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (!last) {
        throw std::runtime_error(path.string() + ":" + std::to_string(line_number) +
                                 ": empty line");
      }
      continue;
    }
    const std::string where = path.string() + ":" + std::to_string(line_number);
    if (last && !terminated) {
      // An append always writes the line and its newline in one call; no
      // newline means the write was cut short.
      local.torn_tail = true;
      local.message = where + ": torn last line (no newline), dropped";
      break;
    }
    // A complete last line that does not parse is damage, not a torn
    // append (an append writes the line and its newline at once): refused.
    records.push_back(GaitRecordFromJsonLine(line, where));
  }
  local.lines = records.size();
  if (local.torn_tail && report == nullptr) {
    // No caller that takes the records as they are may lose a gait unseen.
    throw std::runtime_error(local.message.substr(0, local.message.rfind(", dropped")) +
                             ": the file is incomplete (an interrupted build? run it again to "
                             "resume)");
  }
  if (report) *report = local;
  return records;
}

std::string SidecarJson(const std::string& spec_json, bool complete) {
  Json j;
  j["format"] = std::string(kGaitLibraryFormat);
  j["version"] = kGaitLibraryVersion;
  j["complete"] = complete;
  j["spec"] = Json::parse(spec_json);
  j["joint_order"] = std::vector<std::string>(kJointNames.begin(), kJointNames.end());
  j["alpha_layout"] = "alpha[6*i + k] = Bezier coefficient k of joint i (joint_order)";
  j["feature_names"] = std::vector<std::string>(kFeatureNames.begin(), kFeatureNames.end());
  const auto alpha = AlphaNames();
  j["alpha_names"] = std::vector<std::string>(alpha.begin(), alpha.end());
  j["margin_names"] = std::vector<std::string>(kMarginNames.begin(), kMarginNames.end());
  j["fields"] = RecordFieldNames();
  return j.dump(2) + "\n";
}

GaitLibrary LoadGaitLibrary(const fs::path& library, ReadReport* report) {
  const fs::path sidecar = SidecarPath(library);
  std::ifstream in(sidecar);
  if (!in) {
    throw std::runtime_error("gait library '" + library.string() + "': side-car '" +
                             sidecar.string() + "' is missing");
  }
  Json meta;
  try {
    meta = Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(sidecar.string() + ": not JSON: " + e.what());
  }
  const std::string where = sidecar.string();
  const FieldReader f(meta, where);
  if (f.Text("format") != kGaitLibraryFormat) {
    throw f.Error("format", "expected '" + std::string(kGaitLibraryFormat) + "', found '" +
                                f.Text("format") + "'");
  }
  const int version = f.Integer("version");
  if (version != kGaitLibraryVersion) {
    throw f.Error("version", "expected " + std::to_string(kGaitLibraryVersion) + ", found " +
                                 std::to_string(version));
  }
  const Json& alpha_names = f.Get("alpha_names");
  if (!alpha_names.is_array() || alpha_names.size() != kAlphaSize) {
    throw f.Error("alpha_names",
                  "expected " + std::to_string(kAlphaSize) + " names, found " +
                      std::to_string(alpha_names.is_array() ? alpha_names.size() : 0));
  }
  const auto expected = AlphaNames();
  for (int k = 0; k < kAlphaSize; ++k) {
    if (alpha_names[k] != expected[k]) {
      throw f.Error("alpha_names", "entry " + std::to_string(k) + ": expected '" + expected[k] +
                                       "', found " + alpha_names[k].dump());
    }
  }
  GaitLibrary out;
  out.spec_json = f.Get("spec").dump();
  if (meta.contains("complete")) {
    if (!meta["complete"].is_boolean()) {
      throw f.Error("complete", "expected true or false, found " + meta["complete"].dump());
    }
    out.complete = meta["complete"].get<bool>();
  }
  out.records = ReadGaitRecords(library, report);
  // A gait twice would count twice in verify and weigh twice in a fit.
  std::map<std::string, std::size_t> first_line;
  for (std::size_t k = 0; k < out.records.size(); ++k) {
    const auto [at, inserted] = first_line.emplace(out.records[k].id, k + 1);
    if (!inserted) {
      throw std::runtime_error(library.string() + ":" + std::to_string(k + 1) + ": id '" +
                               out.records[k].id + "' is already on line " +
                               std::to_string(at->second) + " (a duplicated record)");
    }
  }
  return out;
}

void WriteGaitLibrary(const fs::path& library, const GaitLibrary& gaits) {
  std::vector<GaitRecord> sorted = gaits.records;
  std::stable_sort(sorted.begin(), sorted.end(), RecordLess);
  std::string text;
  for (const GaitRecord& r : sorted) text += GaitRecordToJsonLine(r) + "\n";
  // Records first: a reader that finds a side-car finds its records.
  WriteFileAtomically(library, text);
  WriteFileAtomically(SidecarPath(library), SidecarJson(gaits.spec_json, gaits.complete));
}

GaitLibraryAppender::GaitLibraryAppender(const fs::path& library, const std::string& spec_json)
    : library_(library) {
  const fs::path sidecar = SidecarPath(library);
  const std::string canonical = Json::parse(spec_json).dump();
  spec_json_ = canonical;
  if (fs::exists(sidecar)) {
    const GaitLibrary present = LoadGaitLibrary(library_, &report_);
    if (Json::parse(present.spec_json) != Json::parse(canonical)) {
      throw std::runtime_error("gait library '" + library.string() +
                               "' was built from another spec; use a new --out or delete it");
    }
    existing_solved_ = present.records;
    // Incomplete until Finish (and without the torn tail, if any).
    WriteGaitLibrary(library_, GaitLibrary{canonical, present.records, false});
  } else {
    WriteGaitLibrary(library_, GaitLibrary{canonical, {}, false});
  }
  const fs::path failed = FailureLogPath(library_);
  if (fs::exists(failed)) {
    ReadReport failed_report;
    existing_failed_ = ReadGaitRecords(failed, &failed_report);
    if (failed_report.torn_tail) {
      std::string text;
      for (const GaitRecord& r : existing_failed_) text += GaitRecordToJsonLine(r) + "\n";
      WriteFileAtomically(failed, text);
    }
  }
  solved_file_ = OpenForAppend(library_);
  // The failure log is opened on the first failure: no empty files.
}

GaitLibraryAppender::~GaitLibraryAppender() {
  if (solved_file_) std::fclose(solved_file_);
  if (failed_file_) std::fclose(failed_file_);
}

std::FILE* GaitLibraryAppender::OpenForAppend(const fs::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "ab");
  if (!file) {
    throw std::runtime_error("cannot append to '" + path.string() + "': " + std::strerror(errno));
  }
  // A buffer larger than any record line, so each line leaves in one write.
  std::setvbuf(file, nullptr, _IOFBF, 1 << 16);
  return file;
}

void GaitLibraryAppender::Append(const GaitRecord& record) { Append(std::vector{record}); }

void GaitLibraryAppender::ReplaceSolved(const std::vector<GaitRecord>& solved) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fclose(solved_file_);
  solved_file_ = nullptr;
  WriteGaitLibrary(library_, GaitLibrary{spec_json_, solved, false});
  solved_file_ = OpenForAppend(library_);
}

void GaitLibraryAppender::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (solved_file_) std::fclose(solved_file_);
  solved_file_ = nullptr;
  if (failed_file_) std::fclose(failed_file_);
  failed_file_ = nullptr;
  ReadReport report;
  std::vector<GaitRecord> solved = ReadGaitRecords(library_, &report);
  WriteGaitLibrary(library_, GaitLibrary{spec_json_, std::move(solved), true});
}

void GaitLibraryAppender::ReplaceFailed(const std::vector<GaitRecord>& failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (failed_file_) std::fclose(failed_file_);
  failed_file_ = nullptr;
  std::string text;
  for (const GaitRecord& r : failed) text += GaitRecordToJsonLine(r) + "\n";
  WriteFileAtomically(FailureLogPath(library_), text);
}

void GaitLibraryAppender::Append(const std::vector<GaitRecord>& records) {
  if (records.empty()) return;
  std::string line;
  for (const GaitRecord& r : records) {
    if ((r.status == kStatusSolved) != (records.front().status == kStatusSolved)) {
      throw std::invalid_argument(
          "GaitLibraryAppender: records of one append mix solved and "
          "failed ones");
    }
    line += GaitRecordToJsonLine(r) + "\n";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!solved_file_) throw std::logic_error("GaitLibraryAppender: Append after Finish");
  const bool solved = records.front().status == kStatusSolved;
  if (!solved && !failed_file_) failed_file_ = OpenForAppend(FailureLogPath(library_));
  std::FILE* file = solved ? solved_file_ : failed_file_;
  // One write per line; the newline marks it complete (see ReadGaitRecords).
  if (std::fwrite(line.data(), 1, line.size(), file) != line.size() || std::fflush(file) != 0) {
    throw std::runtime_error("cannot append to '" + library_.string() +
                             "': " + std::strerror(errno));
  }
  ::fsync(::fileno(file));
}

}  // namespace marlo::gait
