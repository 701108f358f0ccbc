// Closed-form IK of any 6R arm: Raghavan and Roth's elimination for the general 6R arm (M. Raghavan and
// B. Roth, "Inverse kinematics of the general 6R manipulator and related
// linkages", ASME J. Mech. Des. 115, 1993), in the numerically stable form of
// D. Manocha and J. F. Canny ("Efficient inverse kinematics for general 6R
// manipulators", IEEE Trans. Robot. Autom. 10(5), 1994): null space instead of
// an inverse, the matrix polynomial solved as an eigenproblem. Up to 16
// solutions. Fourteen equations in joints 3 to 5 (left) and 1 and 2 (right)
// lose joints 1 and 2 by a null space; the half-angle forms of joints 4 and 5
// and one multiplication give a 12 x 12 matrix quadratic in joint 3's
// half-angle. The left side's coefficients are the arm's constants (derived
// by the generator, or interpolated at run time); the right side's follow from
// the target (emitted as code by the generator, or interpolated).
#pragma once

#include <Eigen/Geometry>

#include "kinegen/codegen/axis_chain.hpp"

// The solver is compiled in kinegen's codegen library (src/general_6r_ik.cpp):
// link kinegen::codegen (kinegen_add_robot's targets do).
namespace kinegen::closed_form {

struct General6R {
  AxisChain chain;
  Eigen::Matrix<double, 14, 27> left;  // 14 equations in (1, c3, s3) x (1, c4, s4) x (1, c5, s5)
};

// The left side by exact interpolation on the 3 x 3 x 3 grid of angles, and
// the right side for target fk on the 3 x 3 grid.
Eigen::Matrix<double, 14, 27> general_6r_left(const AxisChain& chain);
Eigen::Matrix<double, 14, 9> general_6r_right(const AxisChain& chain, const Eigen::Isometry3d& fk);

// The left side evaluated directly at joints 3 to 5, and the 27 monomials
// (1, c3, s3) x (1, c4, s4) x (1, c5, s5) it is linear in: left * monomials = direct.
Eigen::Matrix<double, 14, 1> general_6r_left_at(const AxisChain& chain, double phi3, double phi4, double phi5);
Eigen::Matrix<double, 27, 1> general_6r_monomials(double phi3, double phi4, double phi5);

// One candidate per real root of the 24 x 24 pencil, at most this many.
inline constexpr int kGeneral6RMaxCandidates = 24;

// Writes the candidates and returns their count; -1 (with the reason) when the
// elimination loses rank for this target.
int general_6r_candidates(const General6R& d, const Eigen::Matrix<double, 14, 9>& right, const Eigen::Isometry3d& fk,
                          Candidate (&out)[kGeneral6RMaxCandidates], const char** why_not);

// Calls out(Candidate) for each real root; false (with the reason) when the
// elimination loses rank for this target.
template <class Add>
bool general_6r_solve(const General6R& d, const Eigen::Matrix<double, 14, 9>& right, const Eigen::Isometry3d& fk, Add&& out,
                      const char** why_not = nullptr) {
  Candidate found[kGeneral6RMaxCandidates];
  const int count = general_6r_candidates(d, right, fk, found, why_not);
  for (int i = 0; i < count; ++i) out(found[i]);
  return count >= 0;
}

}  // namespace kinegen::closed_form
