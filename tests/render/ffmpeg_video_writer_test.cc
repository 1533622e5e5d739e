#include "render/ffmpeg_video_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

bool ProgramExists(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

// key=value lines from ffprobe about the first video stream and the container.
std::map<std::string, std::string> Probe(const std::filesystem::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames:format=duration -of "
      "default=noprint_wrappers=1 '" +
      video.string() + "'";
  std::map<std::string, std::string> values;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return values;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::string text(line);
    const auto equals = text.find('=');
    if (equals == std::string::npos) continue;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    values[text.substr(0, equals)] = text.substr(equals + 1);
  }
  ::pclose(pipe);
  return values;
}

Image Frame(int width, int height, int k) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set_pixel(x, y,
                      {static_cast<std::uint8_t>(x + 10 * k), static_cast<std::uint8_t>(y), 128});
    }
  }
  return image;
}

TEST(FfmpegVideoWriterTest, TenFramesAtTenFpsDecodeAsOneSecondOfH264) {
  if (!ProgramExists("ffmpeg") || !ProgramExists("ffprobe")) {
    GTEST_SKIP() << "ffmpeg and ffprobe are not both on PATH (Debian package 'ffmpeg')";
  }
  const auto folder = testing::FreshTestFolder();
  const std::filesystem::path video = folder / "ten.mp4";
  {
    FfmpegVideoWriter writer(video, {.width = 64, .height = 48, .fps = 10});
    for (int k = 0; k < 10; ++k) writer.WriteFrame(Frame(64, 48, k));
    EXPECT_FALSE(std::filesystem::exists(video)) << "visible before Finish";
    writer.Finish();
    EXPECT_EQ(writer.frames_written(), 10);
  }
  EXPECT_EQ(testing::FolderEntries(folder), std::vector<std::string>{"ten.mp4"});
  const auto probe = Probe(video);
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "64");
  EXPECT_EQ(probe.at("height"), "48");
  EXPECT_EQ(probe.at("nb_read_frames"), "10");
  EXPECT_NEAR(std::stod(probe.at("duration")), 1.0, 1e-3);
}

TEST(FfmpegVideoWriterTest, RejectsOddSizesAndWrongFrames) {
  const auto folder = testing::FreshTestFolder();
  EXPECT_THAT([&] { FfmpegVideoWriter(folder / "x.mp4", {.width = 641, .height = 480}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("width 641 is odd; H.264 with yuv420p needs even")));
  EXPECT_THAT([&] { FfmpegVideoWriter(folder / "x.mp4", {.width = 640, .height = 359}); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("height 359 is odd")));
  if (!ProgramExists("ffmpeg")) GTEST_SKIP() << "ffmpeg is not on PATH";
  FfmpegVideoWriter writer(folder / "x.mp4", {.width = 32, .height = 32, .fps = 5});
  EXPECT_THAT([&] { writer.WriteFrame(Image(16, 16)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("frame 0 is 16x16, expected 32x32")));
}

TEST(FfmpegVideoWriterTest, ReportsAMissingProgramAndFfmpegsOwnErrors) {
  const auto folder = testing::FreshTestFolder();
  EXPECT_THAT(
      [&] {
        FfmpegVideoWriter(folder / "x.mp4",
                          {.width = 32, .height = 32, .ffmpeg = "no-such-ffmpeg"});
      },
      ::testing::ThrowsMessage<std::runtime_error>(
          HasSubstr("cannot start the ffmpeg program 'no-such-ffmpeg'")));
  EXPECT_THAT([&] { FfmpegVideoWriter(folder / "absent" / "x.mp4", {.width = 32, .height = 32}); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("does not exist")));
  if (!ProgramExists("ffmpeg")) GTEST_SKIP() << "ffmpeg is not on PATH";
  // An extension no muxer knows: ffmpeg refuses, and its reason reaches the caller.
  EXPECT_THAT(
      [&] {
        FfmpegVideoWriter writer(folder / "x.notavideoformat", {.width = 32, .height = 32});
        for (int k = 0; k < 50; ++k) writer.WriteFrame(Frame(32, 32, k));
        writer.Finish();
      },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("output format")));
  EXPECT_TRUE(testing::FolderEntries(folder).empty()) << "a temporary or log file was left";
}

}  // namespace
}  // namespace marlo::render
