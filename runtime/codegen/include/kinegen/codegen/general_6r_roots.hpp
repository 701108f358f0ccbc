// How the general 6R elimination (general_6r_ik.hpp) finds joint 3's roots.
// Its 12 x 12 matrix sigma(psi) has a determinant that is a trigonometric
// polynomial of degree 8 in joint 3's (shifted) angle psi, given exactly by
// its values at 17 angles. `determinant`
// interpolates it from 17 LU factorizations and isolates its real roots with
// certificates (trig_polynomial.hpp); `eigenproblem` takes the eigenvalues of
// the 24 x 24 pencil S0 + S1 y + S2 y^2 (y the half-angle tangent; 8 of its 24
// eigenvalues are the spurious +-i), a generalized one when S2 is singular.
// `automatic`: the determinant, and the eigenproblem for a target where a root
// cannot be isolated (a double root, two roots within rounding of each other,
// a complex pair within rounding of the real axis, or more halvings than its
// budget) or the samples fail their check (the degree, at one more angle).
// general_6r_candidates and general_6r_solve use `eigenproblem`: on skew6 the
// determinant's dynamic range over joint 3 makes the certificates halve about
// 170 times per target and give up on a fifth of the targets, so `automatic`
// costs more than the eigenproblem alone (docs/benchmarks.md); it is kept,
// tested against the eigenproblem, for a sharper isolation to build on.
#pragma once

#include "kinegen/codegen/general_6r_ik.hpp"

namespace kinegen::closed_form {

enum class General6RRoots { automatic, determinant, eigenproblem };

// general_6r_candidates by `method`; `used`, when given, says which method found
// the roots. -1 (with the reason) as general_6r_candidates, and for
// `determinant` alone also when a root cannot be isolated.
int general_6r_candidates_by(const General6R& d, const Eigen::Matrix<double, 14, 9>& right, const Eigen::Isometry3d& fk,
                             Candidate (&out)[kGeneral6RMaxCandidates], const char** why_not, General6RRoots method,
                             General6RRoots* used = nullptr);

}  // namespace kinegen::closed_form
