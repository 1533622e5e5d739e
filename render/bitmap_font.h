#pragma once
// A small built-in 5x7 bitmap font for the video overlay (time, speeds), so
// the renderer needs no font files. It covers digits, upper-case letters and
// the punctuation numbers and units need; lower case prints as upper case and
// unknown characters print as a hollow box.

#include <string_view>

#include "render/image.h"

namespace marlo::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Width in pixels of `text` drawn at `scale` (one glyph is 5 x scale wide,
// plus one column of spacing x scale between glyphs).
int TextWidth(std::string_view text, int scale);

// Draws `text` with its top-left corner at (x, y); pixels outside the image
// are clipped. A one-pixel dark outline keeps it readable on any background.
void DrawText(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 2,
              bool outline = true);

}  // namespace marlo::render
