#include "kinegen/generator/cpp_printer.hpp"

#include <charconv>
#include <stdexcept>

namespace kinegen::gen {

using GiNaC::ex;

std::string format_double(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a constant");
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

namespace {

double numeric_value(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e).to_double(); }

// Splits a term into its numeric coefficient and the rest.
void split_coefficient(const ex& term, double& coefficient, std::vector<ex>& factors) {
  coefficient = 1;
  factors.clear();
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (std::size_t i = 0; i < term.nops(); ++i) {
      if (GiNaC::is_a<GiNaC::numeric>(term.op(i))) {
        coefficient *= numeric_value(term.op(i));
      } else {
        factors.push_back(term.op(i));
      }
    }
  } else if (GiNaC::is_a<GiNaC::numeric>(term)) {
    coefficient = numeric_value(term);
  } else {
    factors.push_back(term);
  }
}

std::string print(const ex& e, bool in_product);

// A product without its sign: "0.15 * c1 * s2".
std::string print_magnitude(double coefficient, const std::vector<ex>& factors) {
  std::string out;
  const double magnitude = std::abs(coefficient);
  if (factors.empty()) return format_double(magnitude);
  if (magnitude != 1) out = format_double(magnitude);
  for (const ex& f : factors) {
    if (!out.empty()) out += " * ";
    out += print(f, true);
  }
  return out;
}

std::string print(const ex& e, bool in_product) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const double v = numeric_value(e);
    return v < 0 ? "(" + format_double(v) + ")" : format_double(v);
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) return GiNaC::ex_to<GiNaC::symbol>(e).get_name();
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::string out;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      double coefficient;
      std::vector<ex> factors;
      split_coefficient(e.op(i), coefficient, factors);
      const std::string body = print_magnitude(coefficient, factors);
      if (i == 0) {
        out = coefficient < 0 ? "-" + body : body;
      } else {
        out += coefficient < 0 ? " - " + body : " + " + body;
      }
    }
    return in_product ? "(" + out + ")" : out;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double coefficient;
    std::vector<ex> factors;
    split_coefficient(e, coefficient, factors);
    const std::string body = print_magnitude(coefficient, factors);
    if (coefficient < 0) return in_product ? "(-" + body + ")" : "-" + body;
    return body;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex exponent = e.op(1);
    if (exponent.info(GiNaC::info_flags::posint) && numeric_value(exponent) <= 4) {
      const std::string base = print(e.op(0), true);
      std::string out = base;
      for (int k = 1; k < static_cast<int>(numeric_value(exponent)); ++k) out += " * " + base;
      return in_product ? "(" + out + ")" : out;
    }
  }
  throw std::runtime_error("generator: cannot print expression as C++");
}

}  // namespace

std::string to_cpp(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return "Scalar(" + format_double(numeric_value(e)) + ")";
  return print(e, false);
}

OpCount count_ops(const ex& e) {
  OpCount n;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    n.add += static_cast<int>(e.nops()) - 1;
    for (std::size_t i = 0; i < e.nops(); ++i) n += count_ops(e.op(i));
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    double coefficient;
    std::vector<ex> factors;
    split_coefficient(e, coefficient, factors);
    n.mul += static_cast<int>(factors.size()) - 1 + (std::abs(coefficient) != 1 ? 1 : 0);
    for (const ex& f : factors) n += count_ops(f);
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    n.mul += static_cast<int>(numeric_value(e.op(1))) - 1;
    n += count_ops(e.op(0));
  }
  return n;
}

OpCount count_ops(const Program& program) {
  OpCount n;
  for (const Assignment& a : program.assignments()) n += count_ops(a.rhs);
  for (const Output& o : program.outputs()) n += count_ops(o.value);
  return n;
}

std::vector<std::string> statement_lines(const std::string& lhs, const std::string& rhs, int indent, int width) {
  std::vector<std::string> lines;
  std::string line = std::string(indent, ' ') + lhs + " = ";
  const std::string continuation(indent + 4, ' ');
  // Break only before a top-level " + " or " - ".
  std::size_t start = 0;
  int depth = 0;
  for (std::size_t i = 0; i <= rhs.size(); ++i) {
    const bool end = i == rhs.size();
    if (!end) {
      if (rhs[i] == '(') ++depth;
      if (rhs[i] == ')') --depth;
    }
    const bool split = end || (depth == 0 && i + 2 < rhs.size() && rhs[i] == ' ' &&
                               (rhs[i + 1] == '+' || rhs[i + 1] == '-') && rhs[i + 2] == ' ');
    if (!split) continue;
    const std::string piece = rhs.substr(start, i - start);
    if (line.size() + piece.size() > static_cast<std::size_t>(width) && line.size() > continuation.size() + 2 &&
        start > 0) {
      lines.push_back(line);
      line = continuation + piece.substr(1);  // drop the leading space
    } else {
      line += piece;
    }
    start = i;
  }
  line += ";";
  lines.push_back(line);
  return lines;
}

}  // namespace kinegen::gen
