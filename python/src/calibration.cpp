// Calibration from Python: calibrate, validate, plan_poses and simulated
// campaigns, over numpy arrays of configurations and measurements.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <tuple>

#include "bindings.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/cross_validation.hpp"

namespace kinegen::python {

Prior prior_named(const std::string& name) {
  if (const auto p = prior_from_string(name)) return *p;
  throw std::invalid_argument("prior: expected 'relevance' or 'none', got '" + name + "'");
}

PoseWeights pose_weights_named(const std::string& name) {
  if (const auto w = pose_weights_from_string(name)) return *w;
  throw std::invalid_argument("pose_weights: expected 'reach' or 'estimated', got '" + name + "'");
}

JointTermSet term_set_named(const std::string& name) {
  if (const auto t = joint_term_set_from_string(name)) return *t;
  throw std::invalid_argument("terms: expected 'none', 'compliance', 'harmonics', 'all' or 'auto', got '" + name + "'");
}

void choose_method(CalibrationOptions& options, const std::string& method, const std::string& loss) {
  const auto chosen_method = calibration_method_from_string(method);
  if (!chosen_method) throw std::invalid_argument("method: expected 'lm' or 'linear', got '" + method + "'");
  options.method = *chosen_method;
  const auto chosen_loss = robust_loss_from_string(loss);
  if (!chosen_loss) throw std::invalid_argument("loss: expected 'none', 'huber' or 'cauchy', got '" + loss + "'");
  options.loss = *chosen_loss;
}

// parameters=: a level ("registration", "joint-offsets", "geometric") or a list
// of names as `kinegen model` prints them; fix=: names held at their start values.
void choose_parameters(CalibrationOptions& options, const py::object& parameters, const std::vector<std::string>& fix) {
  options.fixed = fix;
  if (py::isinstance<py::str>(parameters)) {
    const std::string word = parameters.cast<std::string>();
    const auto level = parameter_level_from_string(word);
    if (!level || *level == ParameterLevel::List) {
      throw std::invalid_argument(
          "parameters: expected 'registration', 'joint-offsets', 'geometric' or a list of parameter names, got '" +
          word.substr(0, 40) + "'");
    }
    options.parameters = *level;
    return;
  }
  options.parameters = ParameterLevel::List;
  options.parameter_names = parameters.cast<std::vector<std::string>>();
}

// Contacts from Q (N, dof) and N point names.
PointContacts contacts_of(const PyRobot& r, const py::object& Q_object, const std::vector<std::string>& names) {
  const int n = r.model().dof();
  const Array Q = real_array(Q_object, "Q");
  const Rows rows = checked_joint_rows(Q, r.model(), "Q");
  if (rows.count != names.size()) {
    throw std::invalid_argument("points: expected one name per row of Q (" + std::to_string(rows.count) + "), got " +
                                std::to_string(names.size()));
  }
  PointContacts c;
  c.path = "the points given";
  for (const std::string& name : names) {
    if (const std::string problem = point_name_problem(name); !problem.empty()) throw std::invalid_argument("points: " + problem);
  }
  for (std::size_t k = 0; k < rows.count; ++k) {
    int p = c.find(names[k]);
    if (p < 0) p = static_cast<int>(c.names.size()), c.names.push_back(names[k]);
    c.q.push_back(row(Q, k, n));
    c.point.push_back(p);
    c.line.push_back(0);
  }
  return c;
}

// Checked by the library (check_distances), in words that name the distance, not an option.
std::vector<KnownDistance> distances_of(const std::vector<std::tuple<std::string, std::string, double>>& d) {
  std::vector<KnownDistance> out;
  for (const auto& [a, b, v] : d) out.push_back({a, b, v});
  return out;
}

PointInputs point_inputs(const PyRobot& r, const py::object& Q, const std::vector<std::string>& points,
                         const std::vector<std::tuple<std::string, std::string, double>>& distances, const PointWords& words) {
  PointInputs in;
  choose_parameters(in.options, words.parameters, words.fix);
  in.options.terms = term_set_named(words.terms);
  in.options.prior = prior_named(words.prior);
  in.contacts = contacts_of(r, Q, points);
  in.distances = distances_of(distances);
  return in;
}

namespace {

py::dict terms_dict(const JointTerms& t, const JointTerms& sd) {
  py::dict d;
  auto put = [&](const char* name, const Eigen::VectorXd& v, const Eigen::VectorXd& s) {
    if (v.size() == 0) return;
    d[name] = v;
    d[(std::string(name) + "_stddev").c_str()] = s;
  };
  put("compliance", t.compliance, sd.compliance);
  put("sine", t.sine, sd.sine);
  put("cosine", t.cosine, sd.cosine);
  return d;
}

// The parameters by name and the calibrated arm (the robot's own joint terms,
// from a calibrated file, plus the ones identified through them).
void finish(const PyRobot& r, PyCalibration& out) {
  for (int k : out.result.identifiability.kept) {
    out.parameters[py::str(error_parameter_name(k))] = out.result.errors[k];
    out.stddev[py::str(error_parameter_name(k))] = out.result.stddev[k];
  }
  ChainModel calibrated = r.model();
  apply_errors(calibrated, out.result.errors);
  const JointTerms total = joint_terms_sum(calibrated.joint_terms, out.result.joint_terms, calibrated.dof());
  out.calibrated = std::make_shared<PyRobot>();
  out.calibrated->robot = with_joint_terms(numeric_robot(std::move(calibrated)), total);
  out.start = std::make_shared<PyRobot>(r);
  if (out.result.registration.size() == out.result.errors.size()) {
    ChainModel registered = r.model();  // on the start's own errors, as a calibrated file stores it
    registered.joint_terms = {};
    apply_errors(registered, out.result.registration);
    out.registered = numeric_robot(std::move(registered));
  }
}

PyCalibration calibrate(const PyRobot& r, const py::object& Q, const py::object& P, const std::string& method,
                        const std::string& loss, const std::string& terms, const std::string& pose_weights,
                        const py::object& position_sigma, const py::object& rotation_sigma, const py::object& parameters,
                        const std::vector<std::string>& fix) {
  CalibrationOptions options;
  choose_parameters(options, parameters, fix);
  options.terms = term_set_named(terms);
  options.pose_weights = pose_weights_named(pose_weights);
  choose_method(options, method, loss);
  const Measurements m = measurements(r, Q, P, position_sigma, rotation_sigma);
  PyCalibration out;
  {
    py::gil_scoped_release release;
    out.result = kinegen::calibrate(*r.robot, m, options);
    out.json = report::calibration_json(report::instrument_summary(r.model(), m, out.result, options.method, options.loss, {}));
  }
  finish(r, out);
  return out;
}

// Every series, (Q, P) or a read_measurements dict, measured in its own sensor frame.
PyCalibration calibrate_sensor_frames(const PyRobot& r, const py::list& series, const std::string& terms,
                                      const std::string& pose_weights, const py::object& parameters,
                                      const std::vector<std::string>& fix, const std::string& loss) {
  if (series.empty())
    throw std::invalid_argument("series: expected a list of (Q, P) pairs or measurement dicts, got an empty list");
  CalibrationOptions options;
  choose_parameters(options, parameters, fix);
  options.terms = term_set_named(terms);
  options.pose_weights = pose_weights_named(pose_weights);
  const bool choose_loss = loss == "auto";  // as calibrate --frame sensor --loss auto: each series held out in turn
  if (!choose_loss && !robust_loss_from_string(loss))
    throw std::invalid_argument("loss: expected 'none', 'huber', 'cauchy' or 'auto', got '" + loss + "'");
  choose_method(options, "lm", choose_loss ? "huber" : loss);
  std::vector<Measurements> m;
  std::vector<std::string> names;
  for (const py::handle& item : series)
    m.push_back(series_measurements(r, item)), names.push_back("series[" + std::to_string(names.size()) + "]");
  if (const std::string problem = repeated_series_problem(m, names); !problem.empty()) throw std::invalid_argument(problem);
  PyCalibration out;
  {
    py::gil_scoped_release release;
    std::optional<LossSelection> losses;
    if (choose_loss) losses = choose_loss_by_sessions(*r.robot, m, names, options, SessionFrame::Sensor);
    if (losses) options.loss = losses->chosen;
    SeriesCalibration c = calibrate_with_sensor_frames(*r.robot, m, options);
    report::CalibrationSummary s = report::sensor_frames_summary(r.model(), m, names, c);
    s.loss = options.loss;
    if (losses) report::add_loss_selection(s, *losses);
    out.json = report::calibration_json(s);
    out.result = std::move(c.arm);
    out.frames = std::move(c.frames);
  }
  finish(r, out);
  return out;
}

Eigen::MatrixXd plan(const PyRobot& r, int count, const std::string& measure, const std::string& criterion, std::uint64_t seed) {
  const std::map<std::string, ObservabilityIndex> indices = {
      {"O1", ObservabilityIndex::O1}, {"O3", ObservabilityIndex::O3}, {"O5", ObservabilityIndex::O5}};
  const auto it = indices.find(criterion);
  if (it == indices.end()) throw std::invalid_argument("criterion: expected 'O1', 'O3' or 'O5', got '" + criterion + "'");
  std::vector<Eigen::VectorXd> poses;
  {
    py::gil_scoped_release release;
    poses = plan_poses(r.model(), measurement_of(measure), count, it->second, seed);
  }
  Eigen::MatrixXd out(poses.size(), r.model().dof());
  for (std::size_t k = 0; k < poses.size(); ++k) out.row(k) = poses[k].transpose();
  return out;
}

// A simulated campaign: the arm with hidden errors `truth` measured at Q with
// Gaussian noise (length unit; orientation noise scaled by the reach).
Eigen::MatrixXd simulate(const PyRobot& r, const py::object& Q_object, const py::object& truth_object, const std::string& measure,
                         double noise, std::uint64_t seed, double compliance) {
  const int n = r.model().dof();
  const Array Q = real_array(Q_object, "simulate: Q"), truth_array = real_array(truth_object, "simulate: truth");
  if (truth_array.ndim() != 1) throw std::invalid_argument("simulate: truth: expected a vector of error parameters");
  const Eigen::VectorXd truth = row(truth_array, 0, static_cast<int>(truth_array.shape(0)));
  const Rows rows = joint_rows(Q, n, "simulate");
  std::vector<Eigen::VectorXd> qs;
  for (std::size_t k = 0; k < rows.count; ++k) qs.push_back(row(Q, k, n));
  SimulationOptions options;
  options.kind = measurement_of(measure);
  options.noise = noise;
  // As the CLI's --compliance: one sag for every joint, from 0 to 1.
  if (!(std::isfinite(compliance) && compliance >= 0 && compliance <= 1)) {
    throw std::invalid_argument("simulate: compliance: expected a finite value from 0 to 1, got " + number_text(compliance));
  }
  if (compliance != 0) options.terms.compliance = Eigen::VectorXd::Constant(n, compliance);
  std::mt19937_64 rng(seed);
  const Measurements m = simulate_measurements(*r.robot, truth, qs, options, rng);
  Eigen::MatrixXd out(m.size(), options.kind == Measurement::Pose ? 6 : 3);
  for (std::size_t k = 0; k < m.size(); ++k) {
    out.row(k).head<3>() = m.position[k].transpose();
    if (options.kind == Measurement::Pose) out.row(k).tail<3>() = m.rotation[k].transpose();
  }
  return out;
}

PyCalibration calibrate_points(const PyRobot& r, const py::object& Q, const std::vector<std::string>& points,
                               const std::vector<std::tuple<std::string, std::string, double>>& distances, const std::string& terms,
                               const std::string& prior, const py::object& parameters, const std::vector<std::string>& fix) {
  const PointInputs in = point_inputs(r, Q, points, distances, {terms, prior, parameters, fix});
  const CalibrationOptions& options = in.options;
  const PointContacts& c = in.contacts;
  const std::vector<KnownDistance>& d = in.distances;
  PyCalibration out;
  {
    py::gil_scoped_release release;
    PointCalibration p = calibrate_with_fixed_points(*r.robot, c, d, options);
    const PointEvaluation after = evaluate_points(*r.robot, p.arm.errors, c, d, p.arm.joint_terms);
    out.json = report::calibration_json(report::fixed_points_summary(r.model(), c, d.size(), p, after));
    out.result = std::move(p.arm);
    out.points = std::move(p.points);
  }
  finish(r, out);
  return out;
}

py::tuple plan_points(const PyRobot& r, const std::map<std::string, Eigen::Vector3d>& points, int count, std::uint64_t seed) {
  std::vector<NamedPoint> targets;
  for (const auto& [name, x] : points) targets.push_back({name, x});
  std::vector<std::vector<Eigen::VectorXd>> planned;
  {
    py::gil_scoped_release release;
    planned = plan_point_poses(r.model(), targets, count, seed);  // its refusals name `points` and `count`
  }
  Eigen::MatrixXd Q(count * static_cast<int>(targets.size()), r.model().dof());
  std::vector<std::string> labels;
  for (std::size_t p = 0; p < planned.size(); ++p) {
    for (const auto& q : planned[p])
      Q.row(static_cast<Eigen::Index>(labels.size())) = q.transpose(), labels.push_back(targets[p].name);
  }
  return py::make_tuple(Q, labels);
}

using CalibrationClass = py::class_<PyCalibration>;

// The unknowns beside the arm: sensor frames and fixed points.
void bind_other_unknowns(CalibrationClass& cls);

// kinegen.Calibration: what every calibrate function returns.
void bind_result(py::module_& m) {
  CalibrationClass cls(m, "Calibration", "The result of kinegen.calibrate");
  bind_other_unknowns(cls);
  cls.def_property_readonly(
         "json", [](const PyCalibration& c) { return python_json(c.json); },
         "Everything, as `kinegen calibrate --json` prints it (a dict; docs/calibration-json.md)")
      .def_readonly("parameters", &PyCalibration::parameters, "Identified error parameters by name")
      .def_readonly("stddev", &PyCalibration::stddev, "Their standard deviations")
      .def_property_readonly(
          "errors", [](const PyCalibration& c) { return c.result.errors; }, "All 6(n+1) parameters")
      .def_property_readonly(
          "sigma", [](const PyCalibration& c) { return c.result.sigma; }, "Noise level of the residuals")
      .def_property_readonly("covariance", [](const PyCalibration& c) { return c.result.covariance; })
      .def_property_readonly("residual_rms", [](const PyCalibration& c) { return c.result.rms_after; })
      .def_property_readonly("residual_rms_before", [](const PyCalibration& c) { return c.result.rms_before; })
      .def_property_readonly("converged", [](const PyCalibration& c) { return c.result.converged(); })
      .def_property_readonly(
          "termination", [](const PyCalibration& c) { return std::string(to_string(c.result.termination)); },
          "How the solve ended: converged or iteration-limit (its message in warnings); a failed or diverged solve raises "
          "RuntimeError")
      .def_property_readonly("warnings", [](const PyCalibration& c) { return c.result.warnings; })
      .def_property_readonly(
          "parameter_level", [](const PyCalibration& c) { return c.result.choice.level; },
          "The level or list identified: registration, joint-offsets, geometric or list (parameters=)")
      .def_property_readonly(
          "held_at_start",
          [](const PyCalibration& c) {
            std::vector<std::string> names;
            for (int k : c.result.choice.unreached) names.push_back(error_parameter_name(k));
            return names;
          },
          "The full model's identifiable parameters the chosen set (parameters=, fix=) held at their start values")
      .def_property_readonly(
          "poorly_observable",
          [](const PyCalibration& c) {
            py::list l;
            for (const auto& p : c.result.poorly_observable) l.append(py::make_tuple(p.name, p.variance_inflation));
            return l;
          },
          "(parameter, variance inflation) of every poorly observable parameter, worst first (warnings sums them up in one line)")
      .def_property_readonly(
          "prior",
          [](const PyCalibration& c) {
            py::dict d;
            d["kind"] = std::string(to_string(c.result.prior));
            if (c.result.prior != Prior::None) {
              d["effective_parameters"] = c.result.effective_parameters;
              d["held_at_nominal"] = c.result.held_by_prior;
            }
            return d;
          },
          "The prior: {kind, effective_parameters (how many the data determine), held_at_nominal (names)}")
      .def_property_readonly(
          "joint_terms", [](const PyCalibration& c) { return terms_dict(c.result.joint_terms, c.result.joint_terms_stddev); },
          "Identified non-geometric terms: compliance, sine, cosine (one per joint) and their *_stddev; {} without")
      .def_property_readonly(
          "term_selection",
          [](const PyCalibration& c) {
            py::list l;
            for (const auto& t : c.result.term_selection) l.append(py::make_tuple(t.name, t.cv_rms, t.chosen));
            return l;
          },
          "With terms='auto': (terms, cross-validated RMS, chosen) per candidate")
      .def_property_readonly(
          "pose_weights",
          [](const PyCalibration& c) {
            py::dict d;
            d["mode"] = c.result.estimated_position_sigma > 0 ? "estimated" : "reach";
            if (c.result.estimated_position_sigma > 0) {
              d["position_sigma"] = c.result.estimated_position_sigma;
              d["rotation_sigma"] = c.result.estimated_rotation_sigma;
            }
            return d;
          },
          "How pose rows were weighted: mode, and the estimated residual levels per coordinate (length unit, rad)");
}

void bind_other_unknowns(CalibrationClass& cls) {
  cls.def_property_readonly(
         "frames",
         [](const PyCalibration& c) {
           std::vector<Eigen::Matrix4d> f;
           for (const auto& s : c.frames) f.push_back(s.world_from_sensor.matrix());
           return f;
         },
         "calibrate_sensor_frames: world_from_sensor (4x4) of each series")
      .def_property_readonly(
          "frames_stddev",
          [](const PyCalibration& c) {
            std::vector<Eigen::Matrix<double, 6, 1>> f;
            for (const auto& s : c.frames) f.push_back(s.stddev);
            return f;
          },
          "Their standard deviations: rotation x, y, z (rad, a right perturbation), translation x, y, z")
      .def_property_readonly(
          "points",
          [](const PyCalibration& c) {
            py::dict d;
            for (const auto& p : c.points) d[py::str(p.name)] = p.position;
            return d;
          },
          "calibrate_points: the identified fixed points by name (world frame, length unit)")
      .def_property_readonly(
          "points_stddev",
          [](const PyCalibration& c) {
            py::dict d;
            for (const auto& p : c.points) d[py::str(p.name)] = p.stddev;
            return d;
          },
          "Their standard deviations")
      .def_property_readonly(
          "not_identifiable",
          [](const PyCalibration& c) {
            py::list l;
            for (const auto& p : c.result.identifiability.parameters) {
              if (!p.kept) l.append(py::make_tuple(p.name, p.rule, p.explanation));
            }
            return l;
          },
          "(parameter, rule, why) of every parameter the data cannot identify")
      .def_readonly("calibrated", &PyCalibration::calibrated, "The calibrated arm, a kinegen.Robot");
}

}  // namespace

void bind_calibration(py::module_& m) {
  bind_result(m);
  m.def("calibrate", &calibrate, py::arg("robot"), py::arg("Q"), py::arg("P"), py::arg("method") = "lm", py::arg("loss") = "none",
        py::arg("terms") = "none", py::arg("pose_weights") = "reach", py::arg("position_sigma") = py::none(),
        py::arg("rotation_sigma") = py::none(), py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
        "Identify the error parameters from measured positions (N, 3) or poses (N, 6); parameters: registration (base "
        "and tool point), joint-offsets (and each joint's zero offset), geometric (every identifiable one) or a list of "
        "names as `kinegen model` prints them; fix: names held at their start values; terms: none, compliance, "
        "harmonics, all or auto (cross-validation keeps those that help); pose_weights: reach or estimated "
        "(rotation rows against position rows by their residual levels); position_sigma, rotation_sigma: (N, 3) "
        "per-row standard deviations that weight the rows (length unit, rad)");
  m.def("calibrate_sensor_frames", &calibrate_sensor_frames, py::arg("robot"), py::arg("series"), py::arg("terms") = "none",
        py::arg("pose_weights") = "reach", py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
        py::arg("loss") = "none",
        "Identify the arm's errors (parameters, fix: as in calibrate) and one sensor frame per series from [(Q, P), ...] or "
        "read_measurements dicts "
        "(their sigmas weight the rows), measured in each sensor's own frame (a closed-form registration starts the "
        "solve); the frames in .frames, the joint terms as in calibrate; loss: none, huber, cauchy or auto (each series "
        "held out in turn, as calibrate --frame sensor --loss auto; the choice in .json's loss_selection)");
  m.def("calibrate_points", &calibrate_points, py::arg("robot"), py::arg("Q"), py::arg("points"),
        py::arg("distances") = std::vector<std::tuple<std::string, std::string, double>>{}, py::arg("terms") = "none",
        py::arg("prior") = "relevance", py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
        "No instrument (parameters, fix: as in calibrate): identify the error parameters from configurations Q (N, dof) in which "
        "the tool sat at the "
        "named fixed point points[k] (unknown positions; 2 rows or more each), with known distances [(A, B, length)]; "
        "the points in .points, what cannot be identified and why in .not_identifiable; prior: relevance (the "
        "parameters the contacts barely determine held at nominal: .prior) or none (docs/fixed-points.md)");
  m.def("plan_point_poses", &plan_points, py::arg("robot"), py::arg("points"), py::arg("count") = 30, py::arg("seed") = 1,
        "Configurations holding the tool at each point of {name: (x, y, z)}, D-optimal with the points unknown: (Q, names)");
  m.def("plan_poses", &plan, py::arg("robot"), py::arg("count") = 50, py::arg("measure") = "position",
        py::arg("criterion") = "O1", py::arg("seed") = 1, "Calibration poses maximizing an observability index, (count, dof)");
  m.def("simulate", &simulate, py::arg("robot"), py::arg("Q"), py::arg("truth"), py::arg("measure") = "position",
        py::arg("noise") = 0.0, py::arg("seed") = 1, py::arg("compliance") = 0.0,
        "Measurements (N, 3) or (N, 6) of the arm with errors `truth` (and joint compliance under gravity, "
        "rad per unit mass and length unit)");
}

}  // namespace kinegen::python
