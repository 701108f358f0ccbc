#include "kinegen/report/plot.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>

namespace kinegen::report {

bool gnuplot_png(const std::filesystem::path& dir, const std::string& name, const std::string& script, int width, int height) {
  const auto path = dir / (name + ".gp");
  const std::string png = (dir / (name + ".png")).string();
  const std::string command = fmt::format("gnuplot '{}' > /dev/null 2>&1", path.string());
  for (const char* terminal : {"pngcairo", "png"}) {
    std::ofstream(path) << fmt::format("set terminal {} size {},{}{}\nset output '{}'\n", terminal, width, height,
                                       std::string(terminal) == "pngcairo" ? " font 'Sans,11'" : "", png)
                        << script;
    if (std::system(command.c_str()) == 0) return true;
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
