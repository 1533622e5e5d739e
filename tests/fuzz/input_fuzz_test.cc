// A seeded mutation driver (libFuzzer's idea, without its engine: Debian's
// GCC build has none, and a fixed seed keeps the suite deterministic). Each
// target starts from the shipped files, mutates them (extreme numbers in
// place of numbers, flipped bytes, deleted, duplicated and truncated spans)
// and feeds every mutant to the reader. A reader must either accept the
// input, and then hold values it can use (checked per target), or refuse it
// with its own named error; anything else (another exception type, an empty
// message, an accepted value that is not finite or out of range) is a defect.
// Each test prints its inputs and defects; FUZZ_RUNS in the environment
// multiplies the number of inputs for a longer run by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "apps/marlo_sim/scenario.h"
#include "gait/gait_library.h"
#include "learning/policy_file.h"
#include "plants/model/urdf_loader.h"
#include "systems/hardware/marlo_packet.h"

namespace marlo {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(MARLO_SOURCE_DIR) / "models";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int RunsScale() {
  const char* text = std::getenv("FUZZ_RUNS");
  const int scale = text != nullptr ? std::atoi(text) : 1;
  return scale > 0 ? scale : 1;
}

// Text mutations that reach past a parser's syntax checks into its value checks.
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string Mutate(std::string text) {
    const int operations = 1 + Pick(3);
    for (int i = 0; i < operations && !text.empty(); ++i) {
      switch (Pick(7)) {
        case 0:
        case 1:
        case 2:
          ReplaceNumber(&text);
          break;
        case 3:
          text[Pick(text.size())] = static_cast<char>(Pick(256));
          break;
        case 4: {
          const std::size_t at = Pick(text.size());
          text.erase(at, Pick(std::min<std::size_t>(64, text.size() - at) + 1));
          break;
        }
        case 5: {
          // A duplicated line: a repeated key or record.
          const std::size_t at = text.rfind('\n', Pick(text.size()));
          const std::size_t begin = at == std::string::npos ? 0 : at + 1;
          const std::size_t end = text.find('\n', begin);
          const std::string line =
              text.substr(begin, end == std::string::npos ? std::string::npos : end - begin + 1);
          text.insert(begin, line.back() == '\n' ? line : line + "\n");
          break;
        }
        case 6:
          text.resize(Pick(text.size()));
          break;
      }
    }
    return text;
  }

 private:
  std::size_t Pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  void ReplaceNumber(std::string* text) {
    static const std::vector<std::string> kExtremes = {
        "1e300", "-1e300", "1e308", "1e-300", "-1e-300", "nan",         ".nan",       ".inf",
        "-.inf", "0",      "-0",    "-1",     "1e10",    "10000000000", "4294967296", "-2147483649",
        "1e30",  "1e9",    "3e38",  "\"\"",   "[]",      "{}",          "null",       "true"};
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < text->size(); ++i) {
      const char c = (*text)[i];
      const bool digit = c >= '0' && c <= '9';
      const bool after_digit =
          i > 0 && (((*text)[i - 1] >= '0' && (*text)[i - 1] <= '9') || (*text)[i - 1] == '.' ||
                    (*text)[i - 1] == '-' || (*text)[i - 1] == 'e');
      if (digit && !after_digit) starts.push_back(i > 0 && (*text)[i - 1] == '-' ? i - 1 : i);
    }
    if (starts.empty()) return;
    const std::size_t begin = starts[Pick(starts.size())];
    std::size_t end = begin + 1;
    while (end < text->size() &&
           std::string_view("0123456789.eE+-").find((*text)[end]) != std::string_view::npos) {
      ++end;
    }
    text->replace(begin, end - begin, kExtremes[Pick(kExtremes.size())]);
  }
  std::mt19937_64 rng_;
};

// What one target's run found.
struct FuzzReport {
  int inputs = 0, accepted = 0, refused = 0;
  std::vector<std::string> defects;  // "why: the input's first bytes"
};

// Feeds `runs` mutants of the seeds to `check`, which returns an empty string
// for an accepted, usable input, throws the reader's own error type for a
// refused one (caught by `refused`), and a defect's description otherwise.
FuzzReport Fuzz(const std::string& name, const std::vector<std::string>& seeds, int runs,
                std::uint64_t seed, const std::function<std::string(const std::string&)>& check,
                const std::function<bool(const std::exception&)>& refused) {
  Mutator mutator(seed);
  FuzzReport report;
  for (int i = 0; i < runs * RunsScale(); ++i) {
    const std::string input = mutator.Mutate(seeds[static_cast<std::size_t>(i) % seeds.size()]);
    ++report.inputs;
    std::string defect;
    try {
      defect = check(input);
      if (defect.empty()) ++report.accepted;
    } catch (const std::exception& e) {
      if (refused(e) && std::string(e.what()).size() > 0) {
        ++report.refused;
      } else {
        defect = std::string("unexpected ") + typeid(e).name() + ": " + e.what();
      }
    }
    if (!defect.empty() && report.defects.size() < 20) {
      report.defects.push_back(defect + "\n    input: " + input.substr(0, 300));
    }
  }
  std::printf("fuzz %s: %d inputs, %d accepted, %d refused with a named error, %zu defects\n",
              name.c_str(), report.inputs, report.accepted, report.refused, report.defects.size());
  return report;
}

void ExpectNoDefects(const FuzzReport& report) {
  EXPECT_GT(report.refused, 0);
  for (const std::string& defect : report.defects) ADD_FAILURE() << defect;
}

std::string FiniteOrDefect(double value, const std::string& what) {
  return std::isfinite(value) ? "" : what + " accepted as " + std::to_string(value);
}

TEST(InputFuzzTest, ScenarioReader) {
  std::vector<std::string> seeds;
  for (const char* name : {"planar_walk_0.4.yaml", "planar_speed_profile.yaml",
                           "planar_push_forward.yaml", "3d_slope_up10.yaml"}) {
    seeds.push_back(ReadText(kModels / "scenarios" / name));
  }
  seeds.push_back(
      "duration: 5\nterrain: {type: slope, angle_deg: 5, start: 1, height: 0.1}\n"
      "plant_options: {period: 0.001, stiffness: 2e6, friction: 0.6}\nlog_period: 0.001\n"
      "controller: {roll_kp: 400}\ninitial_perturbation: {d_theta: 1}\nseed: 3\n");
  const FuzzReport report = Fuzz(
      "scenario", seeds, 3000, 1,
      [](const std::string& text) {
        const sim::Scenario s =
            sim::ParseScenario(text, "fuzz.yaml", kModels / "scenarios", kModels);
        if (!(s.duration > 0 && s.duration <= sim::kMaxScenarioDuration)) {
          return "duration " + std::to_string(s.duration) + " accepted";
        }
        for (double x : {s.terrain.Height(0, 0), s.terrain.Height(7200, 0), s.log_period,
                         s.initial_speed, s.plant_options.contact.stiffness}) {
          if (std::string d = FiniteOrDefect(x, "a number"); !d.empty()) return d;
        }
        if (std::abs(s.terrain.Height(0, 0)) > 1e4) return std::string("a terrain 10 km up");
        for (std::size_t k = 1; k < s.speed_profile.size(); ++k) {
          if (!(s.speed_profile[k].start > s.speed_profile[k - 1].start)) {
            return std::string("a speed profile out of order");
          }
        }
        return std::string();
      },
      [](const std::exception& e) {
        return dynamic_cast<const sim::ScenarioError*>(&e) != nullptr &&
               std::string(e.what()).rfind("fuzz.yaml", 0) == 0;
      });
  ExpectNoDefects(report);
}

TEST(InputFuzzTest, GaitLibraryReader) {
  std::vector<std::string> seeds;
  {
    std::ifstream in(kModels / "gaits" / "train_transition.jsonl");
    std::string line, three;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) three += line + "\n";
    seeds.push_back(three);
  }
  const fs::path dir = fs::temp_directory_path() / "marlo_fuzz_gait_library";
  fs::create_directories(dir);
  const fs::path file = dir / "fuzz.jsonl";
  const FuzzReport report = Fuzz(
      "gait library", seeds, 1500, 2,
      [&](const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
        const std::vector<gait::GaitRecord> records = gait::ReadGaitRecords(file);
        for (const gait::GaitRecord& r : records) {
          // What was read is what would be written: no wrapped integer, no
          // value the writer would refuse.
          const gait::GaitRecord back =
              gait::GaitRecordFromJsonLine(gait::GaitRecordToJsonLine(r), "round trip");
          if (back.task_index != r.task_index || back.alpha != r.alpha) {
            return std::string("a record that does not round-trip");
          }
          if (!(r.step_duration >= gait::kMinStepDuration &&
                r.step_duration <= gait::kMaxStepDuration)) {
            return "step_duration " + std::to_string(r.step_duration) + " accepted";
          }
        }
        return std::string();
      },
      [](const std::exception& e) {
        return dynamic_cast<const std::runtime_error*>(&e) != nullptr &&
               std::string(e.what()).find("fuzz.jsonl") != std::string::npos;
      });
  fs::remove_all(dir);
  ExpectNoDefects(report);
}

TEST(InputFuzzTest, PolicyReader) {
  std::vector<std::string> seeds;
  for (const char* name : {"speed_li.json", "speed_nn.json", "terrain_bili.json"}) {
    seeds.push_back(ReadText(kModels / "policies" / name));
  }
  const fs::path dir = fs::temp_directory_path() / "marlo_fuzz_policy";
  fs::create_directories(dir);
  const fs::path file = dir / "fuzz.json";
  const FuzzReport report = Fuzz(
      "policy", seeds, 600, 3,
      [&](const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
        const learning::PolicyFile policy = learning::ReadPolicyFile(file);
        const learning::Regressor& r = *policy.regressor;
        // Usable: a prediction anywhere in the trained range is finite.
        for (double t : {0.0, 0.37, 1.0}) {
          const Eigen::VectorXd x = r.feature_min() + t * (r.feature_max() - r.feature_min());
          if (!r.Predict(x).allFinite()) return std::string("a policy predicting non-finite alpha");
        }
        return std::string();
      },
      [](const std::exception& e) {
        return dynamic_cast<const std::invalid_argument*>(&e) != nullptr &&
               std::string(e.what()).find("fuzz.json") != std::string::npos;
      });
  fs::remove_all(dir);
  ExpectNoDefects(report);
}

TEST(InputFuzzTest, UrdfLoader) {
  const std::vector<std::string> seeds = {ReadText(kModels / "marlo" / "marlo.urdf"),
                                          ReadText(kModels / "test" / "double_pendulum.urdf")};
  const FuzzReport report = Fuzz(
      "urdf", seeds, 300, 4,
      [](const std::string& text) {
        const plants::RobotDescription robot = plants::ParseRobotDescription(text, "fuzz.urdf");
        for (const plants::Link& link : robot.links) {
          if (link.has_inertial &&
              (!(link.inertial.mass > 0) || !std::isfinite(link.inertial.mass))) {
            return "link '" + link.name + "' with mass " + std::to_string(link.inertial.mass);
          }
        }
        return std::string();
      },
      [](const std::exception& e) {
        return dynamic_cast<const plants::UrdfError*>(&e) != nullptr &&
               std::string(e.what()).find("fuzz.urdf") != std::string::npos;
      });
  ExpectNoDefects(report);
}

// Packets: mutated bytes, and mutated payloads under a recomputed CRC (so
// the field checks, not only the checksum, see them). Decoding never throws.
TEST(InputFuzzTest, PacketDecoder) {
  systems::SensorPacket sensor;
  sensor.message.sequence = 7;
  sensor.message.time = 1.25;
  sensor.message.imu_orientation = {1, 0, 0, 0};
  systems::CommandPacket command;
  command.sequence = 3;
  command.mode = systems::CommandMode::kRun;
  const std::vector<std::vector<std::uint8_t>> seeds = {systems::EncodeSensorPacket(sensor),
                                                        systems::EncodeCommandPacket(command)};
  std::mt19937_64 rng(5);
  int inputs = 0, accepted = 0;
  std::vector<std::string> defects;
  const int runs = 20000 * RunsScale();
  for (int i = 0; i < runs; ++i) {
    std::vector<std::uint8_t> bytes = seeds[static_cast<std::size_t>(i) % 2];
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k)
      bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    if (rng() % 4 == 0) bytes.resize(rng() % (bytes.size() + 8), 0);
    if (i % 2 == 0 && bytes.size() > systems::kPacketHeaderSize) {
      const std::uint32_t crc =
          systems::Crc32(std::span(bytes).subspan(systems::kPacketHeaderSize));
      for (int b = 0; b < 4; ++b) bytes[12 + b] = static_cast<std::uint8_t>(crc >> (8 * b));
    }
    ++inputs;
    try {
      const auto s = systems::DecodeSensorPacket(bytes);
      const auto c = systems::DecodeCommandPacket(bytes);
      if (s.ok()) {
        ++accepted;
        if (!std::isfinite(s.packet.message.time)) defects.push_back("a sensor time not finite");
      } else if (s.error.empty()) {
        defects.push_back("a refusal without a reason");
      }
      if (c.ok()) {
        ++accepted;
        for (double t : c.packet.motor_torque) {
          if (!std::isfinite(t)) defects.push_back("a command torque not finite");
        }
        if (static_cast<std::uint32_t>(c.packet.mode) > 2) defects.push_back("an unknown mode");
      }
    } catch (const std::exception& e) {
      defects.push_back(std::string("decoding threw: ") + e.what());
    }
  }
  std::printf("fuzz packet: %d inputs (each decoded as both kinds), %d accepted, %zu defects\n",
              inputs, accepted, defects.size());
  for (std::size_t k = 0; k < std::min<std::size_t>(defects.size(), 20); ++k) {
    ADD_FAILURE() << defects[k];
  }
}

}  // namespace
}  // namespace marlo
