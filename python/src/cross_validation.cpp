// Cross-validation by session from Python (docs/calibration.md: Cross-validation
// by session): each session (a series of measurements, or a placement of fixed
// points) held out in turn, every level fitted on the others, with the options
// of calibrate --cross-validate sessions, checked by the same library functions;
// the answer is its JSON section as a dict, with the warnings.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/io/measurement_series.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/cross_validation.hpp"

namespace kinegen::python {

namespace {

// cross_validation_json (calibrate --json's "cross_validation") and the warnings
// (which the CLI prints on stderr and puts in its top-level "warnings").
py::object answer(const SessionCrossValidation& cv, const ChainModel& model) {
  nlohmann::ordered_json j = report::cross_validation_json(cv, to_string(model.length_unit));
  j["warnings"] = cv.warnings;
  return python_json(j);
}

SessionFrame frame_named(const std::string& frame) {
  if (frame == "world") return SessionFrame::World;
  if (frame == "sensor") return SessionFrame::Sensor;
  throw std::invalid_argument("frame: expected 'world' or 'sensor', got '" + frame.substr(0, 40) + "'");
}

py::object sessions(const PyRobot& r, const py::list& series, const py::object& names_object, const std::string& frame,
                    const std::string& method, const std::string& loss, const std::string& terms, const std::string& pose_weights,
                    const py::object& parameters, const std::vector<std::string>& fix) {
  const SessionFrame where = frame_named(frame);
  CalibrationOptions options;
  choose_parameters(options, parameters, fix);
  options.terms = term_set_named(terms);
  options.pose_weights = pose_weights_named(pose_weights);
  choose_method(options, method, loss);
  const bool several = !series.empty() && is_point_series(series[0]);
  std::vector<std::array<std::string, 3>> columns;
  const std::vector<std::vector<Measurements>> points =
      several ? point_series(r, series, columns) : std::vector<std::vector<Measurements>>{};
  std::vector<Measurements> m;  // one point per pose; with several, every series' rows of all its points (the checks)
  std::vector<std::string> names;
  for (std::size_t s = 0; s < series.size(); ++s) {
    m.push_back(several ? joined_series(points[s]) : series_measurements(r, series[s]));
    names.push_back("series[" + std::to_string(s) + "]");
  }
  if (!names_object.is_none()) {
    names = names_object.cast<std::vector<std::string>>();
    if (names.size() != m.size()) {
      throw std::invalid_argument("names: expected one name per series (" + std::to_string(m.size()) + "), got " +
                                  std::to_string(names.size()));
    }
  }
  if (const std::string problem = repeated_series_problem(m, names); !problem.empty()) throw std::invalid_argument(problem);
  const CalibrationKind kind = where == SessionFrame::Sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument;
  if (!m.empty()) report::check_parameters(r.model(), kind, several ? Measurement::Pose : m.front().kind, options);
  SessionCrossValidation cv;
  {
    py::gil_scoped_release release;
    cv = several ? cross_validate_point_sessions(*r.robot, points, names, options, where)
                 : cross_validate_sessions(*r.robot, m, names, options, where);
  }
  for (const auto& c : columns) cv.points.push_back(c[0] + "," + c[1] + "," + c[2]);
  return answer(cv, r.model());
}

py::object placements(const PyRobot& r, const py::object& Q, const std::vector<std::string>& points,
                      const std::vector<std::tuple<std::string, std::string, double>>& distances, const std::string& terms,
                      const std::string& prior, const py::object& parameters, const std::vector<std::string>& fix) {
  const PointInputs in = point_inputs(r, Q, points, distances, {terms, prior, parameters, fix});
  check_distances(in.contacts, in.distances);
  report::check_parameters(r.model(), CalibrationKind::FixedPoints, Measurement::Position, in.options);
  SessionCrossValidation cv;
  {
    py::gil_scoped_release release;
    cv = cross_validate_placements(*r.robot, in.contacts, in.distances, in.options);
  }
  return answer(cv, r.model());
}

}  // namespace

void bind_cross_validation(py::module_& m) {
  m.def("cross_validate_sessions", &sessions, py::arg("robot"), py::arg("series"), py::kw_only(), py::arg("names") = py::none(),
        py::arg("frame") = "world", py::arg("method") = "lm", py::arg("loss") = "none", py::arg("terms") = "none",
        py::arg("pose_weights") = "reach", py::arg("parameters") = "geometric", py::arg("fix") = std::vector<std::string>{},
        "Hold each series out in turn (calibrate --cross-validate sessions): series, a list of (Q, P) pairs or "
        "read_measurements dicts (of several points per pose too: then each point scored, 'points' names them), one per session, "
        "in the world frame or (frame='sensor') each in its own sensor frame; "
        "every level (registration, joint-offsets, geometric; 'as-given' when parameters, fix or terms ask for more) "
        "fitted on the others and scored on it. The options as in calibrate. Returns the JSON section "
        "'cross_validation' of kinegen calibrate --json as a dict: {by, what, unit, sessions [{name, rows, nominal}], "
        "levels [{level, description, held_out, mean_rms, holds}], recommended, rule} and 'warnings'");
  m.def("cross_validate_placements", &placements, py::arg("robot"), py::arg("Q"), py::arg("points"),
        py::arg("distances") = std::vector<std::tuple<std::string, std::string, double>>{}, py::kw_only(),
        py::arg("terms") = "none", py::arg("prior") = "relevance", py::arg("parameters") = "geometric",
        py::arg("fix") = std::vector<std::string>{},
        "Contacts at fixed points (as calibrate_points), each placement (the points a known distance joins) held out in "
        "turn, scored by the spread of its rows about each point's mean and its distances' error: the same dict as "
        "cross_validate_sessions");
}

}  // namespace kinegen::python
