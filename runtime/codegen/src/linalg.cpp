#include "kinegen/codegen/linalg.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace kinegen::linalg {

struct PivotedQr::Impl {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
};

PivotedQr::PivotedQr(const Eigen::MatrixXd& a, double threshold)
    : impl_(new Impl{Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(a)}) {
  if (threshold >= 0) impl_->qr.setThreshold(threshold);
}
PivotedQr::~PivotedQr() = default;
PivotedQr::PivotedQr(PivotedQr&&) noexcept = default;
PivotedQr& PivotedQr::operator=(PivotedQr&&) noexcept = default;

int PivotedQr::rank() const { return static_cast<int>(impl_->qr.rank()); }

std::vector<int> PivotedQr::column_order() const {
  const auto& indices = impl_->qr.colsPermutation().indices();
  return std::vector<int>(indices.data(), indices.data() + indices.size());
}

Eigen::VectorXd PivotedQr::solve(const Eigen::VectorXd& b) const { return impl_->qr.solve(b); }

int numeric_rank(const Eigen::MatrixXd& a, double threshold) {
  if (a.cols() == 0 || a.rows() == 0) return 0;
  return PivotedQr(a, threshold).rank();
}

Eigen::VectorXd singular_values(const Eigen::MatrixXd& a) { return Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues(); }

Eigen::VectorXd smallest_right_singular_vector(const Eigen::MatrixXd& a) {
  if (a.cols() == 0) throw std::invalid_argument("smallest_right_singular_vector: a matrix without columns");
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  return svd.matrixV().col(a.cols() - 1);
}

Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return a.completeOrthogonalDecomposition().solve(b);
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues();
}

void pose_newton_step(const double* jacobian, int n, const double* e, double* x) {
  constexpr int kMax = 8;
  if (n < 1 || n > kMax) throw std::invalid_argument("pose_newton_step: " + std::to_string(n) + " joints (1 to 8)");
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMax>;
  const Jacobian J = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>(jacobian, 6, n);
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> step =
      Eigen::FullPivLU<Jacobian>(J).solve(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(e));
  Eigen::Map<Eigen::VectorXd>(x, n) = step;
}

}  // namespace kinegen::linalg
