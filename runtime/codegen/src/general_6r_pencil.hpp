// The general 6R elimination's 24 x 24 eigenproblem (general_6r_pencil.cpp), in
// its own file: Eigen's fixed 24 x 24 EigenSolver and GeneralizedEigenSolver
// are most of the elimination's compile time, and a file of its own lets a
// build compile them beside the rest.
#pragma once

#include <Eigen/Core>

namespace kinegen::closed_form::general_6r_detail {

using Matrix12 = Eigen::Matrix<double, 12, 12>;

// The real roots psi of det((1 + y^2) sigma) = det(S0 + S1 y + S2 y^2), y = tan(psi / 2),
// from a 24 x 24 (generalized, when S2 is singular) eigenproblem; -1 with the
// reason when the pencil is singular for every y or the eigensolver fails.
int pencil_roots(const Matrix12 (&S)[3], double (&psis)[24], const char** why_not);

}  // namespace kinegen::closed_form::general_6r_detail
