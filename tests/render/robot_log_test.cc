#include "render/robot_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

constexpr char kHeader[] =
    "time,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,q_right_motor_a,q_right_motor_b,"
    "q_right_hip,q_left_motor_a,q_left_motor_b,q_left_hip,v_cmd,v_measured,extra\n";

TEST(RobotLogTest, ReadsTheColumnsByNameAndInterpolates) {
  const auto folder = testing::FreshTestFolder();
  const double c = std::cos(std::numbers::pi / 4), s = std::sin(std::numbers::pi / 4);
  testing::WriteText(folder / "log.csv",
                     std::string(kHeader) + "0,0,0,0.9,1,0,0,0,0.1,0.2,0.3,0.4,0.5,0.6,0.5,,7\n" +
                         "1,1,0,1.1," + std::to_string(c) + ",0,0," + std::to_string(s) +
                         ",0.3,0.4,0.5,0.6,0.7,0.8,0.5,nan,7\n");
  const RobotLog log = RobotLog::ReadCsv(folder / "log.csv");
  ASSERT_EQ(log.samples().size(), 2u);
  EXPECT_DOUBLE_EQ(log.start_time(), 0);
  EXPECT_DOUBLE_EQ(log.end_time(), 1);
  EXPECT_EQ(log.samples()[0].commanded_speed, 0.5);
  EXPECT_FALSE(log.samples()[0].measured_speed);  // empty field
  EXPECT_FALSE(log.samples()[1].measured_speed);  // nan
  const RobotLogSample middle = log.At(0.25);
  EXPECT_NEAR(middle.base_position.x(), 0.25, 1e-12);
  EXPECT_NEAR(middle.base_position.z(), 0.95, 1e-12);
  EXPECT_NEAR(middle.motor_angles[0], 0.15, 1e-12);
  EXPECT_NEAR(middle.motor_angles[5], 0.65, 1e-12);
  // Slerp: a quarter of a 90 degree yaw.
  const double yaw = Eigen::AngleAxisd(middle.base_orientation).angle();
  EXPECT_NEAR(yaw, std::numbers::pi / 8, 1e-9);
  EXPECT_NEAR(log.At(-5).base_position.x(), 0, 1e-12);  // clamped
  EXPECT_NEAR(log.At(9).base_position.x(), 1, 1e-12);
}

TEST(RobotLogTest, NamesEveryMissingColumn) {
  const auto folder = testing::FreshTestFolder();
  testing::WriteText(folder / "log.csv",
                     "time,base_x,base_y,base_z,base_qw,base_qx,base_qy,"
                     "base_qz,q_right_motor_a,q_right_motor_b,q_left_hip\n0,"
                     "0,0,0,1,0,0,0,0,0,0\n");
  EXPECT_THAT([&] { RobotLog::ReadCsv(folder / "log.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("log.csv: missing required column(s) q_right_hip, q_left_motor_a, "
                            "q_left_motor_b")));
}

TEST(RobotLogTest, ReportsTheLineAndColumnOfABadValue) {
  const auto folder = testing::FreshTestFolder();
  testing::WriteText(folder / "log.csv", std::string(kHeader) +
                                             "0,0,0,0.9,1,0,0,0,0,0,0,0,0,0,0,0,0\n"
                                             "0.1,0,0,abc,1,0,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_THAT([&] { RobotLog::ReadCsv(folder / "log.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("line 3, column base_z: expected a finite number, found 'abc'")));
  testing::WriteText(folder / "short.csv", std::string(kHeader) + "0,0,0\n");
  EXPECT_THAT([&] { RobotLog::ReadCsv(folder / "short.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("line 2 has 3 fields, the header has 17")));
  testing::WriteText(folder / "back.csv", std::string(kHeader) +
                                              "1,0,0,0.9,1,0,0,0,0,0,0,0,0,0,0,0,0\n"
                                              "0.5,0,0,0.9,1,0,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_THAT([&] { RobotLog::ReadCsv(folder / "back.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("line 3: time 0.5")));
  EXPECT_THAT([&] { RobotLog::ReadCsv(folder / "absent.csv"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("absent.csv: cannot open")));
}

TEST(RobotLogTest, FrameTimesCoverTheLogAtTheFrameRate) {
  const std::vector<double> times = FrameTimes(0.5, 1.5, 10);
  ASSERT_EQ(times.size(), 11u);
  EXPECT_DOUBLE_EQ(times.front(), 0.5);
  EXPECT_NEAR(times.back(), 1.5, 1e-12);
  EXPECT_EQ(FrameTimes(0, 0.99, 10).size(), 10u);
  EXPECT_THROW(FrameTimes(0, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace marlo::render
