// Inverse kinematics of a target (kinegen/ik.hpp alone):
//   ik ROBOT_FILE q1 q2 ...      (radians; missing joints 0)
// solves for the tool pose fk(q) and prints
//   solutions <count> <method> <largest position residual> <largest rotation residual>
//   nearest <largest |q_s - q| over the joints (by whole turns) of the solution s nearest q> chosen <index>
//   unreachable <1 when so> <distance outside> <reach> (a target 3 reaches from the base)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>

#include "kinegen/ik.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ik ROBOT_FILE q1 q2 ...\n");
    return 2;
  }
  try {
    const std::unique_ptr<kinegen::Robot> arm = kinegen::load_robot(argv[1]);
    const int n = arm->model().dof();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n && i + 2 < argc; ++i) q[i] = std::atof(argv[i + 2]);
    const Eigen::Isometry3d target = arm->fk(q);
    const kinegen::IkSolver solver(*arm);
    kinegen::IkOptions options;
    options.current = q;  // the arm is at q: the search starts there, the chooser prefers what is near it
    const kinegen::IkResult result = solver.solve(target, options);
    double position = 0, rotation = 0;
    for (const kinegen::IkSolution& s : result.solutions) {
      position = std::fmax(position, s.position_residual);
      rotation = std::fmax(rotation, s.rotation_residual);
    }
    std::printf("solutions %zu %s %.3g %.3g\n", result.solutions.size(), kinegen::to_string(result.method), position, rotation);
    // One of the solutions is q itself (by whole turns); the chooser's pick
    // (limits, the robot file's preferences, then nearest q).
    double nearest = INFINITY;
    for (const kinegen::IkSolution& s : result.solutions) {
      double largest = 0;
      for (int i = 0; i < n; ++i) largest = std::fmax(largest, std::fabs(std::remainder(s.q[i] - q[i], 2 * std::numbers::pi)));
      nearest = std::fmin(nearest, largest);
    }
    std::printf("nearest %.3g chosen %d\n", nearest, kinegen::choose_solution(arm->model(), result, q));
    // A target three reaches away along x: unreachable, and by how much.
    Eigen::Isometry3d far = target;
    const double reach = arm->model().reach();
    far.translation() = Eigen::Vector3d(3 * reach, 0, 0);
    const kinegen::IkResult outside = solver.solve(far, kinegen::IkOptions{});
    std::printf("unreachable %d %.17g %.17g\n", outside.reachable ? 0 : 1, outside.distance_outside, reach);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ik: %s\n", e.what());
    return 2;
  }
  return 0;
}
