// The view command: the interactive 3D page of a robot (runtime/view), with a
// calibration's arm, IK solutions of a target and measured points. Runs in the
// kinegen-generate helper: the page's frames come from the generator.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "cli.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/view/scene.hpp"

namespace kinegen::cli {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  RobotArgument robot;
  std::string calibration, q, target, measurements, out;
};

Eigen::Isometry3d parse_target(const std::string& text, const ChainModel& model) {
  const std::vector<double> v = parse_numbers(text, 6, "--target");
  const Eigen::Vector3d xyz(v[0], v[1], v[2]), rpy(v[3], v[4], v[5]);
  check_target_range(xyz, rpy, model, "--target");
  return xyz_rpy(xyz, rpy);
}

int run_view(const ViewOptions& o) {
  if (!view::page_available()) {
    throw UsageError("this kinegen was built without the 3D page (npm was not found at build time; Debian: nodejs npm)");
  }
  if (fs::exists(o.out) && !fs::is_directory(o.out)) throw UsageError("--out: " + o.out + " is a file, not a directory");
  const auto nominal = load_robot(o.robot);
  auto arm = load_robot(o.robot);
  const Eigen::VectorXd eps = apply_calibration(arm, o.calibration);
  view::Scene scene = view::scene_of(nominal->model());
  if (!o.calibration.empty()) {
    const bool urdf = o.calibration.size() > 5 && o.calibration.compare(o.calibration.size() - 5, 5, ".urdf") == 0;
    const ChainModel calibrated =
        load_robot(urdf ? RobotArgument{o.calibration, o.robot.base, o.robot.tip} : RobotArgument{o.calibration, "", ""})->model();
    check_same_robot(scene.nominal, calibrated, o.calibration);
    view::set_calibration(scene, calibrated, eps);
  }
  if (!o.q.empty()) scene.q = parse_joints(o.q, scene.nominal, false);
  if (!o.target.empty()) {
    view::set_target(scene, *arm, eps, parse_target(o.target, scene.nominal));
    scene.target_xyzrpy = parse_numbers(o.target, 6, "--target");
  }
  if (!o.measurements.empty()) {
    std::vector<std::string> warnings;
    const Measurements m = read_measurements(o.measurements, nominal->model(), &warnings);
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    view::add_points(scene, m, *nominal, eps, scene.calibrated ? scene.calibrated->joint_terms : JointTerms{}, o.measurements);
  }
  const std::string html = view::page_html(scene);
  make_output_directory(o.out);
  const std::string page = (fs::path(o.out) / "index.html").string();
  write_file_atomically(page, html);
  std::cout << fmt::format("wrote {} ({:.0f} KB): {}, {} joints{}{}{}\n", page, html.size() / 1024.0, scene.nominal.name,
                           scene.nominal.dof(), scene.calibrated ? ", nominal and calibrated" : "",
                           scene.target ? fmt::format(", {} IK solutions", scene.solutions.size()) : "",
                           scene.points.empty() ? "" : fmt::format(", {} measured points", scene.points.size()));
  for (const std::string& n : scene.notes) std::cout << "  " << n << "\n";
  return 0;
}

}  // namespace

void add_view_commands(CLI::App& app, Command& command) {
  auto v = std::make_shared<ViewOptions>();
  auto* view = app.add_subcommand("view", "An interactive 3D page of the robot (DIR/index.html, works offline)");
  add_robot_options(view, v->robot);
  view->add_option("--calibration", v->calibration, "Calibrated robot file: the calibrated arm over the nominal one");
  view->add_option("--q", v->q, "The first configuration, comma-separated (rad; prismatic joints in the length unit)");
  view->add_option("--target", v->target, "An IK target x,y,z,roll,pitch,yaw (length unit, rad): every solution is drawn");
  view->add_option("--measurements", v->measurements, "Measured tool positions (CSV) drawn with their residuals");
  as_output(view->add_option("--out", v->out, "Output directory (writes DIR/index.html)")->required());
  on_run(view, command, v, run_view);
}

}  // namespace kinegen::cli
