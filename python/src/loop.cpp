// Loops through a URDF tree from Python (docs/trees.md): calibrate_loop and
// validate_loop, with the CLI's options (the target poses as its CSV or as
// arrays, held joints, prior, pose weights, the calibrated URDF and the report)
// and the same library checks; messages name the Python arguments.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/loop_result.hpp"

namespace kinegen::python {

py::object python_json(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

namespace {

struct PyLoopCalibration {
  std::shared_ptr<const TreeModel> tree;
  TreeChain loop;
  Measurements poses;
  LoopCalibration result;
  py::object json;  // what `kinegen calibrate --loop --json` prints, as a dict
};

const HeldJointWords kHeldWords{"joints['{}']", "joints={{'{}': VALUE}}"};

// The rows of an (N, width) array as Eigen vectors; ValueError "NAME: expected shape (N, width)".
template <int Width>
std::vector<Eigen::Matrix<double, Width, 1>> fixed_rows(const py::handle& obj, const char* name, long rows, int width = Width) {
  const Array a = real_array(obj, name);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || a.shape(1) != width) {
    throw std::invalid_argument(std::string(name) + ": expected shape (" + (rows >= 0 ? std::to_string(rows) : "N") + ", " +
                                std::to_string(width) + "), got " + std::to_string(a.ndim()) + " dimensions of shape (" +
                                std::to_string(a.ndim() > 0 ? a.shape(0) : 0) +
                                (a.ndim() > 1 ? ", " + std::to_string(a.shape(1)) : "") + ")");
  }
  std::vector<Eigen::Matrix<double, Width, 1>> out;
  for (long k = 0; k < a.shape(0); ++k) out.push_back(row(a, static_cast<std::size_t>(k), width));
  return out;
}

// The target poses: a CSV (as --target-poses), or the arrays q (N, joints), positions (N, 3) and quaternions (N, 4).
Measurements target_poses(const TreeModel& tree, const TreeChain& loop, const py::object& file, const py::object& q,
                          const py::object& positions, const py::object& quaternions, const py::object& joint_names,
                          const std::map<std::string, double>& held) {
  const bool arrays = !q.is_none() || !positions.is_none() || !quaternions.is_none();
  if (!file.is_none() && (arrays || !joint_names.is_none())) {
    throw std::invalid_argument("target_poses: give a file or the arrays q, positions and quaternions, not both");
  }
  if (!file.is_none()) return read_target_poses(path_text(file), tree, loop, held, kHeldWords);
  if (q.is_none() || positions.is_none() || quaternions.is_none()) {
    throw std::invalid_argument("target_poses: give a file, or all of q (N, joints), positions (N, 3) and quaternions (N, 4)");
  }
  TargetPoseArrays rows;
  if (joint_names.is_none()) {
    for (const Joint& j : loop.chain.joints) rows.joints.push_back(j.name);
  } else {
    rows.joints = joint_names.cast<std::vector<std::string>>();
  }
  const auto qs = fixed_rows<Eigen::Dynamic>(q, "q", -1, static_cast<int>(rows.joints.size()));
  rows.q.assign(qs.begin(), qs.end());
  const auto p = fixed_rows<3>(positions, "positions", static_cast<long>(qs.size()));
  const auto x = fixed_rows<4>(quaternions, "quaternions", static_cast<long>(qs.size()));
  rows.position.assign(p.begin(), p.end());
  rows.quaternion.assign(x.begin(), x.end());
  return target_poses_of(rows, tree, loop, held, kHeldWords);
}

struct LoopArguments {
  py::object target_poses, q, positions, quaternions, joint_names;
  std::map<std::string, double> joints;
};

// What a loop calibration identifies (as calibrate --loop --parameters/--fix).
struct LoopChoice {
  py::object parameters;
  std::vector<std::string> fix;
};

PyLoopCalibration calibrate_loop(const py::object& robot, const std::string& a, const std::string& b, const LoopArguments& in,
                                 const std::string& prior, const std::string& pose_weights, const LoopChoice& choice,
                                 const py::object& out_object, const py::object& report_object) {
  CalibrationOptions options;
  options.prior = prior_named(prior);
  options.pose_weights = pose_weights_named(pose_weights);
  choose_parameters(options, choice.parameters, choice.fix);
  PyLoopCalibration c;
  c.tree = std::make_shared<const TreeModel>(load_urdf_tree(path_text(robot)));
  c.loop = tree_chain(*c.tree, a, b);
  c.poses = target_poses(*c.tree, c.loop, in.target_poses, in.q, in.positions, in.quaternions, in.joint_names, in.joints);
  const std::string out = out_object.is_none() ? "" : path_text(out_object),
                    report = report_object.is_none() ? "" : path_text(report_object);
  report::check_loop_outputs(out, report, {"out", "report"});
  report::check_parameters(c.loop.chain, CalibrationKind::Loop, Measurement::Pose, options);  // before the solve, as the CLI
  const std::string source = in.target_poses.is_none() ? "the arrays given" : path_text(in.target_poses);
  std::vector<std::string> notes;
  const auto arm = robot_for(c.loop.chain);  // the loop's generated code when compiled in, as the CLI's
  {
    py::gil_scoped_release release;
    c.result = kinegen::calibrate_loop(*arm, c.poses, options);
    const report::LoopRun run{*c.tree, c.loop, c.result, c.poses, source, out, c.result.chain.warnings, report};
    notes = report::write_loop_outputs(run, report);
  }
  const report::LoopRun run{*c.tree, c.loop, c.result, c.poses, source, out, c.result.chain.warnings, report};
  nlohmann::ordered_json j = report::loop_calibration_json(run);
  for (const std::string& n : notes) j["warnings"].push_back("report: " + n);
  j["backend"] = arm->backend();
  c.json = python_json(j);
  return c;
}

py::object validate_loop(const py::object& robot, const py::object& calibration, const std::string& a, const std::string& b,
                         const LoopArguments& in) {
  const TreeModel tree = load_urdf_tree(path_text(robot));
  const TreeChain loop = tree_chain(tree, a, b);
  const Measurements poses =
      target_poses(tree, loop, in.target_poses, in.q, in.positions, in.quaternions, in.joint_names, in.joints);
  const ChainModel calibrated = load_calibrated_loop(path_text(calibration), loop.chain, "calibration");
  return python_json(report::loop_validation_json(tree, loop, kinegen::validate_loop(loop.chain, calibrated, poses)));
}

// A key of the result's JSON dict.
py::object field(const PyLoopCalibration& c, const char* key) { return c.json[key]; }

void bind_result(py::module_& m) {
  py::class_<PyLoopCalibration>(m, "LoopCalibration", "The result of kinegen.calibrate_loop")
      .def_property_readonly(
          "json", [](const PyLoopCalibration& c) { return c.json; },
          "Everything, as `kinegen calibrate --loop --json` prints it (a dict)")
      .def_property_readonly(
          "loop", [](const PyLoopCalibration& c) { return field(c, "loop"); },
          "The way: a, b, common_ancestor, way, joints [{name, traversed}], moves_both_ends (joints it cannot "
          "see), and the fits")
      .def_property_readonly(
          "joint_names",
          [](const PyLoopCalibration& c) {
            std::vector<std::string> names;
            for (const Joint& j : c.loop.chain.joints) names.push_back(j.name);
            return names;
          },
          "The loop's joints in the way's order (A's side first): q's default columns")
      .def_property_readonly(
          "parameters", [](const PyLoopCalibration& c) { return field(c, "parameters"); },
          "Identified parameters [{name, frame (error frame), estimate, stddev, unit, held_by_prior, in_tree (what "
          "the frame is in the tree)}]")
      .def_property_readonly(
          "eliminated", [](const PyLoopCalibration& c) { return field(c, "eliminated"); },
          "What the poses cannot identify [{name, frame, rule, explanation, absorbed, in_tree}]")
      .def_property_readonly(
          "fit", [](const PyLoopCalibration& c) { return field(c, "loop")["fit"]; },
          "Target-pose RMS on the fitted poses: nominal, registration, calibrated: {position_rms (m), rotation_rms (rad), count}")
      .def_property_readonly("prior", [](const PyLoopCalibration& c) { return field(c, "prior"); })
      .def_property_readonly("pose_weights", [](const PyLoopCalibration& c) { return field(c, "pose_weights"); })
      .def_property_readonly(
          "termination", [](const PyLoopCalibration& c) { return field(c, "termination")["status"]; },
          "How the solve ended: converged, iteration-limit or failure (the JSON's termination.status)")
      .def_property_readonly("converged", [](const PyLoopCalibration& c) { return c.result.chain.converged(); })
      .def_property_readonly(
          "parameter_level", [](const PyLoopCalibration& c) { return c.result.chain.choice.level; },
          "The level or list identified: registration, joint-offsets, geometric or list (parameters=)")
      .def_property_readonly(
          "held_at_start",
          [](const PyLoopCalibration& c) {
            std::vector<std::string> names;
            for (int k : c.result.chain.choice.unreached) names.push_back(error_parameter_name(k));
            return names;
          },
          "The full model's identifiable parameters the chosen set (parameters=, fix=) held at their start values")
      .def_property_readonly("warnings", [](const PyLoopCalibration& c) { return field(c, "warnings"); })
      .def_property_readonly(
          "errors", [](const PyLoopCalibration& c) { return c.result.chain.errors; },
          "All 6(n+1) error parameters of the loop's chain (E_0: A's mount ... E_n: B's mount)")
      .def_property_readonly("stddev", [](const PyLoopCalibration& c) { return c.result.chain.stddev; })
      .def_property_readonly(
          "covariance", [](const PyLoopCalibration& c) { return c.result.chain.covariance; },
          "Of the identified parameters, in the order of .parameters")
      .def_property_readonly(
          "registration", [](const PyLoopCalibration& c) { return c.result.registration; },
          "The registration: the loop's errors with the two mounts alone fitted (E_0 and E_n)");
}

}  // namespace

void bind_loop(py::module_& m) {
  bind_result(m);
  const char* poses_doc =
      "target_poses: a CSV (URDF joint names, then x,y,z,qx,qy,qz,qw: link B's pose in link A's frame, m), or "
      "the arrays q (N, joints; columns joint_names, default the loop's joints in the way's order), positions "
      "(N, 3) and quaternions (N, 4: qx, qy, qz, qw); joints: {name: value} for a joint of the way with no column";
  m.def(
      "calibrate_loop",
      [](const py::object& robot, const std::string& a, const std::string& b, const py::object& target_poses, const py::object& q,
         const py::object& positions, const py::object& quaternions, const py::object& joint_names,
         const std::map<std::string, double>& joints, const std::string& prior, const std::string& pose_weights,
         const py::object& parameters, const std::vector<std::string>& fix, const py::object& out, const py::object& report) {
        return calibrate_loop(robot, a, b, {target_poses, q, positions, quaternions, joint_names, joints}, prior, pose_weights,
                              {parameters, fix}, out, report);
      },
      py::arg("robot"), py::arg("a"), py::arg("b"), py::arg("target_poses") = py::none(), py::kw_only(),
      py::arg("q") = py::none(), py::arg("positions") = py::none(), py::arg("quaternions") = py::none(),
      py::arg("joint_names") = py::none(), py::arg("joints") = std::map<std::string, double>{}, py::arg("prior") = "relevance",
      py::arg("pose_weights") = "estimated", py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
      py::arg("out") = py::none(), py::arg("report") = py::none(),
      (std::string("Calibrate the loop a -> b of a URDF tree from target poses (a camera on link a sees a target on link b), as "
                   "kinegen calibrate ROBOT --loop A:B --target-poses: ") +
       poses_doc +
       "; prior: relevance or none; pose_weights: estimated or reach; parameters: registration (the two mounts), "
       "joint-offsets (and each joint's zero offset), geometric or a list of names (as --parameters); fix: names held at "
       "their start values (as --fix); out: the calibrated URDF of the whole tree; report: a directory for report.html and "
       "report.json")
          .c_str());
  m.def(
      "validate_loop",
      [](const py::object& robot, const py::object& calibration, const std::string& a, const std::string& b,
         const py::object& target_poses, const py::object& q, const py::object& positions, const py::object& quaternions,
         const py::object& joint_names, const std::map<std::string, double>& joints) {
        return validate_loop(robot, calibration, a, b, {target_poses, q, positions, quaternions, joint_names, joints});
      },
      py::arg("robot"), py::arg("calibration"), py::arg("a"), py::arg("b"), py::arg("target_poses") = py::none(), py::kw_only(),
      py::arg("q") = py::none(), py::arg("positions") = py::none(), py::arg("quaternions") = py::none(),
      py::arg("joint_names") = py::none(), py::arg("joints") = std::map<std::string, double>{},
      (std::string("Held-out target poses against a calibrated URDF, as kinegen validate --loop --json: {nominal, registration "
                   "(None when the file stores none), calibrated: {position_rms, rotation_rms, count}, ...}; ") +
       poses_doc)
          .c_str());
}

}  // namespace kinegen::python
