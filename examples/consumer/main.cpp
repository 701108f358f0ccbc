// Forward kinematics, the Jacobian and the position identification matrix of
// two arms generated into this project, printed one line each:
//   <arm> fk <12 numbers: [R | p] row by row>
//   <arm> jacobian <6 x n numbers, row by row>
//   <arm> identification <rows> <cols> <largest difference to central differences of fk_errors>
//   <arm> other_target <target> <largest difference of fk and the Jacobian to the Eigen header's>
// for the joint values on the command line (radians; the same for both arms'
// first joints, the rest zero-padded or cut).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "pick_arm/pick_arm.hpp"
#include "side_arm/side_arm.hpp"
#include "side_arm/side_arm_standalone.hpp"
extern "C" {
#include "pick_arm/pick_arm.h"
}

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

// The largest difference between the Eigen header's fk and Jacobian and the other target's, at q.
template <class G>
double difference(const std::vector<double>& values, const double* pose, const double* J) {
  typename G::template JointVector<double> q = G::template JointVector<double>::Zero();
  for (int i = 0; i < G::kDof && i < static_cast<int>(values.size()); ++i) q[i] = values[i];
  const Eigen::Matrix4d T = G::fk(q).matrix();
  const auto Jg = G::jacobian(q);
  double largest = 0;
  for (int i = 0; i < 16; ++i) largest = std::fmax(largest, std::fabs(T(i / 4, i % 4) - pose[i]));
  for (int i = 0; i < 6 * G::kDof; ++i) largest = std::fmax(largest, std::fabs(Jg(i / G::kDof, i % G::kDof) - J[i]));
  return largest;
}

// The joint values, zero-padded or cut to n.
std::vector<double> joints(std::vector<double> q, int n) {
  q.resize(n, 0.0);
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> q;
  for (int i = 1; i < argc; ++i) q.push_back(std::atof(argv[i]));
  report<kinegen::generated::PickArm>("pick_arm", q);
  report<kinegen::generated::SideArm>("side_arm", q);
  {
    const std::vector<double> qc = joints(q, PICK_ARM_DOF);
    double pose[16], J[6 * PICK_ARM_DOF];
    pick_arm_fk(qc.data(), pose);
    pick_arm_jacobian(qc.data(), J);
    std::printf("pick_arm other_target c %.3g\n", difference<kinegen::generated::PickArm>(qc, pose, J));
  }
  {
    using S = kinegen::standalone::SideArm;
    const std::vector<double> qs = joints(q, S::kDof);
    S::Joints qa;
    for (int i = 0; i < S::kDof; ++i) qa[i] = qs[i];
    std::printf("side_arm other_target cpp-standalone %.3g\n",
                difference<kinegen::generated::SideArm>(qs, S::fk(qa).data(), S::jacobian(qa).data()));
  }
  return 0;
}
