#pragma once
// Internal to marlo_render (not installed): an off-screen OpenGL 3.3 core context rendering
// into memory through Mesa (llvmpipe), so rendering needs no X server or GPU.

#include <cstdint>
#include <vector>

namespace marlo::render {

class OsMesaContext {
 public:
  // Throws std::runtime_error if Mesa cannot create a 3.3 core context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Contexts are current per thread; every renderer call makes its own
  // current first so several renderers can share a thread.
  void MakeCurrent();
  int width() const { return width_; }
  int height() const { return height_; }
  // The default framebuffer's RGBA bytes, bottom row first (GL's order).
  const std::uint8_t* rgba() const { return buffer_.data(); }

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so GL headers stay out
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace marlo::render
