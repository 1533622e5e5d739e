#include "apps/common/gnuplot_figure.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace marlo::apps {

std::string RenderGnuplotFigure(const std::filesystem::path& png, int width, int height,
                                const std::string& script_body) {
  namespace fs = std::filesystem;
  const fs::path temp = png.string() + ".tmp";
  const fs::path script = png.string() + ".gp";
  std::string rc_text;
  for (const char* terminal : {"pngcairo", "png"}) {
    {
      std::ofstream out(script);
      out << "set terminal " << terminal << " size " << width << "," << height << " noenhanced\n"
          << "set output '" << temp.string() << "'\n"
          << script_body;
    }
    const int rc = std::system(("gnuplot '" + script.string() + "' 2>/dev/null").c_str());
    if (rc == 0 && fs::exists(temp)) {
      fs::remove(script);
      fs::rename(temp, png);
      return {};
    }
    rc_text = std::to_string(rc);
  }
  fs::remove(script);
  fs::remove(temp);
  return "gnuplot failed (exit " + rc_text + "; is the Debian package gnuplot-nox installed?)";
}

}  // namespace marlo::apps
