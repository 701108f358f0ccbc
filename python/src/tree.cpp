// A tree's several chains from Python (docs/trees.md): calibrate_tree and
// validate_tree, markers on several links seen by one instrument (points= and
// format=) or the tools of several branches at fixed points (contacts=), with
// the CLI's options; each returns what `kinegen calibrate|validate ROBOT.urdf
// --tree-points|--tree-contacts ... --json` prints, as a dict. The CLI's
// workflow (report/tree_result.hpp) with its checks; messages name the Python
// arguments.
#include <pybind11/stl.h>

#include <map>
#include <stdexcept>

#include "bindings.hpp"
#include "kinegen/report/tree_result.hpp"

namespace kinegen::python {

namespace {

// The workflow's message with the CLI's option names as this module's arguments.
std::string python_words(std::string text) {
  const std::pair<const char*, const char*> words[] = {{"--tree-points", "points"},
                                                       {"--tree-contacts", "contacts"},
                                                       {"--format", "format"},
                                                       {"--frame sensor", "frame='sensor'"},
                                                       {"--out", "out"},
                                                       {"--joint", "joints"},
                                                       {"--report", "report"},
                                                       {"--base", "base"}};
  for (const auto& [cli, py] : words) {
    for (std::size_t at = text.find(cli); at != std::string::npos; at = text.find(cli, at + std::string(py).size()))
      text.replace(at, std::string(cli).size(), py);
  }
  return text;
}

struct TreeArguments {
  py::object points, format, contacts;
  std::string base, frame;
  std::map<std::string, double> joints;
  std::string prior = "relevance";
};

report::TreeInputs tree_inputs(const py::object& robot, const TreeArguments& a) {
  if (a.frame != "world" && a.frame != "sensor")
    throw std::invalid_argument("frame: expected 'world' or 'sensor', got '" + a.frame + "'");
  report::TreeInputs in;
  in.robot = path_text(robot);
  in.base = a.base;
  in.points = a.points.is_none() ? "" : path_text(a.points);
  in.format = a.format.is_none() ? "" : path_text(a.format);
  in.contacts = a.contacts.is_none() ? "" : path_text(a.contacts);
  in.sensor = a.frame == "sensor";
  in.held = a.joints;
  in.prior = prior_named(a.prior);
  return in;
}

// Runs a workflow with the GIL released; its refusals (std::invalid_argument) in this module's words.
template <class Work>
report::TreeOutput run(Work&& work) {
  try {
    py::gil_scoped_release release;
    return work();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(python_words(e.what()));
  }
}

py::object calibrate_tree(const py::object& robot, const TreeArguments& a, const py::object& out, const py::object& report_object) {
  const report::TreeInputs in = tree_inputs(robot, a);
  const std::string out_path = out.is_none() ? "" : path_text(out),
                    report_dir = report_object.is_none() ? "" : path_text(report_object);
  return python_json(run([&] { return report::calibrate_tree(in, out_path, report_dir); }).json);
}

py::object validate_tree(const py::object& robot, const py::object& calibration, const TreeArguments& a) {
  const report::TreeInputs in = tree_inputs(robot, a);
  const std::string path = path_text(calibration);
  return python_json(run([&] { return report::validate_tree(in, path); }).json);
}

}  // namespace

void bind_tree(py::module_& m) {
  const char* inputs =
      "points: a CSV of URDF joint names and the points' columns, with format: the format file naming each point's link "
      "and columns (markers on several links seen by one instrument); or contacts: a CSV of URDF joint names, point and "
      "tool (the tools of several branches at fixed points). base: the chains' first link (default the tree's root); "
      "frame: 'world' (the points in the base link's frame) or 'sensor' (in the instrument's own, identified); joints: "
      "{name: value} for a joint of a way the file has no column for";
  m.def(
      "calibrate_tree",
      [](const py::object& robot, const py::object& points, const py::object& format, const py::object& contacts,
         const std::string& base, const std::string& frame, const std::map<std::string, double>& joints, const std::string& prior,
         const py::object& out, const py::object& report) {
        return calibrate_tree(robot, {points, format, contacts, base, frame, joints, prior}, out, report);
      },
      py::arg("robot"), py::arg("points") = py::none(), py::kw_only(), py::arg("format") = py::none(),
      py::arg("contacts") = py::none(), py::arg("base") = "", py::arg("frame") = "world",
      py::arg("joints") = std::map<std::string, double>{}, py::arg("prior") = "relevance", py::arg("out") = py::none(),
      py::arg("report") = py::none(),
      (std::string("Calibrate several chains of a URDF tree together, as kinegen calibrate ROBOT --tree-points FILE --format "
                   "FMT | --tree-contacts FILE --json (a dict in the one calibration schema): ") +
       inputs +
       "; prior: relevance or none; out: the calibrated URDF of the whole tree; report: a directory for report.html and "
       "report.json")
          .c_str());
  m.def(
      "validate_tree",
      [](const py::object& robot, const py::object& calibration, const py::object& points, const py::object& format,
         const py::object& contacts, const std::string& base, const std::string& frame,
         const std::map<std::string, double>& joints) {
        return validate_tree(robot, calibration, {points, format, contacts, base, frame, joints});
      },
      py::arg("robot"), py::arg("calibration"), py::arg("points") = py::none(), py::kw_only(), py::arg("format") = py::none(),
      py::arg("contacts") = py::none(), py::arg("base") = "", py::arg("frame") = "world",
      py::arg("joints") = std::map<std::string, double>{},
      (std::string("Held-out rows against a calibrated tree's URDF, as kinegen validate ROBOT --calibration CAL --tree-points "
                   "FILE --format FMT | --tree-contacts FILE --json (each point's position RMS, or each fixed point's "
                   "spread, nominal and calibrated): ") +
       inputs)
          .c_str());
}

}  // namespace kinegen::python
