// Forward kinematics and the Jacobian of a robot file (kinegen/kinematics.hpp alone):
//   fk ROBOT_FILE q1 q2 ...      (radians; missing joints 0)
// prints the backend, then "fk" and [R | p] row by row, then "jacobian" and the 6 x n matrix row by row.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "kinegen/kinematics.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fk ROBOT_FILE q1 q2 ...\n");
    return 2;
  }
  try {
    const std::unique_ptr<kinegen::Robot> arm = kinegen::load_robot(argv[1]);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(arm->model().dof());
    for (int i = 0; i < arm->model().dof() && i + 2 < argc; ++i) q[i] = std::atof(argv[i + 2]);
    const Eigen::Isometry3d T = arm->fk(q);
    std::printf("backend %s\nfk", arm->backend());
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) std::printf(" %.17g", T.linear()(r, c));
      std::printf(" %.17g", T.translation()[r]);
    }
    const Eigen::MatrixXd J = arm->jacobian(q);
    std::printf("\njacobian");
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < J.cols(); ++c) std::printf(" %.17g", J(r, c));
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fk: %s\n", e.what());
    return 2;
  }
  return 0;
}
