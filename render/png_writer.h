#pragma once
// A minimal PNG encoder (8-bit RGB, no interlace, one zlib-compressed IDAT)
// for stills; enough for any viewer and for ffmpeg to read back.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/image.h"

namespace marlo::render {

// The bytes of a PNG file holding `image`; throws std::invalid_argument for an
// empty image.
std::vector<std::uint8_t> EncodePng(const Image& image);

// Encodes `image` and writes it to `path` atomically.
void WritePng(const std::filesystem::path& path, const Image& image);

}  // namespace marlo::render
