#include "render/image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace marlo::render {
namespace {

using ::testing::HasSubstr;

TEST(ImageTest, FillsAndAddressesPixelsTopLeftFirst) {
  Image image(4, 3, {10, 20, 30});
  EXPECT_EQ(image.rgb.size(), 4u * 3u * 3u);
  EXPECT_EQ(image.pixel(3, 2), (Rgb{10, 20, 30}));
  image.set_pixel(1, 0, {1, 2, 3});
  EXPECT_EQ(image.rgb[3], 1);
  EXPECT_EQ(image.rgb[4], 2);
  EXPECT_EQ(image.rgb[5], 3);
}

TEST(ImageTest, RejectsBadSizesAndOutOfRangePixels) {
  EXPECT_THAT([] { Image(0, 5); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("got 0x5")));
  const Image image(2, 2);
  EXPECT_THAT([&] { (void)image.pixel(2, 0); },
              ::testing::ThrowsMessage<std::out_of_range>(HasSubstr("(2, 0) is outside the 2x2")));
}

}  // namespace
}  // namespace marlo::render
