// The batch commands: fk, jacobian and ik on a CSV of rows (io/batch_file.hpp).
#include <fmt/format.h>

#include <iostream>

#include "arguments.hpp"
#include "batch.hpp"
#include "cli.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/batch_file.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen::cli {

namespace {

void emit(const std::string& text, const std::string& out) {
  if (out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(out, text);
  }
}

// The configurations file's rows, with a warning on stderr for those outside the
// joint limits (as --q warns for one configuration).
std::vector<Eigen::VectorXd> configurations_of(const ChainModel& model, const std::string& file) {
  auto rows = read_configurations(file, model);
  if (const std::string w = outside_limits_warning(model, rows, file); !w.empty()) std::cerr << "warning: " << w << "\n";
  return rows;
}

}  // namespace

int run_fk_batch(const Robot& robot, const std::string& configurations, const std::string& out) {
  emit(fk_batch_text(robot, configurations_of(robot.model(), configurations)), out);
  return 0;
}

int run_jacobian_batch(const Robot& robot, const std::string& configurations, const std::string& out) {
  emit(jacobian_batch_text(robot, configurations_of(robot.model(), configurations)), out);
  return 0;
}

int run_ik_batch(const Robot& robot, const std::string& poses, const IkOptions& options,
                 const std::optional<Eigen::VectorXd>& calibration_errors, const std::string& out) {
  const ChainModel& model = robot.model();
  const auto rows = read_ik_targets(poses);
  std::string text = ik_batch_header(model);
  int unreachable = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {  // every target checked before any is solved
    check_target_range(rows[r].head<3>(), rows[r].tail<3>(), model, fmt::format("{} line {}", poses, r + 2));
  }
  const IkSolver solver(robot);  // the closed form derived once for every row
  for (const Eigen::VectorXd& row : rows) {
    const Eigen::Isometry3d target = xyz_rpy(row.head<3>(), row.tail<3>());
    IkResult result = solver.solve(target, options);
    if (calibration_errors && result.reachable) {
      result = refine_for_errors(robot, *calibration_errors, target, result, options);
    }
    const int chosen = result.reachable ? choose_solution(model, result, options.current, options.weights) : -1;
    IkBatchRow line{row, static_cast<int>(result.solutions.size())};
    if (chosen >= 0) {
      const IkSolution& s = result.solutions[chosen];
      line.chosen = &s.q;
      line.position_residual = s.position_residual;
      line.rotation_residual = s.rotation_residual;
    } else {
      ++unreachable;
    }
    append_ik_batch_row(text, model, line);
  }
  emit(text, out);
  if (unreachable) std::cerr << "kinegen ik: " << unreachable << " of " << rows.size() << " targets unreachable\n";
  return 0;
}

}  // namespace kinegen::cli
