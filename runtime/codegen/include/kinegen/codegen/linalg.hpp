// Dense decompositions compiled once (src/linalg.cpp). Eigen's pivoted QR, SVD,
// complete orthogonal and symmetric eigen decompositions of a dynamic matrix
// cost 4 to 17 s of compile time in every file that instantiates one; files
// call these instead. Each is the Eigen decomposition named in its comment,
// with Eigen's defaults unless a threshold is given.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace kinegen::linalg {

// Eigen::ColPivHouseholderQR of a, built once and solved or queried many times.
class PivotedQr {
 public:
  // threshold: relative pivot threshold for rank() and solve() (Eigen's
  // setThreshold); a negative value keeps Eigen's default.
  explicit PivotedQr(const Eigen::MatrixXd& a, double threshold = -1);
  ~PivotedQr();
  PivotedQr(PivotedQr&&) noexcept;
  PivotedQr& operator=(PivotedQr&&) noexcept;

  int rank() const;
  // Column indices of a, most independent first: the first rank() span a's range.
  std::vector<int> column_order() const;
  // The basic least-squares solution x of a x = b (the columns beyond rank() get zero).
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// rank of a at a relative pivot threshold (pivoted QR); 0 for no columns.
int numeric_rank(const Eigen::MatrixXd& a, double threshold);

// Singular values of a, largest first (Eigen::JacobiSVD).
Eigen::VectorXd singular_values(const Eigen::MatrixXd& a);

// The right singular vector of a's smallest singular value, unit length
// (Eigen::JacobiSVD with full V): the null vector of a homogeneous system.
Eigen::VectorXd smallest_right_singular_vector(const Eigen::MatrixXd& a);

// The minimum-norm least-squares solution of a x = b
// (Eigen::CompleteOrthogonalDecomposition): well defined when a loses rank.
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

// Eigenvalues of the symmetric matrix a, ascending (Eigen::SelfAdjointEigenSolver).
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& a);

// Newton step of a pose residual: a solution x of J x = e for a 6 x n Jacobian
// (n <= 8) by full-pivoting LU (Eigen::FullPivLU), without allocation.
void pose_newton_step(const double* jacobian, int n, const double* e, double* x);

}  // namespace kinegen::linalg
