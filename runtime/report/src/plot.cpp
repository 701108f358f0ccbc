#include "kinegen/report/plot.hpp"

#include <fmt/format.h>

#include <fstream>

#include "kinegen/core/internal/run_program.hpp"

namespace kinegen::report {

bool gnuplot_png(const std::filesystem::path& dir, const std::string& name, const std::string& script, int width, int height) {
  // gnuplot runs in `dir` on NAME.gp and writes NAME.png there: the script names
  // files relative to it, so no path of the user's enters the script or a shell.
  for (const char* terminal : {"pngcairo", "png"}) {
    std::ofstream(dir / (name + ".gp")) << fmt::format("set terminal {} size {},{}{}\nset output '{}.png'\n", terminal, width,
                                                       height, std::string(terminal) == "pngcairo" ? " font 'Sans,11'" : "", name)
                                        << script;
    if (run_program({"gnuplot", name + ".gp"}, "/dev/null", dir) == 0) return true;
  }
  return false;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

}  // namespace kinegen::report
