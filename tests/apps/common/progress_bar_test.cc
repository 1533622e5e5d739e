#include "apps/common/progress_bar.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::apps {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ProgressBarTest, FormatsDurations) {
  EXPECT_EQ(FormatDuration(65.4), "1m05s");
  EXPECT_EQ(FormatDuration(7380), "2h03m");
  EXPECT_EQ(FormatDuration(-1), "--");
  EXPECT_EQ(FormatDuration(NAN), "--");
}

TEST(ProgressBarTest, OutsideATerminalPrintsAPlainLinePerStage) {
  ProgressBar bar(0, false);
  testing::internal::CaptureStderr();
  bar.Stage("fit speed_nn", 8);
  for (int done = 1; done <= 8; ++done) bar.Update(done);
  bar.Finish();
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_THAT(out, HasSubstr("fit speed_nn: started (8)\n"));
  EXPECT_THAT(out, HasSubstr("fit speed_nn: done in 0m00s\n"));
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  EXPECT_THAT(out, Not(HasSubstr("\r")));
}

TEST(ProgressBarTest, OnATerminalRedrawsOneLineWithAnEta) {
  ProgressBar bar(0, true);
  testing::internal::CaptureStderr();
  bar.Stage("report: pushes", 4);
  bar.Update(1);
  bar.Update(2, "speed_li");
  bar.Finish();
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_THAT(out, HasSubstr("\rreport: pushes [=======>"));
  EXPECT_THAT(out, HasSubstr("2/4  50% elapsed 0m00s ETA 0m00s speed_li"));
  EXPECT_THAT(out, HasSubstr("4/4 100%"));
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);  // the finished stage's line
}

}  // namespace
}  // namespace marlo::apps
