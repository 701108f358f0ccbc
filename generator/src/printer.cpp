#include "kinegen/generator/printer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>

namespace kinegen::gen {

using GiNaC::ex;

namespace {
template <class T>
std::string shortest(T value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a constant");
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}
}  // namespace

std::string format_double(double value) { return shortest(value); }
std::string format_float(float value) { return shortest(value); }

namespace {

double numeric_value(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e).to_double(); }

std::string print(const ex& e, bool in_product, const Dialect& d);
bool natural_less(const std::string& a, const std::string& b);

// Splits a term into its numeric coefficient and the rest. A sum inside a
// product has two equal forms, (a - b) * x and -(b - a) * x; GiNaC keeps
// whichever it met first, so the printer picks the one whose text sorts first.
void split_coefficient(const ex& term, double& coefficient, std::vector<ex>& factors, const Dialect& d) {
  coefficient = 1;
  factors.clear();
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (std::size_t i = 0; i < term.nops(); ++i) {
      const ex& f = term.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        coefficient *= numeric_value(f);
      } else if (GiNaC::is_a<GiNaC::add>(f)) {
        const ex negated = (-f).expand();
        if (natural_less(print(negated, false, d), print(f, false, d))) {
          factors.push_back(negated);
          coefficient = -coefficient;
        } else {
          factors.push_back(f);
        }
      } else {
        factors.push_back(f);
      }
    }
  } else if (GiNaC::is_a<GiNaC::numeric>(term)) {
    coefficient = numeric_value(term);
  } else {
    factors.push_back(term);
  }
}

// Natural order ("c2" < "c10"), so that printed output does not depend on
// GiNaC's internal term order (which follows symbol creation serials).
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      const std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

struct Term {
  double coefficient;
  std::string body;  // the product without its coefficient's sign
};

std::vector<std::string> sorted_factors(const std::vector<ex>& factors, const Dialect& d) {
  std::vector<std::string> printed;
  for (const ex& f : factors) printed.push_back(print(f, true, d));
  std::sort(printed.begin(), printed.end(), natural_less);
  return printed;
}

// A product without its sign: "0.15 * c1 * s2".
std::string print_magnitude(double coefficient, const std::vector<ex>& factors, const Dialect& d) {
  std::string out;
  const double magnitude = std::abs(coefficient);
  if (factors.empty()) return d.number(magnitude);
  if (magnitude != 1) out = d.number(magnitude);
  for (const std::string& f : sorted_factors(factors, d)) {
    if (!out.empty()) out += " * ";
    out += f;
  }
  return out;
}

std::string print(const ex& e, bool in_product, const Dialect& d) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const double v = numeric_value(e);
    return v < 0 ? "(-" + d.number(-v) + ")" : d.number(v);
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) return d.symbol(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<Term> terms;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      Term t;
      std::vector<ex> factors;
      split_coefficient(e.op(i), t.coefficient, factors, d);
      t.body = print_magnitude(t.coefficient, factors, d);
      terms.push_back(t);
    }
    // Positive terms first, each group in natural order of its text.
    std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
      if ((a.coefficient < 0) != (b.coefficient < 0)) return a.coefficient > 0;
      return natural_less(a.body, b.body);
    });
    std::string out;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const bool negative = terms[i].coefficient < 0;
      out += i == 0 ? (negative ? "-" : "") : (negative ? " - " : " + ");
      out += terms[i].body;
    }
    return in_product ? "(" + out + ")" : out;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double coefficient;
    std::vector<ex> factors;
    split_coefficient(e, coefficient, factors, d);
    const std::string body = print_magnitude(coefficient, factors, d);
    if (coefficient < 0) return in_product ? "(-" + body + ")" : "-" + body;
    return body;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex exponent = e.op(1);
    if (exponent.info(GiNaC::info_flags::posint) && numeric_value(exponent) <= 4) {
      // A sum's two equal forms (a - b and -(b - a)), as in split_coefficient:
      // the one whose text sorts first, its sign carried out for odd powers.
      ex base_ex = e.op(0);
      bool negated = false;
      if (GiNaC::is_a<GiNaC::add>(base_ex)) {
        const ex other = (-base_ex).expand();
        if (natural_less(print(other, false, d), print(base_ex, false, d))) {
          base_ex = other;
          negated = static_cast<int>(numeric_value(exponent)) % 2 == 1;
        }
      }
      const std::string base = print(base_ex, true, d);
      std::string out = base;
      for (int k = 1; k < static_cast<int>(numeric_value(exponent)); ++k) out += " * " + base;
      if (negated) return in_product ? "(-(" + out + "))" : "-(" + out + ")";
      return in_product ? "(" + out + ")" : out;
    }
  }
  throw std::runtime_error("generator: cannot print an expression (only +, -, * and powers up to 4)");
}

// C++ with Eigen and a templated Scalar (the kinegen header).
class CppDialect final : public Dialect {
 public:
  std::string constant(double value) const override { return "Scalar(" + format_double(value) + ")"; }
  std::string declaration(const std::string& name) const override { return "const Scalar " + name; }

 protected:
  std::string matrix_entry(const Place& p) const override { return fmt::format("{}({}, {})", p.name, p.row, p.column); }
  std::string pose_entry(const Place& p) const override {
    const std::string pose = p.index >= 0 ? fmt::format("{}[{}]", p.name, p.index) : p.name;
    return p.column < 3 ? fmt::format("{}.rotation({}, {})", pose, p.row, p.column)
                        : fmt::format("{}.translation[{}]", pose, p.row);
  }
};

}  // namespace

std::string Dialect::place(const Place& p) const {
  switch (p.kind) {
    case Place::Kind::Local: return p.name;
    case Place::Kind::Vector: return fmt::format("{}[{}]", p.name, p.row);
    case Place::Kind::Matrix: return matrix_entry(p);
    case Place::Kind::Pose: break;
  }
  return pose_entry(p);
}

std::string Dialect::constant(double value) const { return value < 0 ? "(-" + number(-value) + ")" : number(value); }

const Dialect& cpp_dialect() {
  static const CppDialect dialect;
  return dialect;
}

std::string print(const ex& e, const Dialect& dialect) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return dialect.constant(numeric_value(e));
  return print(e, false, dialect);
}

OpCount count_ops(const ex& e) {
  OpCount n;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    n.add += static_cast<int>(e.nops()) - 1;
    for (std::size_t i = 0; i < e.nops(); ++i) n += count_ops(e.op(i));
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    double coefficient;
    std::vector<ex> factors;
    split_coefficient(e, coefficient, factors, cpp_dialect());  // the form does not change the count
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
    const bool split = end || (depth == 0 && i + 2 < rhs.size() && rhs[i] == ' ' && (rhs[i + 1] == '+' || rhs[i + 1] == '-') &&
                               rhs[i + 2] == ' ');
    if (!split) continue;
    const std::string piece = rhs.substr(start, i - start);
    if (line.size() + piece.size() > static_cast<std::size_t>(width) && line.size() > continuation.size() + 2 && start > 0) {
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

namespace kinegen::gen {

std::vector<std::string> temporary_statements(const Program& program, const Dialect& dialect, int indent) {
  std::vector<std::string> lines;
  for (const Assignment& a : program.assignments()) {
    for (std::string& line : statement_lines(dialect.declaration(a.lhs.get_name()), print(a.rhs, dialect), indent)) {
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

std::vector<std::string> output_statements(const Program& program, const Dialect& dialect, int indent, bool skip_zeros) {
  std::vector<std::string> lines;
  for (const Output& o : program.outputs()) {
    if (skip_zeros && o.value.is_zero()) continue;
    const std::string lhs = o.target.kind == Place::Kind::Local ? dialect.declaration(o.target.name) : dialect.place(o.target);
    for (std::string& line : statement_lines(lhs, print(o.value, dialect), indent)) lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace kinegen::gen
