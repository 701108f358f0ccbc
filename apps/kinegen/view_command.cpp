// The view command: the interactive 3D page of a robot (runtime/view), with a
// calibration's arm, IK solutions of a target and measured points. Runs in the
// kinegen-generate helper: the page's frames come from the generator.
#include <filesystem>
#include <iostream>
#include <optional>

#include "arguments.hpp"
#include "cli.hpp"
#include "helper_commands.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/view/scene.hpp"

namespace kinegen::cli {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  RobotArgument robot;
  std::string calibration, measurements, out;
  std::optional<std::string> q, target;  // given (even empty) or not
};

// DIR/index.html must not be one of the command's inputs (as_output covers DIR itself).
void check_not_an_input(const std::string& page, const ViewOptions& o) {
  for (const std::string& input : {o.robot.file, o.calibration, o.measurements}) {
    std::error_code error;
    if (!input.empty() && fs::equivalent(input, page, error)) {
      throw UsageError("--out: " + page + " would overwrite the input " + input);
    }
  }
}

int run_view(const ViewOptions& o) {
  if (!view::page_available()) {
    throw UsageError("this kinegen was built without the 3D page (npm was not found at build time; Debian: nodejs npm)");
  }
  std::error_code error;
  if (fs::exists(o.out, error) && !fs::is_directory(o.out, error))
    throw UsageError("--out: " + o.out + " is a file, not a directory");
  if (error) throw UsageError("--out: " + o.out + ": " + error.message());
  const std::string page = (fs::path(o.out) / "index.html").string();
  check_not_an_input(page, o);
  const auto nominal = load_robot(o.robot);
  auto arm = load_robot(o.robot);
  ChainModel calibrated;
  const Eigen::VectorXd eps = apply_calibration(arm, o.calibration, &calibrated);
  view::Scene scene = view::scene_of(nominal->model());
  if (!o.calibration.empty()) {
    // A calibrated URDF holds its geometry, not error entries: then its own record of them, if any.
    view::set_calibration(scene, calibrated, calibrated.errors.size() == eps.size() ? calibrated.errors : eps);
  }
  if (o.q) scene.q = parse_joints(*o.q, scene.nominal, false);
  if (o.target) {
    scene.target_xyzrpy = parse_numbers(*o.target, 6, "--target");
    const std::vector<double>& v = scene.target_xyzrpy;
    const Eigen::Vector3d xyz(v[0], v[1], v[2]), rpy(v[3], v[4], v[5]);
    check_target_range(xyz, rpy, scene.nominal, "--target");
    view::set_target(scene, *arm, eps, xyz_rpy(xyz, rpy));
  }
  if (!o.measurements.empty()) {
    std::vector<std::string> warnings;
    const Measurements m = read_measurements(o.measurements, nominal->model(), &warnings);
    for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
    view::add_points(scene, m, *nominal, o.measurements);
  }
  const std::string html = view::page_html(scene);
  make_output_directory(o.out);
  write_file_atomically(page, html);
  std::cout << view::scene_summary(scene, page, html.size());
  return 0;
}

}  // namespace

void add_view_commands(CLI::App& app, Command& command) {
  auto v = std::make_shared<ViewOptions>();
  auto* view = app.add_subcommand("view", helper_description("view"));
  add_robot_options(view, v->robot);
  view->add_option("--calibration", v->calibration, "Calibrated robot file: the calibrated arm over the nominal one");
  view->add_option("--q", v->q, "The first configuration, comma-separated (rad; prismatic joints in the length unit)");
  view->add_option("--target", v->target, "An IK target x,y,z,roll,pitch,yaw (length unit, rad): every solution is drawn");
  view->add_option("--measurements", v->measurements, "Measured tool positions (CSV) drawn with their residuals");
  as_output(view->add_option("--out", v->out, "Output directory (writes DIR/index.html)")->required());
  on_run(view, command, v, run_view);
}

}  // namespace kinegen::cli
