#include "systems/primitives/push_disturbance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(PushDisturbanceTest, ForceInsideWindowsAndExactlyZeroOutside) {
  PushDisturbance push("push", {{1.0, 0.35, Eigen::Vector3d(200, 0, 0)}});
  EXPECT_EQ(push.num_input_ports(), 0);
  ASSERT_EQ(push.num_output_ports(), 1);
  EXPECT_EQ(push.force_output().get_name(), "force");
  auto context = push.CreateDefaultContext();
  const auto force_at = [&](double t) -> Eigen::Vector3d {
    context->SetTime(t);
    return push.force_output().Eval(*context);
  };
  EXPECT_EQ(force_at(0.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(force_at(0.999999), Eigen::Vector3d::Zero());
  EXPECT_EQ(force_at(1.0), Eigen::Vector3d(200, 0, 0));
  EXPECT_EQ(force_at(1.2), Eigen::Vector3d(200, 0, 0));
  EXPECT_EQ(force_at(1.349999), Eigen::Vector3d(200, 0, 0));
  // The window is half open: the push has ended at start + duration.
  EXPECT_EQ(force_at(1.35), Eigen::Vector3d::Zero());
  EXPECT_EQ(force_at(5.0), Eigen::Vector3d::Zero());
}

TEST(PushDisturbanceTest, OverlappingPushesAdd) {
  PushDisturbance push(
      "push", {{1.0, 1.0, Eigen::Vector3d(100, 0, 0)}, {1.5, 1.0, Eigen::Vector3d(-30, 20, 5)}});
  EXPECT_EQ(push.ForceAt(1.2), Eigen::Vector3d(100, 0, 0));
  EXPECT_EQ(push.ForceAt(1.7), Eigen::Vector3d(70, 20, 5));
  EXPECT_EQ(push.ForceAt(2.2), Eigen::Vector3d(-30, 20, 5));
  EXPECT_EQ(push.ForceAt(2.5), Eigen::Vector3d::Zero());
}

TEST(PushDisturbanceTest, NoPushesGivesZeroAndNamesItsElements) {
  PushDisturbance push("none", {});
  auto context = push.CreateDefaultContext();
  context->SetTime(3.0);
  EXPECT_EQ(Eigen::Vector3d(push.force_output().Eval(*context)), Eigen::Vector3d::Zero());
  EXPECT_THAT(push.force_output().element_names(),
              ::testing::ElementsAre("push_x", "push_y", "push_z"));
}

TEST(PushDisturbanceTest, RejectsBadPushesNamingIndexAndField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PushEvent good{1.0, 0.2, Eigen::Vector3d(10, 0, 0)};
  EXPECT_THAT(
      [&] {
        PushDisturbance p("p", {good, {1.0, 0.0, Eigen::Vector3d::Zero()}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("PushDisturbance 'p': pushes[1].duration: expected a finite duration > 0 s, "
                    "found 0")));
  EXPECT_THAT(
      [&] {
        PushDisturbance p("p", {{-1.0, 0.2, Eigen::Vector3d::Zero()}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("pushes[0].start: expected a finite time >= 0 s, found -1")));
  EXPECT_THAT(
      [&] {
        PushDisturbance p("p", {{nan, 0.2, Eigen::Vector3d::Zero()}});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("pushes[0].start")));
  EXPECT_THAT(
      [&] {
        PushDisturbance p("p", {good, good, {1.0, 0.2, Eigen::Vector3d(0, nan, 0)}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("pushes[2].force: expected finite components, found (0, nan, 0)")));
}

}  // namespace
}  // namespace marlo::systems
