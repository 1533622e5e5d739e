#pragma once
// Figures through gnuplot: the apps write their data as CSV and a gnuplot
// script body (everything after the terminal and output lines); this renders
// it to a PNG atomically (pngcairo, or libgd's png terminal where gnuplot has
// no cairo). A missing gnuplot is not fatal: the data files are the result,
// the figure a view of them.

#include <filesystem>
#include <string>

namespace marlo::apps {

// Returns an empty string on success, else why no figure was written.
std::string RenderGnuplotFigure(const std::filesystem::path& png, int width, int height,
                                const std::string& script_body);

}  // namespace marlo::apps
