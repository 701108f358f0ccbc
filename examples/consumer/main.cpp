// Forward kinematics, the Jacobian and the position identification matrix of
// two arms generated into this project, printed one line each:
//   <arm> fk <12 numbers: [R | p] row by row>
//   <arm> jacobian <6 x n numbers, row by row>
//   <arm> identification <rows> <cols> <largest difference to central differences of fk_errors>
// for the joint values on the command line (radians; the same for both arms'
// first joints, the rest zero-padded or cut).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "pick_arm/pick_arm.hpp"
#include "side_arm/side_arm.hpp"

namespace {

template <class G>
void report(const char* arm, const std::vector<double>& values) {
  typename G::template JointVector<double> q = G::template JointVector<double>::Zero();
  for (int i = 0; i < G::kDof && i < static_cast<int>(values.size()); ++i) q[i] = values[i];
  const kinegen::Pose<double> pose = G::fk(q);
  std::printf("%s fk", arm);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) std::printf(" %.17g", pose.rotation(r, c));
    std::printf(" %.17g", pose.translation[r]);
  }
  std::printf("\n%s jacobian", arm);
  const auto J = G::jacobian(q);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < G::kDof; ++c) std::printf(" %.17g", J(r, c));
  // Each kept column of the identification matrix is d(tool position)/d eps_k at eps = 0.
  const auto A = G::identification_matrix_position(q);
  double largest = 0;
  for (int k = 0; k < G::kIdentifiablePosition; ++k) {
    typename G::template ErrorVector<double> plus = G::template ErrorVector<double>::Zero(), minus = plus;
    const double h = 1e-6;
    plus[G::kIdentifiablePositionIndices[k]] = h;
    minus[G::kIdentifiablePositionIndices[k]] = -h;
    const Eigen::Vector3d d = (G::fk_errors(q, plus).translation - G::fk_errors(q, minus).translation) / (2 * h);
    largest = std::fmax(largest, (A.col(k) - d).cwiseAbs().maxCoeff());
  }
  std::printf("\n%s identification %d %d %.3g\n", arm, static_cast<int>(A.rows()), static_cast<int>(A.cols()), largest);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> q;
  for (int i = 1; i < argc; ++i) q.push_back(std::atof(argv[i]));
  report<kinegen::generated::PickArm>("pick_arm", q);
  report<kinegen::generated::SideArm>("side_arm", q);
  return 0;
}
