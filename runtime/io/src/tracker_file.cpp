#include "kinegen/io/tracker_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "csv_reader.hpp"

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/internal/yaml_reader.hpp"

namespace kinegen {

namespace {

using Reader = YamlReader<MeasurementFileError>;

// R from Euler angles: upper-case sequences are intrinsic (R = R1 R2 R3),
// lower-case extrinsic (R = R3 R2 R1), as scipy.spatial.transform.
Eigen::Matrix3d euler(const std::string& sequence, const Eigen::Vector3d& angles) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(sequence[i])));
    const Eigen::Vector3d unit = axis == 'x'   ? Eigen::Vector3d::UnitX()
                                 : axis == 'y' ? Eigen::Vector3d::UnitY()
                                               : Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d Ri = Eigen::AngleAxisd(angles[i], unit).toRotationMatrix();
    R = std::isupper(static_cast<unsigned char>(sequence[0])) ? Eigen::Matrix3d(R * Ri) : Eigen::Matrix3d(Ri * R);
  }
  return R;
}

std::vector<std::string> names(const Reader& r, const YAML::Node& node, const std::string& key, std::size_t count) {
  if (!node.IsSequence() || node.size() != count)
    r.fail(node, key, "expected a list of " + std::to_string(count) + " column names");
  std::vector<std::string> list;
  for (std::size_t i = 0; i < count; ++i) list.push_back(r.text(node[i], key + "[" + std::to_string(i) + "]"));
  return list;
}

std::array<std::string, 3> three_names(const Reader& r, const YAML::Node& node, const std::string& key) {
  const auto list = names(r, node, key, 3);
  return {list[0], list[1], list[2]};
}

// One column for all three coordinates, or three.
std::vector<std::string> sigma_names(const Reader& r, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) return {r.text(node, key)};
  return names(r, node, key, 3);
}

void read_orientation(const Reader& r, const YAML::Node& o, TrackerFormat& f) {
  r.expect_map(o, "orientation", {"type", "columns", "sequence", "unit"});
  f.orientation =
      r.choice<std::string>(r.required(o, "orientation", "type"), "orientation.type",
                            {{"rotation_vector", "rotation_vector"}, {"quaternion", "quaternion"}, {"euler", "euler"}});
  f.orientation_columns =
      names(r, r.required(o, "orientation", "columns"), "orientation.columns", f.orientation == "quaternion" ? 4 : 3);
  if (o["sequence"]) {
    if (f.orientation != "euler") r.fail(o["sequence"], "orientation.sequence", "only Euler angles have a sequence");
    f.euler_sequence = r.text(o["sequence"], "orientation.sequence");
  }
  const std::string& s = f.euler_sequence;
  const bool upper = s.size() == 3 && std::isupper(static_cast<unsigned char>(s[0]));
  bool valid = s.size() == 3;
  for (char c : s) valid = valid && std::string(upper ? "XYZ" : "xyz").find(c) != std::string::npos;
  if (!valid) r.fail(o["sequence"], "orientation.sequence", "expected three axes, all XYZ (intrinsic) or all xyz (extrinsic)");
  if (o["unit"]) f.angle_scale = r.choice<double>(o["unit"], "orientation.unit", {{"rad", 1.0}, {"deg", M_PI / 180}});
}

// `positions`: a list of points, each three column names; alone (no
// `position`, orientation or sigma columns).
void read_positions(const Reader& r, const YAML::Node& root, TrackerFormat& f) {
  const YAML::Node p = root["positions"];
  if (root["position"]) r.fail(root["position"], "position", "give `position` (one point) or `positions` (several), not both");
  if (!p.IsSequence() || p.size() == 0) r.fail(p, "positions", "expected a list of points, each a list of 3 column names");
  for (std::size_t i = 0; i < p.size(); ++i) f.positions.push_back(three_names(r, p[i], "positions[" + std::to_string(i) + "]"));
  for (const char* key : {"orientation", "sigma"}) {
    if (root[key])
      r.fail(root[key], key, "several points per pose (positions) are positions only: no orientation or sigma columns yet");
  }
}

char single_character(const Reader& r, const YAML::Node& node, const std::string& key) {
  const std::string text = r.text(node, key);
  if (text.size() != 1) r.fail(node, key, "expected one character, got '" + text + "'");
  return text[0];
}

}  // namespace

TrackerFormat read_tracker_format(const std::string& path, const ChainModel& model) {
  const Reader r(path);
  const YAML::Node root = r.load(read_input_file<MeasurementFileError>(path, 1u << 20, "tracker format file"));
  r.expect_map(root, "",
               {"delimiter", "decimal", "joints", "joint_unit", "position", "positions", "position_unit", "orientation", "sigma"});
  TrackerFormat f;
  if (root["delimiter"]) f.delimiter = single_character(r, root["delimiter"], "delimiter");
  if (root["decimal"]) f.decimal = single_character(r, root["decimal"], "decimal");
  if (f.decimal != '.' && f.decimal != ',') r.fail(root["decimal"], "decimal", "must be '.' or ','");
  if (f.decimal == f.delimiter) r.fail(root["decimal"], "decimal", "cannot be the delimiter");
  if (const YAML::Node j = root["joints"]) f.joints = names(r, j, "joints", model.dof());
  if (root["joint_unit"]) f.joint_scale = r.choice<double>(root["joint_unit"], "joint_unit", {{"rad", 1.0}, {"deg", M_PI / 180}});
  if (root["positions"]) read_positions(r, root, f);
  if (root["position"]) f.position = three_names(r, root["position"], "position");
  if (const YAML::Node u = root["position_unit"]) {
    const double file_in_metres = r.choice<double>(u, "position_unit", {{"mm", 1e-3}, {"m", 1.0}});
    f.position_scale = file_in_metres / metres_per_unit(model.length_unit);
  }
  if (const YAML::Node o = root["orientation"]) read_orientation(r, o, f);
  if (const YAML::Node sigma = root["sigma"]) {
    r.expect_map(sigma, "sigma", {"position", "orientation"});
    if (sigma["position"]) f.position_sigma = sigma_names(r, sigma["position"], "sigma.position");
    if (sigma["orientation"]) {
      if (f.orientation.empty()) r.fail(sigma["orientation"], "sigma.orientation", "the format has no orientation");
      f.orientation_sigma = sigma_names(r, sigma["orientation"], "sigma.orientation");
    }
  }
  return f;
}

namespace {

// The columns of `wanted` in the header, in that order.
std::vector<int> column_indices(const csv::Reader& in, const std::vector<std::string>& wanted) {
  std::vector<int> index;
  for (const std::string& name : wanted) {
    const auto it = std::find(in.header().begin(), in.header().end(), name);
    if (it == in.header().end()) {
      std::string list;
      for (const auto& h : in.header()) list += (list.empty() ? "" : ", ") + h;
      throw MeasurementFileError(in.path(), 1, 1, name, "not a column of the header (it has: " + list + ")");
    }
    index.push_back(static_cast<int>(it - in.header().begin()));
  }
  return index;
}

void note_ignored(const csv::Reader& in, const std::vector<std::string>& wanted, std::vector<std::string>* notes) {
  if (!notes) return;
  std::string ignored;
  for (const auto& h : in.header()) {
    if (std::find(wanted.begin(), wanted.end(), h) == wanted.end()) ignored += (ignored.empty() ? "" : ", ") + h;
  }
  if (!ignored.empty()) notes->push_back(in.path() + ": columns ignored: " + ignored);
}

// The row's rotation (rotation vector, rad) from the orientation columns starting at `at`.
Eigen::Vector3d rotation(const csv::Reader& in, const TrackerFormat& f, const std::vector<int>& index, std::size_t at) {
  if (f.orientation == "quaternion") {
    Eigen::Vector4d wxyz;
    for (int c = 0; c < 4; ++c) wxyz[c] = in.number(index[at + c], 1e3, "");
    if (std::abs(wxyz.norm() - 1) > 1e-3)
      in.fail(index[at], "the quaternion's norm is " + std::to_string(wxyz.norm()) + ", not 1");
    const Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    return so3::log(q.normalized().toRotationMatrix());
  }
  const double max = limits::kMaxAngle / f.angle_scale;
  const Eigen::Vector3d a(in.number(index[at], max, ""), in.number(index[at + 1], max, ""), in.number(index[at + 2], max, ""));
  return f.orientation == "euler" ? so3::log(euler(f.euler_sequence, a * f.angle_scale)) : Eigen::Vector3d(a * f.angle_scale);
}

// Three standard deviations from one or three columns starting at `at`, scaled; each positive.
Eigen::Vector3d sigma(const csv::Reader& in, const std::vector<int>& index, std::size_t at, std::size_t count, double scale) {
  Eigen::Vector3d s;
  for (int c = 0; c < 3; ++c) {
    const int column = index[at + (count == 1 ? 0 : c)];
    s[c] = in.number(column, 1e6, "") * scale;
    if (!(s[c] > 0)) in.fail(column, "a standard deviation must be positive");
  }
  return s;
}

}  // namespace

Measurements read_tracker_measurements(const std::string& path, const ChainModel& model, const TrackerFormat& f,
                                       std::vector<std::string>* notes) {
  csv::Reader in(path, {f.delimiter, f.decimal}, limits::kMaxMeasurementRows);
  if (!f.positions.empty()) in.fail_header("the format gives several points per pose (positions): read them as points");
  std::vector<std::string> wanted = f.joints.empty() ? joint_columns(model) : f.joints;
  wanted.insert(wanted.end(), f.position.begin(), f.position.end());
  wanted.insert(wanted.end(), f.orientation_columns.begin(), f.orientation_columns.end());
  wanted.insert(wanted.end(), f.position_sigma.begin(), f.position_sigma.end());
  wanted.insert(wanted.end(), f.orientation_sigma.begin(), f.orientation_sigma.end());
  const std::vector<int> index = column_indices(in, wanted);
  note_ignored(in, wanted, notes);
  Measurements m;
  m.kind = f.orientation.empty() ? Measurement::Position : Measurement::Pose;
  const std::size_t n = model.dof(), orientation_at = n + 3, position_sigma_at = orientation_at + f.orientation_columns.size();
  const std::size_t orientation_sigma_at = position_sigma_at + f.position_sigma.size();
  const double max_position = length_value_max(model) / f.position_scale;
  while (in.next()) {
    m.q.push_back(in.joints(std::vector<int>(index.begin(), index.begin() + n), model, f.joint_scale));
    m.position.emplace_back(Eigen::Vector3d(in.number(index[n], max_position, ""), in.number(index[n + 1], max_position, ""),
                                            in.number(index[n + 2], max_position, "")) *
                            f.position_scale);
    csv::check_plausible_position(in, index[n], m.position.back(), m.position.front(), model);
    if (m.kind == Measurement::Pose) m.rotation.push_back(rotation(in, f, index, orientation_at));
    if (!f.position_sigma.empty()) {
      m.position_sigma.push_back(sigma(in, index, position_sigma_at, f.position_sigma.size(), f.position_scale));
    }
    if (!f.orientation_sigma.empty()) {
      m.rotation_sigma.push_back(sigma(in, index, orientation_sigma_at, f.orientation_sigma.size(), f.angle_scale));
    }
  }
  m.sigma_reference = median_position_sigma(m);
  return m;
}

namespace {

// Point p's position in the current row starting at `at` (three cells), or nothing when all three are empty.
std::optional<Eigen::Vector3d> point_cells(const csv::Reader& in, const std::vector<int>& index, std::size_t at, double max,
                                           double scale) {
  int empty = 0;
  for (int c = 0; c < 3; ++c) empty += in.empty(index[at + c]);
  if (empty == 3) return std::nullopt;
  for (int c = 0; c < 3 && empty > 0; ++c) {
    if (in.empty(index[at + c]))
      in.fail(index[at + c], "empty, and the point's other cells are not: a hidden point leaves all three empty");
  }
  return Eigen::Vector3d(in.number(index[at], max, ""), in.number(index[at + 1], max, ""), in.number(index[at + 2], max, "")) *
         scale;
}

}  // namespace

std::vector<Measurements> read_tracker_points(const std::string& path, const ChainModel& model, const TrackerFormat& f,
                                              std::vector<std::string>* notes) {
  csv::Reader in(path, {f.delimiter, f.decimal}, limits::kMaxMeasurementRows);
  if (f.positions.empty()) in.fail_header("the format gives one point per pose (position), not several (positions)");
  std::vector<std::string> wanted = f.joints.empty() ? joint_columns(model) : f.joints;
  for (const auto& p : f.positions) wanted.insert(wanted.end(), p.begin(), p.end());
  const std::vector<int> index = column_indices(in, wanted);
  note_ignored(in, wanted, notes);
  const std::size_t n = model.dof(), points = f.positions.size();
  std::vector<Measurements> out(points);
  const double max_position = length_value_max(model) / f.position_scale;
  std::size_t unseen = 0;
  while (in.next()) {
    const Eigen::VectorXd q = in.joints(std::vector<int>(index.begin(), index.begin() + n), model, f.joint_scale);
    bool seen = false;
    for (std::size_t p = 0; p < points; ++p) {
      const auto x = point_cells(in, index, n + 3 * p, max_position, f.position_scale);
      if (!x) continue;
      Measurements& m = out[p];
      m.q.push_back(q);
      m.position.push_back(*x);
      csv::check_plausible_position(in, index[n + 3 * p], *x, m.position.front(), model);
      seen = true;
    }
    unseen += !seen;
  }
  for (std::size_t p = 0; p < points; ++p) {
    if (out[p].size() > 0) continue;
    in.fail_header_cell(index[n + 3 * p],
                        "point " + std::to_string(p + 1) + " of positions is empty on every row (no measurement of it)");
  }
  if (unseen > 0 && notes) notes->push_back(path + ": " + std::to_string(unseen) + " rows see no point (skipped)");
  return out;
}

namespace {

TreePointColumns tree_point(const Reader& r, const YAML::Node& node, const std::string& key, const TreeModel& tree,
                            const std::string& base) {
  r.expect_map(node, key, {"link", "columns", "name"});
  TreePointColumns p;
  const YAML::Node link = r.required(node, key, "link");
  p.link = r.text(link, key + ".link");
  p.columns = three_names(r, r.required(node, key, "columns"), key + ".columns");
  p.name = node["name"] ? r.text(node["name"], key + ".name") : p.columns[0] + "," + p.columns[1] + "," + p.columns[2];
  if (tree.link(p.link) < 0) r.fail(link, key + ".link", "'" + p.link + "' is not a link of " + tree.robot_name);
  try {
    p.chain = tree_chain(tree, base, p.link);
  } catch (const FileError& e) {
    r.fail(link, key + ".link", "no chain from " + base + " to " + p.link + ": " + e.key() + ": " + e.reason());
  }
  return p;
}

}  // namespace

TreePointsFormat read_tree_points_format(const std::string& path, const TreeModel& tree, const std::string& base) {
  const Reader r(path);
  const YAML::Node root = r.load(read_input_file<MeasurementFileError>(path, 1u << 20, "tracker format file"));
  r.expect_map(root, "", {"delimiter", "decimal", "joint_unit", "position_unit", "points"});
  TreePointsFormat f;
  f.base = base;
  if (tree.link(base) < 0) throw MeasurementFileError(path, 0, 0, "base link '" + base + "'", "not a link of " + tree.robot_name);
  if (root["delimiter"]) f.delimiter = single_character(r, root["delimiter"], "delimiter");
  if (root["decimal"]) f.decimal = single_character(r, root["decimal"], "decimal");
  if (f.decimal != '.' && f.decimal != ',') r.fail(root["decimal"], "decimal", "must be '.' or ','");
  if (f.decimal == f.delimiter) r.fail(root["decimal"], "decimal", "cannot be the delimiter");
  if (root["joint_unit"]) f.joint_scale = r.choice<double>(root["joint_unit"], "joint_unit", {{"rad", 1.0}, {"deg", M_PI / 180}});
  if (const YAML::Node u = root["position_unit"])
    f.position_scale = r.choice<double>(u, "position_unit", {{"mm", 1e-3}, {"m", 1.0}});
  const YAML::Node points = r.required(root, "", "points");
  if (!points.IsSequence() || points.size() == 0)
    r.fail(points, "points", "expected a list of points, each {link: LINK, columns: [X, Y, Z]}");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "points[" + std::to_string(i) + "]";
    f.points.push_back(tree_point(r, points[i], key, tree, base));
    for (std::size_t j = 0; j < i; ++j) {
      if (f.points[j].name == f.points[i].name)
        r.fail(points[i], key, "a second point named '" + f.points[i].name + "' (give each a name)");
    }
  }
  return f;
}

namespace {

// The header cell of each moving joint of the points' ways, by tree joint (-1: held), checked against `held`.
std::map<int, int> tree_joint_cells(const csv::Reader& in, const TreeModel& tree, const TreePointsFormat& f,
                                    const std::map<std::string, double>& held) {
  std::map<int, int> cells;
  for (const auto& [name, value] : held) {
    if (tree.joint(name) < 0) throw MeasurementFileError(in.path(), 0, 0, "--joint " + name, "not a joint of " + tree.robot_name);
    if (!std::isfinite(value) || std::abs(value) > limits::kMaxAngle)
      throw MeasurementFileError(in.path(), 0, 0, "--joint " + name, "the value must be finite and within 100");
  }
  for (const TreePointColumns& p : f.points) {
    for (int t : p.chain.joints) {
      const std::string& name = tree.joints[t].name;
      const auto it = std::find(in.header().begin(), in.header().end(), name);
      const int cell = it == in.header().end() ? -1 : static_cast<int>(it - in.header().begin());
      if (cell >= 0 && held.count(name))
        in.fail_header_cell(cell, "joint '" + name + "' has a column and a --joint value: give one");
      if (cell < 0 && !held.count(name)) {
        in.fail_header("joint '" + name + "' moves point " + p.name + " (on " + p.link +
                       ") and has no column (give it one, or hold "
                       "it: --joint " +
                       name + "=VALUE)");
      }
      cells[t] = cell;
    }
  }
  return cells;
}

}  // namespace

std::vector<Measurements> read_tree_points(const std::string& path, const TreeModel& tree, const TreePointsFormat& f,
                                           const std::map<std::string, double>& held, std::vector<std::string>* notes) {
  csv::Reader in(path, {f.delimiter, f.decimal}, limits::kMaxMeasurementRows);
  std::vector<std::string> wanted;
  for (const TreePointColumns& p : f.points) wanted.insert(wanted.end(), p.columns.begin(), p.columns.end());
  const std::vector<int> index = column_indices(in, wanted);
  const std::map<int, int> cells = tree_joint_cells(in, tree, f, held);
  for (const auto& [t, cell] : cells) {
    if (cell >= 0) wanted.push_back(tree.joints[t].name);
  }
  note_ignored(in, wanted, notes);
  std::vector<Measurements> out(f.points.size());
  std::size_t unseen = 0;
  while (in.next()) {
    bool seen = false;
    for (std::size_t p = 0; p < f.points.size(); ++p) {
      const ChainModel& chain = f.points[p].chain.chain;
      const auto x = point_cells(in, index, 3 * p, limits::kMaxLengthMetres / f.position_scale, f.position_scale);
      if (!x) continue;
      Eigen::VectorXd q(chain.dof());
      for (int k = 0; k < chain.dof(); ++k) {
        const int t = f.points[p].chain.joints[k], cell = cells.at(t);
        const double scale = chain.joints[k].type == JointType::Revolute ? f.joint_scale : 1.0;
        q[k] = cell < 0 ? held.at(tree.joints[t].name)
                        : scale * in.number(static_cast<std::size_t>(cell), joint_value_max(chain, k) / scale,
                                            joint_value_unit(chain, k));
      }
      out[p].q.push_back(q);
      out[p].position.push_back(*x);
      csv::check_plausible_position(in, index[3 * p], *x, out[p].position.front(), chain);
      seen = true;
    }
    unseen += !seen;
  }
  for (std::size_t p = 0; p < f.points.size(); ++p) {
    if (out[p].size() == 0)
      in.fail_header_cell(index[3 * p], "point " + f.points[p].name + " is empty on every row (no measurement of it)");
  }
  if (unseen > 0 && notes) notes->push_back(path + ": " + std::to_string(unseen) + " rows see no point (skipped)");
  return out;
}

}  // namespace kinegen
