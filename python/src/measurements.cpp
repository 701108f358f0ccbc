// Measurements between numpy and C++: arrays of configurations, measured
// positions or poses and optional per-row sigmas; read_measurements reads a
// measurement CSV or a tracker's own export (a format file) as the CLI does.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "kinegen/io/tracker_file.hpp"

namespace kinegen::python {

namespace {

// An optional (N, 3) array of standard deviations (checked with the rows, measurements_problem).
std::vector<Eigen::Vector3d> sigmas(const py::handle& obj, std::size_t rows, const char* name) {
  if (obj.is_none()) return {};
  const Array a = real_array(obj, name);
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != rows || a.shape(1) != 3) {
    throw std::invalid_argument(std::string(name) + ": expected shape (" + std::to_string(rows) + ", 3)");
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = 0; k < rows; ++k) out.push_back(row(a, k, 3));
  return out;
}

Eigen::MatrixXd rows_of(const std::vector<Eigen::Vector3d>& v) {
  Eigen::MatrixXd out(v.size(), 3);
  for (std::size_t k = 0; k < v.size(); ++k) out.row(k) = v[k].transpose();
  return out;
}

// Measurements as numpy arrays: Q, P and the sigmas they give.
py::dict arrays(const PyRobot& r, const Measurements& m) {
  const int n = r.model().dof(), width = m.kind == Measurement::Pose ? 6 : 3;
  Eigen::MatrixXd Q(m.size(), n), P(m.size(), width);
  for (std::size_t k = 0; k < m.size(); ++k) {
    Q.row(k) = m.q[k].transpose();
    P.row(k).head<3>() = m.position[k].transpose();
    if (width == 6) P.row(k).tail<3>() = m.rotation[k].transpose();
  }
  py::dict d;
  d["Q"] = Q;
  d["P"] = P;
  if (!m.position_sigma.empty()) d["position_sigma"] = rows_of(m.position_sigma);
  if (!m.rotation_sigma.empty()) d["rotation_sigma"] = rows_of(m.rotation_sigma);
  return d;
}

// The file's measurements (arrays), and the notes; a format of several points per pose: one dict per point under 'points'.
py::dict read(const PyRobot& r, const py::object& path_object, const py::object& format_object) {
  std::vector<std::string> notes;
  const std::string path = path_text(path_object);
  py::dict d;
  if (format_object.is_none()) {
    d = arrays(r, read_measurements(path, r.model(), &notes));
  } else if (const TrackerFormat format = read_tracker_format(path_text(format_object), r.model()); format.positions.empty()) {
    d = arrays(r, read_tracker_measurements(path, r.model(), format, &notes));
  } else {
    py::list points;
    const std::vector<Measurements> rows = read_tracker_points(path, r.model(), format, &notes);
    for (std::size_t p = 0; p < rows.size(); ++p) {
      py::dict point = arrays(r, rows[p]);
      point["columns"] = std::vector<std::string>(format.positions[p].begin(), format.positions[p].end());
      points.append(point);
    }
    d["points"] = points;
  }
  d["notes"] = notes;
  return d;
}

}  // namespace

Measurements measurements(const PyRobot& r, const py::handle& Q_object, const py::handle& P_object,
                          const py::handle& position_sigma, const py::handle& rotation_sigma) {
  const int n = r.model().dof();
  const Array Q = real_array(Q_object, "measurements: Q"), P = real_array(P_object, "measurements: P");
  const Rows rows = joint_rows(Q, n, "measurements");
  if (rows.single) throw std::invalid_argument("measurements: expected Q of shape (N, " + std::to_string(n) + ")");
  if (P.ndim() != 2 || static_cast<std::size_t>(P.shape(0)) != rows.count || (P.shape(1) != 3 && P.shape(1) != 6)) {
    throw std::invalid_argument("measurements: expected P of shape (" + std::to_string(rows.count) + ", 3) positions or (" +
                                std::to_string(rows.count) + ", 6) positions and rotation vectors");
  }
  Measurements m;
  m.kind = P.shape(1) == 6 ? Measurement::Pose : Measurement::Position;
  for (std::size_t k = 0; k < rows.count; ++k) {
    const Eigen::VectorXd p = row(P, k, static_cast<int>(P.shape(1)));
    m.q.push_back(row(Q, k, n));
    m.position.push_back(p.head<3>());
    if (m.kind == Measurement::Pose) m.rotation.push_back(p.tail<3>());
  }
  if (!rotation_sigma.is_none() && position_sigma.is_none())
    throw std::invalid_argument("rotation_sigma: only with position_sigma");
  if (!rotation_sigma.is_none() && m.kind != Measurement::Pose) {
    throw std::invalid_argument("rotation_sigma: only with poses (P of width 6)");
  }
  m.position_sigma = sigmas(position_sigma, rows.count, "position_sigma");
  m.rotation_sigma = sigmas(rotation_sigma, rows.count, "rotation_sigma");
  const std::string problem = measurements_problem(r.model(), m);
  if (!problem.empty()) throw std::invalid_argument("measurements: " + problem);
  m.sigma_reference = median_position_sigma(m);
  return m;
}

Measurements series_measurements(const PyRobot& r, const py::handle& item) {
  if (py::isinstance<py::dict>(item)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(item);
    if (!d.contains("Q") || !d.contains("P")) throw std::invalid_argument("series: a measurement dict needs 'Q' and 'P'");
    auto optional = [&](const char* key) { return d.contains(key) ? py::object(d[key]) : py::object(py::none()); };
    return measurements(r, d["Q"], d["P"], optional("position_sigma"), optional("rotation_sigma"));
  }
  const py::tuple pair = py::reinterpret_borrow<py::object>(item).cast<py::tuple>();
  if (pair.size() != 2) throw std::invalid_argument("series: expected (Q, P) pairs or measurement dicts");
  return measurements(r, pair[0], pair[1], py::none(), py::none());
}

void bind_measurements(py::module_& m) {
  m.def("read_measurements", &read, py::arg("robot"), py::arg("path"), py::arg("format") = py::none(),
        "A measurement CSV (docs/calibration.md), or a tracker's own export through a format file: "
        "{'Q': (N, dof), 'P': (N, 3) or (N, 6), 'position_sigma', 'rotation_sigma': (N, 3) when the file gives them, "
        "'notes': the columns ignored}; in the robot's length unit and rad. A format of several points per pose "
        "(positions): {'points': [{'Q', 'P', 'columns'} per point, the rows that see it], 'notes'}");
}

}  // namespace kinegen::python
