#include "gait/gait_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace marlo::gait {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("marlo_gait_library_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

GaitRecord SampleRecord(int task, double v) {
  GaitRecord r;
  r.id = "periodic/v" + std::to_string(v);
  r.task_index = task;
  r.kind = GaitKind::kPeriodic;
  r.speed_index = task;
  r.height_index = 0;
  r.features = {0.1, -0.9, v, v, 0.05};
  for (int k = 0; k < kAlphaSize; ++k) r.alpha[k] = 0.01 * k - 0.1 * task + 1.0 / 3.0;
  r.q0 << 0.1, 0.2, -0.3, 1.9, 1.5;
  r.qdot0 << -0.7, 0.8, 1.1, 0.2, -2.0;
  r.theta_fit_error = 1e-5;
  r.cost = 12.5;
  for (int m = 0; m < kMarginCount; ++m) r.margins[m] = 0.1 * m + 1e-9;
  r.status = std::string(kStatusSolved);
  r.solver_result = "XTOL_REACHED";
  r.solve_time = 0.123;
  r.evaluations = 77;
  return r;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

TEST(GaitLibraryTest, RecordRoundTripsExactly) {
  const GaitRecord r = SampleRecord(3, 0.2);
  const GaitRecord back = GaitRecordFromJsonLine(GaitRecordToJsonLine(r), "x");
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.task_index, 3);
  EXPECT_EQ(back.kind, GaitKind::kPeriodic);
  EXPECT_EQ(back.alpha, r.alpha);  // bit-exact: doubles are written round-trip
  EXPECT_EQ(back.q0, r.q0);
  EXPECT_EQ(back.qdot0, r.qdot0);
  EXPECT_EQ(back.margins, r.margins);
  EXPECT_EQ(back.features.terrain_height, 0.05);
  EXPECT_EQ(back.status, "solved");
  EXPECT_EQ(back.evaluations, 77);
}

TEST(GaitLibraryTest, LineIsFlatSoPandasGetsOneColumnPerField) {
  const auto j = nlohmann::json::parse(GaitRecordToJsonLine(SampleRecord(0, 0.4)));
  for (auto it = j.begin(); it != j.end(); ++it) {
    EXPECT_TRUE(it->is_primitive()) << it.key();
  }
  EXPECT_TRUE(j.contains("alpha_qKA_sw_5"));
  EXPECT_TRUE(j.contains("margin_periodicity"));
  EXPECT_TRUE(j.contains("stance_leg_angle"));
}

TEST(GaitLibraryTest, WritesAtomicallySortedAndLoadsBack) {
  const fs::path dir = TempDir("write");
  const fs::path lib = dir / "lib.jsonl";
  GaitLibrary gaits;
  gaits.spec_json = R"({"kind":"periodic_grid"})";
  gaits.records = {SampleRecord(2, 0.4), SampleRecord(0, 0.0), SampleRecord(1, 0.2)};
  WriteGaitLibrary(lib, gaits);
  EXPECT_TRUE(fs::exists(dir / "lib.meta.json"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2) << "a temp file was left behind";
  ReadReport report;
  const GaitLibrary back = LoadGaitLibrary(lib, &report);
  ASSERT_EQ(back.records.size(), 3u);
  EXPECT_FALSE(report.torn_tail);
  EXPECT_EQ(back.records[0].task_index, 0);
  EXPECT_EQ(back.records[2].task_index, 2);
  EXPECT_EQ(nlohmann::json::parse(back.spec_json)["kind"], "periodic_grid");
  const auto meta = nlohmann::json::parse(ReadText(dir / "lib.meta.json"));
  EXPECT_EQ(meta["version"], kGaitLibraryVersion);
  EXPECT_EQ(meta["alpha_names"].size(), 30u);
  EXPECT_EQ(meta["joint_order"][1], "qLA_st");
  fs::remove_all(dir);
}

TEST(GaitLibraryTest, RefusesWrongVersionAndWrongAlphaSize) {
  const fs::path dir = TempDir("version");
  const fs::path lib = dir / "lib.jsonl";
  WriteGaitLibrary(lib, GaitLibrary{"{}", {SampleRecord(0, 0)}});
  auto meta = nlohmann::json::parse(ReadText(dir / "lib.meta.json"));
  meta["version"] = 99;
  WriteText(dir / "lib.meta.json", meta.dump());
  try {
    LoadGaitLibrary(lib);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lib.meta.json: field 'version': expected 1, found 99"),
              std::string::npos)
        << e.what();
  }
  meta["version"] = kGaitLibraryVersion;
  meta["alpha_names"].erase(meta["alpha_names"].end() - 1);
  WriteText(dir / "lib.meta.json", meta.dump());
  try {
    LoadGaitLibrary(lib);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'alpha_names': expected 30 names, found 29"),
              std::string::npos)
        << e.what();
  }
  fs::remove(dir / "lib.meta.json");
  EXPECT_THROW(LoadGaitLibrary(lib), std::runtime_error);
  EXPECT_THROW(SidecarPath("lib.csv"), std::invalid_argument);
  fs::remove_all(dir);
}

std::string ErrorOf(const std::string& line) {
  try {
    GaitRecordFromJsonLine(line, "lib.jsonl:4");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(GaitLibraryTest, RefusesMissingFieldsNaNAndWrongTypesNamingLineAndField) {
  auto j = nlohmann::json::parse(GaitRecordToJsonLine(SampleRecord(0, 0)));
  auto missing = j;
  missing.erase("alpha_theta_3");
  EXPECT_EQ(ErrorOf(missing.dump()), "lib.jsonl:4: field 'alpha_theta_3': missing field");
  auto nan = j;
  nan["cost"] = nullptr;  // what a NaN becomes in JSON
  EXPECT_EQ(ErrorOf(nan.dump()), "lib.jsonl:4: field 'cost': expected a finite number, found null");
  auto text = j;
  text["q0_theta"] = "0.1";
  EXPECT_EQ(ErrorOf(text.dump()),
            "lib.jsonl:4: field 'q0_theta': expected a finite number, found \"0.1\"");
  auto kind = j;
  kind["kind"] = "walking";
  EXPECT_NE(ErrorOf(kind.dump()).find("field 'kind': gait kind: expected one of"),
            std::string::npos);
  auto extra = j;
  extra["alpha_theta_6"] = 1.0;
  EXPECT_EQ(ErrorOf(extra.dump()), "lib.jsonl:4: field 'alpha_theta_6': unknown field");
  GaitRecord bad = SampleRecord(0, 0);
  bad.alpha[4] = NAN;
  EXPECT_THROW(GaitRecordToJsonLine(bad), std::invalid_argument);
}

TEST(GaitLibraryTest, BadLineInTheMiddleIsAnErrorWithItsLineNumber) {
  const fs::path dir = TempDir("middle");
  const fs::path file = dir / "r.jsonl";
  const std::string good = GaitRecordToJsonLine(SampleRecord(0, 0));
  WriteText(file, good + "\n{\"id\": 1}\n" + good + "\n");
  try {
    ReadGaitRecords(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl:2: field 'id': expected a string"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(GaitLibraryTest, TornLastLineIsReportedAndDropped) {
  const fs::path dir = TempDir("torn");
  const fs::path file = dir / "r.jsonl";
  const std::string good = GaitRecordToJsonLine(SampleRecord(0, 0));
  WriteText(file, good + "\n" + good.substr(0, good.size() / 2));
  ReadReport report;
  const auto records = ReadGaitRecords(file, &report);
  EXPECT_EQ(records.size(), 1u);
  EXPECT_TRUE(report.torn_tail);
  EXPECT_NE(report.message.find("r.jsonl:2: torn last line"), std::string::npos) << report.message;
  fs::remove_all(dir);
}

TEST(GaitLibraryTest, AppenderResumesAfterATornAppend) {
  const fs::path dir = TempDir("append");
  const fs::path lib = dir / "lib.jsonl";
  const std::string spec = R"({"kind":"periodic_grid","n":2})";
  {
    GaitLibraryAppender out(lib, spec);
    EXPECT_TRUE(out.existing_solved().empty());
    out.Append(SampleRecord(0, 0.0));
    GaitRecord failed = SampleRecord(1, 0.2);
    failed.status = "not_converged";
    out.Append(failed);
  }
  // Simulate a crash in the middle of the next append.
  {
    std::ofstream torn(lib, std::ios::app);
    torn << GaitRecordToJsonLine(SampleRecord(2, 0.4)).substr(0, 100);
  }
  {
    GaitLibraryAppender out(lib, spec);
    EXPECT_TRUE(out.report().torn_tail);
    ASSERT_EQ(out.existing_solved().size(), 1u);
    ASSERT_EQ(out.existing_failed().size(), 1u);
    EXPECT_EQ(out.existing_failed()[0].status, "not_converged");
    out.Append(SampleRecord(2, 0.4));
  }
  ReadReport report;
  const GaitLibrary back = LoadGaitLibrary(lib, &report);
  EXPECT_FALSE(report.torn_tail);
  ASSERT_EQ(back.records.size(), 2u);
  EXPECT_EQ(back.records[1].task_index, 2);
  EXPECT_THROW(GaitLibraryAppender(lib, R"({"kind":"other"})"), std::runtime_error);
  fs::remove_all(dir);
}

// A record line with one field replaced by `value` (JSON text).
std::string LineWith(const std::string& field, const std::string& value) {
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(GaitRecordToJsonLine(SampleRecord(0, 0)));
  j[field] = nlohmann::ordered_json::parse(value);
  return j.dump();
}

std::string RecordError(const std::string& line) {
  try {
    GaitRecordFromJsonLine(line, "lib.jsonl:7");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(GaitLibraryTest, RefusesValuesNoGaitHasNamingTheField) {
  EXPECT_EQ(RecordError(LineWith("step_duration", "1e300")),
            "lib.jsonl:7: field 'step_duration': expected a number in [0.05, 5] s, found 1e+300");
  EXPECT_EQ(RecordError(LineWith("step_duration", "1e-300")),
            "lib.jsonl:7: field 'step_duration': expected a number in [0.05, 5] s, found 1e-300");
  EXPECT_THAT(RecordError(LineWith("alpha_theta_0", "1e30")),
              ::testing::HasSubstr("field 'alpha_theta_0': expected a number in [-12.5664, "
                                   "12.5664] rad, found 1e+30"));
  EXPECT_THAT(RecordError(LineWith("alpha_qKA_sw_5", "1e300")),
              ::testing::HasSubstr("field 'alpha_qKA_sw_5': expected a number in"));
  EXPECT_EQ(RecordError(LineWith("task_index", "10000000000")),
            "lib.jsonl:7: field 'task_index': expected an integer in [0, 1000000000], found "
            "10000000000");
  EXPECT_EQ(RecordError(LineWith("step_index", "3")),
            "lib.jsonl:7: field 'step_index': expected an integer in [0, 0], found 3");
  EXPECT_THAT(RecordError(LineWith("qdot0_theta", "1e9")),
              ::testing::HasSubstr("field 'qdot0_theta': expected a number in [-100, 100] rad/s"));
  EXPECT_EQ(RecordError(LineWith("id", "\"\"")),
            "lib.jsonl:7: field 'id': expected a non-empty id");
}

GaitLibrary WriteAndLoad(const fs::path& dir, const std::string& records_text) {
  const fs::path lib = dir / "lib.jsonl";
  WriteGaitLibrary(lib, GaitLibrary{"{}", {}});
  WriteText(lib, records_text);
  return LoadGaitLibrary(lib);
}

std::string LoadError(const fs::path& dir, const std::string& records_text) {
  try {
    WriteAndLoad(dir, records_text);
  } catch (const std::runtime_error& e) {
    return std::string(e.what()).substr(dir.string().size() + 1);
  }
  return "accepted";
}

TEST(GaitLibraryTest, RefusesADuplicatedRecord) {
  const fs::path dir = TempDir("duplicate");
  const std::string a = GaitRecordToJsonLine(SampleRecord(0, 0.0));
  const std::string b = GaitRecordToJsonLine(SampleRecord(1, 0.2));
  EXPECT_EQ(LoadError(dir, a + "\n" + b + "\n" + a + "\n"),
            "lib.jsonl:3: id 'periodic/v0.000000' is already on line 1 (a duplicated record)");
  fs::remove_all(dir);
}

// Only a torn append (no newline) may be dropped, and only by a reader that
// is told (the appender, merge, verify); every other reader refuses it.
TEST(GaitLibraryTest, ADamagedOrTornLastLineIsNeverDroppedUnseen) {
  const fs::path dir = TempDir("last_line");
  const std::string good = GaitRecordToJsonLine(SampleRecord(0, 0.0));
  std::string nan_line = LineWith("cost", "1");
  nan_line.replace(nan_line.find("\"cost\":1"), 8, "\"cost\":NaN");
  EXPECT_THAT(LoadError(dir, good + "\n" + nan_line + "\n"),
              ::testing::StartsWith("lib.jsonl:2: not a JSON object: "));
  EXPECT_EQ(LoadError(dir, good + "\n" + good.substr(0, 50)),
            "lib.jsonl:2: torn last line (no newline): the file is incomplete (an interrupted "
            "build? run it again to resume)");
  fs::remove_all(dir);
}

TEST(GaitLibraryTest, ALibraryIsIncompleteUntilItsBuildFinishesAndThenSorted) {
  const fs::path dir = TempDir("complete");
  const fs::path lib = dir / "lib.jsonl";
  {
    GaitLibraryAppender out(lib, "{}");
    out.Append(SampleRecord(2, 0.4));
    out.Append(SampleRecord(0, 0.0));
    EXPECT_FALSE(LoadGaitLibrary(lib).complete);
    out.Finish();
  }
  const GaitLibrary done = LoadGaitLibrary(lib);
  EXPECT_TRUE(done.complete);
  ASSERT_EQ(done.records.size(), 2u);
  EXPECT_EQ(done.records[0].task_index, 0);  // sorted by (task_index, step_index)
  EXPECT_EQ(done.records[1].task_index, 2);
  {
    GaitLibraryAppender resumed(lib, "{}");  // a resumed build: incomplete again
    EXPECT_FALSE(LoadGaitLibrary(lib).complete);
  }
  // A side-car without the key (older libraries) is complete.
  nlohmann::json meta = nlohmann::json::parse(ReadText(SidecarPath(lib)));
  meta.erase("complete");
  WriteText(SidecarPath(lib), meta.dump());
  EXPECT_TRUE(LoadGaitLibrary(lib).complete);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace marlo::gait
