// A straight-line program over GiNaC expressions: named temporaries with
// common subexpressions shared, then dead code removed and single-use
// temporaries inlined. The generator derives kinematics into it; the C++
// printer turns it into statements.
#pragma once

#include <Eigen/Geometry>
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace kinegen::gen {

struct Assignment {
  GiNaC::symbol lhs;
  GiNaC::ex rhs;
};

struct Output {
  std::string target;  // C++ lvalue, e.g. "pose.rotation(0, 2)"
  GiNaC::ex value;
};

class Program {
 public:
  // A temporary equal to `e` (shared with any earlier identical expression), or
  // `e` itself when it is a number, a symbol or a negated symbol.
  GiNaC::ex name(const GiNaC::ex& e);
  void output(std::string target, const GiNaC::ex& value);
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
