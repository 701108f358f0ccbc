// Plots for the HTML reports, drawn by gnuplot (Debian gnuplot-nox).
#pragma once

#include <filesystem>
#include <string>

namespace kinegen::report {

// Writes DIR/NAME.gp (a PNG terminal, then `script`) and runs gnuplot on it in
// DIR to draw DIR/NAME.png; false when gnuplot is missing or fails. pngcairo
// where gnuplot has it, else the GD png terminal (gnuplot-nox). The script
// names its data files relative to DIR (no path enters it).
bool gnuplot_png(const std::filesystem::path& dir, const std::string& name, const std::string& script, int width = 900,
                 int height = 520);

// Text for HTML: &, < and > escaped.
std::string html_escape(const std::string& text);

}  // namespace kinegen::report
