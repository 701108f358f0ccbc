// Prints GiNaC expressions as C++ for a templated Scalar, and counts their operations.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// Shortest decimal that reads back as the same double, always with a '.' or exponent.
std::string format_double(double value);

struct OpCount {
  int add = 0;  // additions and subtractions (and negations)
  int mul = 0;
  OpCount& operator+=(const OpCount& o) {
    add += o.add;
    mul += o.mul;
    return *this;
  }
};

std::string to_cpp(const GiNaC::ex& e);
// The same expression as JavaScript: the printer writes only numbers, named
// symbols (q[0], s1, t4), +, - and *, which read the same there; a bare number has no Scalar().
std::string to_js(const GiNaC::ex& e);
OpCount count_ops(const GiNaC::ex& e);
OpCount count_ops(const Program& program);

// "lhs = rhs;" wrapped at `width` columns after `indent` spaces, continuation
// lines indented four more.
std::vector<std::string> statement_lines(const std::string& lhs, const std::string& rhs, int indent, int width = 100);

}  // namespace kinegen::gen
