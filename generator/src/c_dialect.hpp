// The C family's dialect: the C target (C99) and the standalone C++ header,
// which shares the C code. Values are kg_real (double or float), arrays flat
// and row-major: pose[4 * row + column] (a 4 x 4 transform), frame[k][4 * row +
// column], J[row * columns + column], vectors v[i]; an input matrix R(i, j)
// is R[i][j]. With float every constant is a float literal (0.5f), so no
// expression is evaluated in double.
#pragma once

#include <string>
#include <utility>

#include "kinegen/generator/emit.hpp"
#include "kinegen/generator/printer.hpp"

namespace kinegen::gen {

class CDialect final : public Dialect {
 public:
  // `real`: the type the declarations name (kg_real, the code's scalar; or double for the
  // float code's one double step).
  explicit CDialect(ScalarType scalar, std::string real = "kg_real") : scalar_(scalar), real_(std::move(real)) {}
  std::string number(double magnitude) const override;
  std::string constant(double value) const override;
  std::string symbol(const std::string& name) const override;
  std::string declaration(const std::string& name) const override { return "const " + real_ + " " + name; }
  ScalarType scalar() const { return scalar_; }

 protected:
  std::string matrix_entry(const Place& place) const override;
  std::string pose_entry(const Place& place) const override;

 private:
  ScalarType scalar_;
  std::string real_;
};

}  // namespace kinegen::gen
