// The view command: the interactive 3D page of a robot (runtime/view), with a
// calibration's arm, IK solutions of a target and measured points. Runs in the
// kinegen-generate helper: the page's frames come from the generator.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "cli.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/urdf_visuals.hpp"
#include "kinegen/view/page.hpp"

namespace kinegen::cli {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  RobotArgument robot;
  std::string calibration, q, target, measurements, out;
};

// The first configuration: --q, else zero moved into the limits.
Eigen::VectorXd first_configuration(const ViewOptions& o, const ChainModel& model) {
  if (!o.q.empty()) return parse_joints(o.q, model, false);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  for (int i = 0; i < model.dof(); ++i) q[i] = std::min(std::max(0.0, model.joints[i].lower), model.joints[i].upper);
  return q;
}

Eigen::Isometry3d parse_target(const std::string& text, const ChainModel& model) {
  const std::vector<double> v = parse_numbers(text, 6, "--target");
  const Eigen::Vector3d xyz(v[0], v[1], v[2]), rpy(v[3], v[4], v[5]);
  check_target_range(xyz, rpy, model, "--target");
  return xyz_rpy(xyz, rpy);
}

// Every IK solution of the target on the shown arm (the calibrated one with
// --calibration: refined for its errors), as `kinegen ik` finds them.
void add_solutions(view::Scene& scene, const Robot& arm, const Eigen::VectorXd& eps) {
  IkOptions options;
  options.current = scene.q;
  IkResult result = solve_ik(arm, *scene.target, options);
  if (result.reachable && eps.any()) result = refine_for_errors(arm, eps, *scene.target, result, options);
  const int chosen = choose_solution(arm.model(), result, options.current);
  for (std::size_t i = 0; i < result.solutions.size(); ++i) {
    const IkSolution& s = result.solutions[i];
    scene.solutions.push_back({s.q, s.within_limits, s.wrist_singular || s.shoulder_singular, static_cast<int>(i) == chosen});
  }
  scene.notes.push_back(result.solutions.empty()
                            ? "kinegen ik finds no solution of the target" + std::string(result.reachable ? "" : " (out of reach)")
                            : fmt::format("{} IK solutions of the target ({} IK); ghosts: green chosen, red outside the "
                                          "limits, orange singular", result.solutions.size(), result.method));
}

// The identified errors and the parameters the identification model leaves out, with the reason.
void add_parameters(view::Scene& scene, const Eigen::VectorXd& eps) {
  const ChainModel& model = scene.nominal;
  const IdentifiabilityReport position = analyze_identifiability(model, Measurement::Position);
  bool pose = false;
  for (int i = 0; i < eps.size(); ++i) {
    if (eps[i] == 0) continue;
    pose = pose || !position.parameters[i].kept;
    scene.identified.push_back({error_parameter_name(i), eps[i], is_rotation_parameter(i) ? "rad" : to_string(model.length_unit)});
  }
  const IdentifiabilityReport report = pose ? analyze_identifiability(model, Measurement::Pose) : position;
  scene.measurement = pose ? "pose" : "position";
  for (const ErrorParameter& p : report.parameters) {
    if (!p.kept) scene.eliminated.push_back({p.name, p.rule + ": " + p.explanation});
  }
}

void add_measurements(view::Scene& scene, const std::string& path, const Robot& nominal, const Robot& arm,
                      const Eigen::VectorXd& eps) {
  std::vector<std::string> warnings;
  const Measurements m = read_measurements(path, nominal.model(), &warnings);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  for (std::size_t i = 0; i < m.size(); ++i) {
    scene.points.push_back({m.q[i], m.position[i], nominal.fk(m.q[i]).translation(), arm.fk_errors(m.q[i], eps).translation()});
  }
  scene.notes.push_back(fmt::format("{} measured points from {}, in the robot's base frame", m.size(), path));
}

// Why a mesh file's bytes are not an STL or COLLADA file the page can draw (empty: they are).
std::string mesh_problem(const std::string& format, const std::string& bytes) {
  if (format == ".dae") return bytes.find("<COLLADA") == std::string::npos ? "not a COLLADA file (no <COLLADA> element)" : "";
  if (bytes.size() >= 84) {  // binary STL: an 80-byte header, a triangle count, 50 bytes a triangle
    std::uint32_t count = 0;
    for (int i = 0; i < 4; ++i) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[80 + i])) << (8 * i);
    if (count > 0 && 84 + 50 * static_cast<std::uint64_t>(count) == bytes.size()) return "";
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  const bool ascii = start != std::string::npos && bytes.compare(start, 5, "solid") == 0 &&
                     bytes.find("facet") != std::string::npos && bytes.find("endsolid") != std::string::npos;
  return ascii ? "" : "not an STL file (neither binary with a matching triangle count nor ASCII solid ... endsolid)";
}

// The URDF's visual meshes that can be read (STL, COLLADA); each one that cannot is said in the notes.
void add_meshes(view::Scene& scene) {
  constexpr std::uintmax_t kMaxBytes = 64u << 20;  // all meshes together
  std::uintmax_t total = 0;
  for (const UrdfMesh& m : urdf_chain_meshes(scene.nominal)) {
    std::string extension = fs::path(m.filename).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    const std::string what = fmt::format("mesh {} (link {})", m.filename, m.link);
    std::error_code error;
    const std::uintmax_t size = m.path.empty() ? 0 : fs::file_size(m.path, error);
    std::ifstream in(m.path, std::ios::binary);
    std::string why;
    if (extension != ".stl" && extension != ".dae") why = "not STL or COLLADA";
    else if (m.path.empty()) why = "file not found";
    else if (!in || error) why = "cannot be read";
    else if (total + size > kMaxBytes) why = fmt::format("the meshes pass {} MiB", kMaxBytes >> 20);
    if (!why.empty()) {
      scene.notes.push_back(what + ": " + why + "; its link is drawn as a cylinder");
      continue;
    }
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (const std::string problem = mesh_problem(extension, bytes.str()); !problem.empty()) {
      scene.notes.push_back(what + ": " + problem + "; its link is drawn as a cylinder");
      continue;
    }
    total += size;
    scene.meshes.push_back({m.frame, m.origin, m.scale, extension.substr(1), m.filename, bytes.str()});
  }
}

int run_view(const ViewOptions& o) {
  if (!view::page_available()) {
    throw UsageError("this kinegen was built without the 3D page (npm was not found at build time; Debian: nodejs npm)");
  }
  if (fs::exists(o.out) && !fs::is_directory(o.out)) throw UsageError("--out: " + o.out + " is a file, not a directory");
  const auto nominal = load_robot(o.robot);
  auto arm = load_robot(o.robot);
  const Eigen::VectorXd eps = apply_calibration(arm, o.calibration);
  view::Scene scene;
  scene.nominal = nominal->model();
  scene.source_name = fs::path(nominal->model().source_path).filename().string();
  if (scene.source_name.empty()) scene.source_name = nominal->model().name;
  if (!o.calibration.empty()) {
    const bool urdf = o.calibration.size() > 5 && o.calibration.compare(o.calibration.size() - 5, 5, ".urdf") == 0;
    scene.calibrated = load_robot(urdf ? RobotArgument{o.calibration, o.robot.base, o.robot.tip} : RobotArgument{o.calibration, "", ""})->model();
    check_same_robot(scene.nominal, *scene.calibrated, o.calibration);
    add_parameters(scene, eps);
    if (!arm->model().joint_terms.empty()) {
      scene.notes.push_back("the calibrated arm is drawn without its joint terms (compliance, sine, cosine); "
                            "kinegen fk CALIBRATED.yaml applies them");
    }
  }
  add_meshes(scene);
  scene.q = first_configuration(o, scene.nominal);
  if (!o.target.empty()) {
    scene.target = parse_target(o.target, scene.nominal);
    scene.target_xyzrpy = parse_numbers(o.target, 6, "--target");
    add_solutions(scene, *arm, eps);
  }
  if (!o.measurements.empty()) add_measurements(scene, o.measurements, *nominal, *arm, eps);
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
