#include "render/bitmap_font.h"

#include <gtest/gtest.h>

namespace marlo::render {
namespace {

TEST(BitmapFontTest, DrawsInsideTheTextBoxOnly) {
  Image image(80, 30, {0, 0, 255});
  const int scale = 2;
  const std::string text = "t 1.25 s";
  DrawText(image, 5, 6, text, {255, 255, 255}, scale, /*outline=*/false);
  const int width = TextWidth(text, scale);
  EXPECT_EQ(width, 8 * 6 * 2 - 2);
  int white_inside = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const bool inside = x >= 5 && x < 5 + width && y >= 6 && y < 6 + kGlyphHeight * scale;
      const bool white = image.pixel(x, y) == Rgb{255, 255, 255};
      if (!inside) {
        EXPECT_FALSE(white) << x << ", " << y;
      }
      white_inside += white ? 1 : 0;
    }
  }
  EXPECT_GT(white_inside, 100);
}

TEST(BitmapFontTest, LowerCaseMatchesUpperCaseAndClipsAtTheEdge) {
  Image lower(40, 20), upper(40, 20);
  DrawText(lower, 1, 1, "vms", {255, 0, 0}, 1);
  DrawText(upper, 1, 1, "VMS", {255, 0, 0}, 1);
  EXPECT_EQ(lower.rgb, upper.rgb);
  Image small(4, 4);
  DrawText(small, -3, -3, "888", {255, 255, 255}, 3);  // must not throw
  SUCCEED();
}

}  // namespace
}  // namespace marlo::render
