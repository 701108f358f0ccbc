// Prints GiNaC expressions and straight-line programs in any target language:
// one expression printer and one statement emitter, parameterized by a
// Dialect (the literal format, declarations, how inputs and outputs are
// indexed). Each target (targets.hpp) brings its dialect. Also counts operations.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// Shortest decimal that reads back as the same double (float), always with a '.' or exponent.
std::string format_double(double value);
std::string format_float(float value);

// How one language spells a straight-line program. The printer writes only
// numbers, symbols, +, -, * and parentheses (a power is repeated
// multiplication), so a dialect decides only these.
class Dialect {
 public:
  virtual ~Dialect() = default;
  // A constant's magnitude inside an expression (the printer writes the sign).
  virtual std::string number(double magnitude) const { return format_double(magnitude); }
  // A right-hand side that is a constant alone (default: as inside an expression).
  virtual std::string constant(double value) const;
  // A symbol the derivation reads: a joint's q[i], s1, c1, a temporary t0, an
  // input such as R(0, 1) or p[2]. Default: its name.
  virtual std::string symbol(const std::string& name) const { return name; }
  // The left-hand side that declares a value: a temporary or a Local output.
  virtual std::string declaration(const std::string& name) const = 0;
  // The left-hand side of an output that is not Local: v[i] for a vector, the
  // dialect's spelling of a matrix's or a pose's entry.
  std::string place(const Place& place) const;

 protected:
  virtual std::string matrix_entry(const Place& place) const = 0;
  virtual std::string pose_entry(const Place& place) const = 0;
};

// The kinegen C++ header's dialect (Eigen, templated Scalar): "const Scalar t0",
// J(0, 1), pose.rotation(0, 2), frame[1].translation[0], a lone constant Scalar(0.5).
const Dialect& cpp_dialect();

std::string print(const GiNaC::ex& e, const Dialect& dialect);
inline std::string to_cpp(const GiNaC::ex& e) { return print(e, cpp_dialect()); }

struct OpCount {
  int add = 0;  // additions and subtractions (and negations)
  int mul = 0;
  OpCount& operator+=(const OpCount& o) {
    add += o.add;
    mul += o.mul;
    return *this;
  }
};
OpCount count_ops(const GiNaC::ex& e);
OpCount count_ops(const Program& program);

// "lhs = rhs;" wrapped at `width` columns after `indent` spaces, continuation
// lines indented four more.
std::vector<std::string> statement_lines(const std::string& lhs, const std::string& rhs, int indent, int width = 100);

// The statement emitter: a program's temporaries ("declaration = value;") and
// its outputs ("place = value;", a Local output declared), each wrapped at 100
// columns after `indent` spaces. skip_zeros: outputs that are exactly zero are
// left out (the function cleared its outputs first).
std::vector<std::string> temporary_statements(const Program& program, const Dialect& dialect, int indent);
std::vector<std::string> output_statements(const Program& program, const Dialect& dialect, int indent, bool skip_zeros = false);

}  // namespace kinegen::gen
