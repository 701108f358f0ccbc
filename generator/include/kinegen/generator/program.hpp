// A straight-line program over GiNaC expressions: named temporaries with
// common subexpressions shared, then dead code removed and single-use
// temporaries inlined. The generator derives kinematics into it, its outputs
// named in no language (Place); a target's dialect (printer.hpp) spells them.
#pragma once

#include <Eigen/Geometry>
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kinegen::gen {

struct Assignment {
  GiNaC::symbol lhs;
  GiNaC::ex rhs;
};

// Where an output goes, in no language: a value the code declares (Local:
// `name`), entry `row` of vector `name`, entry (row, column) of matrix `name`
// (`columns` wide, for the languages that store it flat), or entry (row,
// column) of the rigid transform `name` (the `index`-th of an array of them
// when index >= 0): column 3 is the translation. Each dialect spells a Place
// (Dialect::place, Dialect::declaration).
struct Place {
  enum class Kind { Local, Vector, Matrix, Pose };
  Kind kind = Kind::Local;
  std::string name;
  int row = 0, column = 0;
  int columns = 1;  // Matrix: its width
  int index = -1;   // Pose: its position in an array of poses, or -1

  static Place local(std::string name) { return {Kind::Local, std::move(name)}; }
  static Place vector(std::string name, int i) { return {Kind::Vector, std::move(name), i}; }
  static Place matrix(std::string name, int row, int column, int columns) {
    return {Kind::Matrix, std::move(name), row, column, columns};
  }
  static Place pose(std::string name, int row, int column, int index = -1) {
    return {Kind::Pose, std::move(name), row, column, 1, index};
  }
};

struct Output {
  Place target;
  GiNaC::ex value;
};

class Program {
 public:
  // A temporary equal to `e` (shared with any earlier identical expression), or
  // `e` itself when it is a number, a symbol or a negated symbol.
  GiNaC::ex name(const GiNaC::ex& e);
  void output(Place target, const GiNaC::ex& value);
  // Removes unused temporaries, inlines those used once, renumbers the rest
  // <prefix>0, <prefix>1, ... (several programs printed in one scope need different prefixes).
  void finish(const std::string& prefix = "t");

  const std::vector<Assignment>& assignments() const { return assignments_; }
  const std::vector<Output>& outputs() const { return outputs_; }

 private:
  std::vector<Assignment> assignments_;
  std::vector<Output> outputs_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
  int next_ = 0;
};

// A rigid transform with symbolic entries.
struct SymTransform {
  GiNaC::ex R[3][3];
  GiNaC::ex p[3];
  static SymTransform identity();
};

// Exact rational value of a double (so constant folding introduces no rounding).
GiNaC::ex exact(double value);
SymTransform exact(const Eigen::Isometry3d& transform);

// a * b with every non-trivial entry named in `program`.
SymTransform compose(Program& program, const SymTransform& a, const SymTransform& b);

}  // namespace kinegen::gen
