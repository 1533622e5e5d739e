#pragma once
// An 8-bit RGB picture, the renderer's output and the video writer's input.
// Rows are stored top row first (the way image files and ffmpeg's rawvideo
// expect them), which is the opposite of OpenGL's bottom-up framebuffer.

#include <array>
#include <cstdint>
#include <vector>

namespace marlo::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row-major, top row first

  Image() = default;
  // Throws std::invalid_argument for a non-positive size.
  Image(int width, int height, Rgb fill = {0, 0, 0});

  bool empty() const { return width == 0 || height == 0; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // (x, y) with x to the right and y down from the top-left corner; throws
  // std::out_of_range outside the image.
  Rgb pixel(int x, int y) const;
  void set_pixel(int x, int y, Rgb colour);
};

}  // namespace marlo::render
