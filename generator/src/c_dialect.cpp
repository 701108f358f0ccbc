#include "c_dialect.hpp"

#include <fmt/format.h>

#include <regex>
#include <stdexcept>

namespace kinegen::gen {

std::string CDialect::number(double magnitude) const {
  return scalar_ == ScalarType::Float ? format_float(static_cast<float>(magnitude)) + "f" : format_double(magnitude);
}

std::string CDialect::constant(double value) const { return value < 0 ? "-" + number(-value) : number(value); }

std::string CDialect::symbol(const std::string& name) const {
  static const std::regex element(R"(([A-Za-z_]\w*)\((\d+), (\d+)\))");
  std::smatch m;
  if (std::regex_match(name, m, element)) return fmt::format("{}[{}][{}]", m[1].str(), m[2].str(), m[3].str());
  return name;
}

std::string CDialect::matrix_entry(const Place& p) const { return fmt::format("{}[{}]", p.name, p.row * p.columns + p.column); }

std::string CDialect::pose_entry(const Place& p) const {
  if (p.index >= 0) return fmt::format("{}[{}][{}]", p.name, p.index, 4 * p.row + p.column);
  return fmt::format("{}[{}]", p.name, 4 * p.row + p.column);
}

}  // namespace kinegen::gen
