#include "c_dialect.hpp"

#include <fmt/format.h>

#include <charconv>
#include <regex>
#include <stdexcept>

namespace kinegen::gen {

namespace {

// The shortest decimal that reads back as the same float, with a '.' or exponent, and the f suffix.
std::string format_float(float value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a constant");
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text + "f";
}

}  // namespace

std::string CDialect::number(double magnitude) const {
  return scalar_ == ScalarType::Float ? format_float(static_cast<float>(magnitude)) : format_double(magnitude);
}

std::string CDialect::constant(double value) const { return value < 0 ? "-" + number(-value) : number(value); }

std::string CDialect::symbol(const std::string& name) const {
  static const std::regex element(R"(([A-Za-z_]\w*)\((\d+), (\d+)\))");
  std::smatch m;
  if (std::regex_match(name, m, element)) return fmt::format("{}[{}][{}]", m[1].str(), m[2].str(), m[3].str());
  return name;
}

std::string CDialect::place(const Place& p) const {
  switch (p.kind) {
    case Place::Kind::Local:
      return p.name;
    case Place::Kind::Vector:
      return fmt::format("{}[{}]", p.name, p.row);
    case Place::Kind::Matrix:
      return fmt::format("{}[{}]", p.name, p.row * p.columns + p.column);
    case Place::Kind::Pose:
      break;
  }
  if (p.index >= 0) return fmt::format("{}[{}][{}]", p.name, p.index, 4 * p.row + p.column);
  return fmt::format("{}[{}]", p.name, 4 * p.row + p.column);
}

}  // namespace kinegen::gen
