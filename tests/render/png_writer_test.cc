#include "render/png_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <iterator>

#include "tests/render/test_files.h"

namespace marlo::render {
namespace {

std::uint32_t ReadBigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

TEST(PngWriterTest, EncodesAHeaderAndScanlinesThatInflateBackToThePixels) {
  Image image(3, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      image.set_pixel(x, y,
                      {static_cast<std::uint8_t>(10 * x), static_cast<std::uint8_t>(100 * y), 77});
    }
  }
  const std::vector<std::uint8_t> png = EncodePng(image);
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  ASSERT_GT(png.size(), 8u + 25u + 12u + 12u);
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  // IHDR: length 13, type, width, height, depth 8, colour type 2 (RGB).
  EXPECT_EQ(ReadBigEndian32(&png[8]), 13u);
  EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  EXPECT_EQ(ReadBigEndian32(&png[16]), 3u);
  EXPECT_EQ(ReadBigEndian32(&png[20]), 2u);
  EXPECT_EQ(png[24], 8);
  EXPECT_EQ(png[25], 2);
  const std::uint32_t header_crc = static_cast<std::uint32_t>(crc32(0, &png[12], 17));
  EXPECT_EQ(ReadBigEndian32(&png[29]), header_crc);

  const std::size_t idat = 33;
  const std::uint32_t idat_length = ReadBigEndian32(&png[idat]);
  ASSERT_EQ(std::string(png.begin() + idat + 4, png.begin() + idat + 8), "IDAT");
  std::vector<std::uint8_t> raw(2 * (1 + 3 * 3));
  uLongf raw_size = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &raw_size, &png[idat + 8], idat_length), Z_OK);
  ASSERT_EQ(raw_size, raw.size());
  for (int y = 0; y < 2; ++y) {
    EXPECT_EQ(raw[y * 10], 0) << "filter type of row " << y;
    for (int x = 0; x < 3; ++x) {
      const Rgb pixel = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(raw[y * 10 + 1 + 3 * x + c], pixel[c]);
    }
  }
  EXPECT_EQ(std::string(png.end() - 8, png.end() - 4), "IEND");
}

TEST(PngWriterTest, WritesTheFileAtomicallyWithNoTemporaryLeft) {
  const auto folder = testing::FreshTestFolder();
  const Image image(8, 6, {200, 100, 0});
  WritePng(folder / "still.png", image);
  EXPECT_EQ(testing::FolderEntries(folder), std::vector<std::string>{"still.png"});
  std::ifstream file(folder / "still.png", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                        std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, EncodePng(image));
}

TEST(PngWriterTest, ReportsAnUnwritableFolder) {
  // Missing folders are created; a folder that is a file cannot be.
  const auto file = std::filesystem::temp_directory_path() / "marlo_png_writer_not_a_folder";
  WritePng(file, Image(2, 2));
  EXPECT_THAT([&] { WritePng(file / "x.png", Image(2, 2)); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr(
                  "cannot write '" + (file / "x.png").string() + "': cannot create its folder")));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace marlo::render
