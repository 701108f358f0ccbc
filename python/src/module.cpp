// kinegen's Python module (_kinegen; the package python/kinegen re-exports it):
// robots and their kinematics on numpy arrays, on the same generated code as
// the C++ API. Shapes follow docs/python.md; radians and the robot file's
// length unit; errors become ValueError, FileNotFoundError, OSError or
// RuntimeError with the CLI's messages.
#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <thread>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>

#include "bindings.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/registry/compiled_robot.hpp"
#include "kinegen/registry/registry.hpp"

namespace kinegen::python {

const IdentifiabilityReport& PyRobot::report(Measurement m) const {
  auto it = reports.find(m);
  if (it == reports.end()) it = reports.emplace(m, analyze_identifiability(model(), m)).first;
  return it->second;
}

Measurement measurement_of(const std::string& text) {
  if (text == "position") return Measurement::Position;
  if (text == "pose") return Measurement::Pose;
  throw std::invalid_argument("measure: expected 'position' or 'pose', got '" + text + "'");
}

namespace {

std::string shape_text(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Rows joint_rows(const Array& q, int dof, const char* what) {
  if (q.ndim() == 1 && q.shape(0) == dof) return {1, true};
  if (q.ndim() == 2 && q.shape(1) == dof) return {static_cast<std::size_t>(q.shape(0)), false};
  throw std::invalid_argument(std::string(what) + ": expected q of shape (" + std::to_string(dof) + ",) or (N, " +
                              std::to_string(dof) + "), got " + shape_text(q));
}

Array real_array(const py::handle& obj, const char* what) {
  if (py::isinstance<Array>(obj)) return py::reinterpret_borrow<Array>(obj);
  const py::array a = py::array::ensure(obj);  // in numpy's own dtype for it
  if (!a) throw std::invalid_argument(std::string(what) + ": expected an array of real numbers");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw std::invalid_argument(std::string(what) + ": expected real numbers, got " + py::str(a.dtype()).cast<std::string>() +
                                (kind == 'c' ? " (complex values are not cast)" : ""));
  }
  return Array::ensure(a);
}

Rows checked_joint_rows(const Array& q, const ChainModel& model, const char* what) {
  const Rows rows = joint_rows(q, model.dof(), what);
  const std::string problem = configuration_problem(model, q.data(), rows.count);
  if (!problem.empty()) throw std::invalid_argument(std::string(what) + ": " + problem);
  return rows;
}

std::string path_text(const py::handle& obj) {
  const py::module_ os = py::module_::import("os");
  return os.attr("fsdecode")(os.attr("fspath")(obj)).cast<std::string>();
}

Eigen::VectorXd row(const Array& a, std::size_t i, int width) {
  return Eigen::Map<const Eigen::VectorXd>(a.data() + i * width, width);
}

namespace {

// Where this module is installed: PREFIX/lib/python3/dist-packages/kinegen/_kinegen*.so gives PREFIX.
std::filesystem::path module_prefix() {
  Dl_info info{};
  if (!::dladdr(reinterpret_cast<void*>(&module_prefix), &info) || !info.dli_fname) return {};
  std::filesystem::path p = std::filesystem::absolute(info.dli_fname);
  for (int i = 0; i < 5; ++i) p = p.parent_path();
  return p;
}

std::shared_ptr<PyRobot> make_robot(const py::object& name, const std::string& base, const std::string& tip, bool compile) {
  auto r = std::make_shared<PyRobot>();  // load_robot refuses base/tip for a file that is not a URDF
  const std::string text = path_text(name);
  const std::vector<std::string> names = compiled_robot_names();
  const bool compiled_in = std::find(names.begin(), names.end(), text) != names.end();
  if (compile && !compiled_in) {
    const CompileOptions options{find_package_dir(module_prefix()), ""};
    py::gil_scoped_release release;  // tens of seconds the first time: other threads run
    r->robot = compile_robot(text, base, tip, options);
  } else {
    r->robot = load_robot(text, base, tip);
  }
  return r;
}

// fk or jacobian over one configuration or N: one result, or N in one array,
// computed by the batch path with the GIL released.
// `out`, when given, is written instead of a new array (a float64 C-contiguous
// array of the result's shape): repeated batch calls then skip the allocation.
py::array batch(const PyRobot& r, const py::object& q_object, bool jacobian, const py::object& given_object, int threads) {
  // A float64 C-contiguous array is used as it is (no conversion call: single
  // configurations are dominated by such overheads); anything else is converted.
  const char* what = jacobian ? "jacobian" : "fk";
  const Array q = real_array(q_object, what);
  const int n = r.model().dof();
  const Rows rows = checked_joint_rows(q, r.model(), what);
  const std::vector<py::ssize_t> one = jacobian ? std::vector<py::ssize_t>{6, n} : std::vector<py::ssize_t>{4, 4};
  std::vector<py::ssize_t> shape = one;
  if (!rows.single) shape.insert(shape.begin(), static_cast<py::ssize_t>(rows.count));
  py::array_t<double> out;
  if (!given_object.is_none()) {
    // Exactly float64 and C-contiguous: a cast would write into a copy and leave `out` as it was.
    const char* expected = "out: expected a writable C-contiguous float64 array of the result's shape";
    if (!py::isinstance<Array>(given_object)) throw std::invalid_argument(expected);
    out = py::reinterpret_borrow<py::array_t<double>>(given_object);
    if (!out.writeable() || std::vector<py::ssize_t>(out.shape(), out.shape() + out.ndim()) != shape) {
      throw std::invalid_argument(expected);
    }
    // Written while q is read: they must not share memory (numpy's may_share_memory, by address ranges).
    const char* o_begin = reinterpret_cast<const char*>(out.data());
    const char* q_begin = reinterpret_cast<const char*>(q.data());
    if (o_begin < q_begin + q.nbytes() && q_begin < o_begin + out.nbytes()) {
      throw std::invalid_argument("out: must not share memory with q (it is written while q is read)");
    }
  } else {
    out = py::array_t<double>(shape);
  }
  double* o = out.mutable_data();
  const double* in = q.data();
  if (threads < 0)
    throw std::invalid_argument("threads: expected 0 (all cores) or a positive count, got " + std::to_string(threads));
  // Large batches are split over threads (the generated code is pure): chunks
  // of at least 16384 configurations, one per thread.
  // (hardware_concurrency() costs microseconds: asked once, and only for a batch that can be split.)
  static const std::size_t machine_cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t cores = rows.count < 2 * 16384 ? 1 : threads > 0 ? static_cast<std::size_t>(threads) : machine_cores;
  const std::size_t parts = std::max<std::size_t>(1, std::min(cores, rows.count / 16384));
  const std::size_t per_row = jacobian ? 6 * static_cast<std::size_t>(n) : 16;
  auto run = [&](std::size_t first, std::size_t count) {
    if (jacobian) {
      r.robot->jacobian_many(in + first * n, count, o + first * per_row);
    } else {
      r.robot->fk_many(in + first * n, count, o + first * per_row);
    }
  };
  auto compute = [&] {
    std::vector<std::thread> workers;
    const std::size_t chunk = (rows.count + parts - 1) / parts;
    for (std::size_t p = 1; p < parts; ++p) {
      const std::size_t first = p * chunk;
      if (first < rows.count) workers.emplace_back(run, first, std::min(chunk, rows.count - first));
    }
    run(0, std::min(chunk, rows.count));
    for (auto& w : workers) w.join();
  };
  if (rows.count < 64) {
    compute();  // releasing the GIL would cost more than the work
  } else {
    py::gil_scoped_release release;
    compute();
  }
  return out;
}

py::array frames(const PyRobot& r, const py::object& q_object) {
  const Array q = real_array(q_object, "frames");
  checked_joint_rows(q, r.model(), "frames");
  if (q.ndim() != 1) throw std::invalid_argument("frames: expected one configuration, of shape (dof,)");
  const auto f = r.robot->frames(row(q, 0, r.model().dof()));
  py::array_t<double> out({static_cast<py::ssize_t>(f.size()), py::ssize_t{4}, py::ssize_t{4}});
  for (std::size_t k = 0; k < f.size(); ++k) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data() + 16 * k) = f[k].matrix();
  }
  return out;
}

py::array identification_matrix(const PyRobot& r, const py::object& q_object, const std::string& measure) {
  const Measurement m = measurement_of(measure);
  const int n = r.model().dof(), rows = m == Measurement::Position ? 3 : 6;
  const Array q = real_array(q_object, "identification_matrix");
  const Rows count = checked_joint_rows(q, r.model(), "identification_matrix");
  const std::vector<int>& kept = r.report(m).kept;
  const py::ssize_t k = static_cast<py::ssize_t>(kept.size());
  std::vector<py::ssize_t> shape = {rows, k};
  if (!count.single) shape.insert(shape.begin(), static_cast<py::ssize_t>(count.count));
  py::array_t<double> out(shape);
  double* o = out.mutable_data();
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < count.count; ++i) {
    const Eigen::MatrixXd J = r.robot->error_jacobian(row(q, i, n));
    for (int a = 0; a < rows; ++a)
      for (py::ssize_t c = 0; c < k; ++c) o[(i * rows + a) * k + c] = J(a, kept[c]);
  }
  return out;
}

py::dict model_summary(const PyRobot& r, const std::string& measure) {
  const IdentifiabilityReport& report = r.report(measurement_of(measure));
  py::list identifiable, eliminated;
  for (const ErrorParameter& p : report.parameters) {
    if (p.kept) {
      identifiable.append(p.name);
    } else {
      py::dict e;
      e["name"] = p.name;
      e["rule"] = p.rule;
      e["explanation"] = p.explanation;
      e["absorption"] = p.absorption;
      eliminated.append(e);
    }
  }
  py::dict d;
  d["measurement"] = measure;
  d["parameters"] = report.parameters.size();
  d["identifiable"] = identifiable;
  d["eliminated"] = eliminated;
  d["full_rank"] = report.full_rank;
  d["condition_number"] = report.condition_number;
  return d;
}

// A (dof,) vector of real numbers, or nothing for None.
std::optional<Eigen::VectorXd> joint_vector(const py::object& v, const PyRobot& r, const char* what) {
  if (v.is_none()) return std::nullopt;
  const Array a = real_array(v, what);
  if (a.ndim() != 1 || a.shape(0) != r.model().dof()) {
    throw std::invalid_argument(std::string(what) + ": expected shape (" + std::to_string(r.model().dof()) + ",)");
  }
  return row(a, 0, r.model().dof());
}

// The target of ik: a finite rigid transform within the CLI's ranges.
Eigen::Matrix4d ik_target(const py::object& target, const ChainModel& model) {
  const Array a = real_array(target, "ik: target");
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) throw std::invalid_argument("ik: target: expected shape (4, 4)");
  const Eigen::Matrix4d T = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(a.data());
  if (!T.allFinite()) throw std::invalid_argument("ik: target: every value must be finite");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0 ||
      (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12) {
    throw std::invalid_argument("ik: the target is not a homogeneous rigid transform (orthonormal R, det +1, last row 0 0 0 1)");
  }
  const std::string problem = target_problem(model, T.topRightCorner<3, 1>(), Eigen::Vector3d::Zero());
  if (!problem.empty()) throw std::invalid_argument("ik: target: " + problem);
  return T;
}

std::vector<IkSolution> ik(const PyRobot& r, const py::object& target_object, const py::object& current_object,
                           bool position_only, std::optional<double> free, bool every_turn, const py::object& weights_object) {
  const Eigen::Matrix4d T = ik_target(target_object, r.model());
  const std::optional<Eigen::VectorXd> current = joint_vector(current_object, r, "ik: current");
  const std::optional<Eigen::VectorXd> weights = joint_vector(weights_object, r, "ik: weights");
  if (current) {
    const std::string problem = configuration_problem(r.model(), current->data(), 1);
    if (!problem.empty()) throw std::invalid_argument("ik: current: " + problem);
  }
  if (every_turn && r.model().dof() == 7 && !free) {
    throw std::invalid_argument("ik: all_turns on a 7-joint arm needs free (a pose has infinitely many solutions otherwise)");
  }
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.matrix() = T;
  IkOptions options;
  options.current = current;
  if (weights) options.weights = *weights;
  options.position_only = position_only;
  options.free_value = free;
  if (std::string why; !options.validate(r.model(), &why)) throw std::invalid_argument("ik: " + why);  // current, weights, free
  if (free) {
    const std::string problem = limits::range_problem(*free, limits::kMaxAngle, "rad");
    if (!problem.empty()) throw std::invalid_argument("ik: free " + problem);
  }
  if (!r.ik_solver) r.ik_solver = std::make_shared<const IkSolver>(*r.robot);
  IkResult result;
  {
    py::gil_scoped_release release;
    result = r.ik_solver->solve(target, options);
  }
  if (result.family_dimension > 0 && PyErr_WarnEx(PyExc_RuntimeWarning, result.note.c_str(), 1) != 0) {
    throw py::error_already_set();  // warnings turned into errors
  }
  py::gil_scoped_release release;
  if (every_turn && result.reachable) {
    if (result.method != IkSolveMethod::Analytic) {
      throw std::invalid_argument(
          "ik: all_turns needs the complete solution set of a closed form; this target was "
          "solved by the numeric search");
    }
    result = all_turns(*r.robot, target, result, position_only);
  }
  // The preferred solution (limits, the robot file's preferences, nearest) first.
  const int chosen = result.reachable ? choose_solution(r.model(), result, current, options.weights) : -1;
  if (chosen > 0) std::rotate(result.solutions.begin(), result.solutions.begin() + chosen, result.solutions.begin() + chosen + 1);
  return result.solutions;
}

void bind_robot(py::module_& m) {
  py::class_<IkSolution>(m, "IkSolution", "One inverse-kinematics solution")
      .def_property_readonly("q", [](const IkSolution& s) { return Eigen::VectorXd(s.q); })
      .def_readonly("position_residual", &IkSolution::position_residual)
      .def_readonly("rotation_residual", &IkSolution::rotation_residual)
      .def_property_readonly("residual", [](const IkSolution& s) { return s.position_residual; })
      .def_readonly("within_limits", &IkSolution::within_limits)
      .def_readonly("wrist_singular", &IkSolution::wrist_singular)
      .def_readonly("shoulder_singular", &IkSolution::shoulder_singular)
      .def("__repr__", [](const IkSolution& s) {
        return "IkSolution(q=" + py::repr(py::cast(Eigen::VectorXd(s.q))).cast<std::string>() +
               ", residual=" + std::to_string(s.position_residual) + (s.within_limits ? "" : ", outside limits") + ")";
      });
  py::class_<PyRobot, std::shared_ptr<PyRobot>>(m, "Robot", "A robot: compiled-in name, robot file or URDF chain")
      .def(py::init(&make_robot), py::arg("name_or_file"), py::arg("base") = "", py::arg("tip") = "", py::arg("compile") = false,
           "A compiled-in robot by name, or a robot file (URDF: along base and tip). compile=True builds a file's "
           "generated code with the system compiler (cmake, a C++ compiler and libkinegen-dev), cached by content, "
           "for generated speed instead of the numeric backend")
      .def_property_readonly("name", [](const PyRobot& r) { return r.model().name; })
      .def_property_readonly("dof", [](const PyRobot& r) { return r.model().dof(); })
      .def_property_readonly("length_unit", [](const PyRobot& r) { return std::string(to_string(r.model().length_unit)); })
      .def_property_readonly("lower_limits", [](const PyRobot& r) { return r.model().lower_limits(); })
      .def_property_readonly("upper_limits", [](const PyRobot& r) { return r.model().upper_limits(); })
      .def_property_readonly("reach", [](const PyRobot& r) { return r.model().reach(); })
      .def_property_readonly("backend", [](const PyRobot& r) { return std::string(r.robot->backend()); })
      .def_property_readonly(
          "has_joint_terms", [](const PyRobot& r) { return !r.model().joint_terms.empty(); },
          "Whether non-geometric joint terms (a calibrated file's) apply to every evaluation")
      .def(
          "fk",
          [](const PyRobot& r, const py::object& q, const py::object& out, int threads) {
            return batch(r, q, false, out, threads);
          },
          py::arg("q"), py::arg("out") = py::none(), py::arg("threads") = 0,
          "Tool pose (4, 4), or (N, 4, 4) for q of shape (N, dof); `out` to write into an existing array; "
          "batches of 32768 or more run on `threads` threads (0: all cores)")
      .def(
          "jacobian",
          [](const PyRobot& r, const py::object& q, const py::object& out, int threads) { return batch(r, q, true, out, threads); },
          py::arg("q"), py::arg("out") = py::none(), py::arg("threads") = 0,
          "Geometric Jacobian (6, dof): linear rows, then angular; (N, 6, dof) for q of shape (N, dof); threads as for fk")
      .def("frames", &frames, py::arg("q"), "Base frame and every link frame, (dof + 1, 4, 4)")
      .def("identification_matrix", &identification_matrix, py::arg("q"), py::arg("measure") = "position",
           "Identifiable columns of the error Jacobian: (3, k) or (6, k) for 'pose'; (N, ., k) for q of shape (N, dof)")
      .def("model", &model_summary, py::arg("measure") = "position",
           "Identifiable and eliminated error parameters, with the rule and reason of each elimination")
      .def("ik", &ik, py::arg("target"), py::arg("current") = py::none(), py::arg("position_only") = false,
           py::arg("free") = std::nullopt, py::arg("all_turns") = false, py::arg("weights") = py::none(),
           "Every solution of fk(q) = target (4 x 4), the preferred one first; [] when unreachable. Closed form where "
           "the structure allows (spherical wrist, three parallel axes, general 6R); 7-joint arms: `free` holds the "
           "free joint at that angle and solves the other six in closed form. With `current`, each solution is at its "
           "2 pi turn nearest it; `all_turns` lists every 2 pi copy within the joint limits; `weights` (dof,) weigh "
           "the distance to `current` that chooses")
      .def("__repr__", [](const PyRobot& r) {
        return "kinegen.Robot('" + r.model().name + "', dof=" + std::to_string(r.model().dof()) + ", backend='" +
               r.robot->backend() + "')";
      });
}

void bind_errors() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UnknownRobot& e) {  // messages as text: a user's bytes that are not UTF-8 as \xHH (printable_text)
      PyErr_SetString(PyExc_FileNotFoundError, printable_text(e.what()).c_str());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, printable_text(e.what()).c_str());
    } catch (const CompileError& e) {
      PyErr_SetString(PyExc_RuntimeError, printable_text(e.what()).c_str());
    } catch (const FileError& e) {
      PyErr_SetString(PyExc_ValueError, printable_text(e.what()).c_str());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, printable_text(e.what()).c_str());
    }
  });
}

}  // namespace

}  // namespace kinegen::python

PYBIND11_MODULE(_kinegen, m) {
  using namespace kinegen::python;
  m.doc() = "kinegen: generated, verified kinematics and calibration for serial arms";
  bind_errors();
  m.def("robots", &kinegen::compiled_robot_names, "Names of the compiled-in robots");
  bind_robot(m);
  bind_calibration(m);
  bind_measurements(m);
  bind_loop(m);
  bind_tool_points(m);
  bind_validation(m);
  bind_cross_validation(m);
  bind_tree(m);
}
