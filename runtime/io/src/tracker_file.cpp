#include "kinegen/io/tracker_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/yaml_reader.hpp"

namespace kinegen {

namespace {

using Reader = YamlReader<MeasurementFileError>;

std::vector<std::string> split(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream s(line);
  while (std::getline(s, cell, delimiter)) {
    const auto b = cell.find_first_not_of(" \t\r\"");
    const auto e = cell.find_last_not_of(" \t\r\"");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == delimiter) cells.push_back("");
  return cells;
}

// R from Euler angles: upper-case sequences are intrinsic (R = R1 R2 R3),
// lower-case extrinsic (R = R3 R2 R1), as scipy.spatial.transform.
Eigen::Matrix3d euler(const std::string& sequence, const Eigen::Vector3d& angles) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(sequence[i])));
    const Eigen::Vector3d unit = axis == 'x' ? Eigen::Vector3d::UnitX() : axis == 'y' ? Eigen::Vector3d::UnitY()
                                                                                      : Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d Ri = Eigen::AngleAxisd(angles[i], unit).toRotationMatrix();
    R = std::isupper(static_cast<unsigned char>(sequence[0])) ? Eigen::Matrix3d(R * Ri) : Eigen::Matrix3d(Ri * R);
  }
  return R;
}

std::array<std::string, 3> three_names(const Reader& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) r.fail(node, key, "expected a list of 3 column names");
  return {r.text(node[0], key + "[0]"), r.text(node[1], key + "[1]"), r.text(node[2], key + "[2]")};
}

char single_character(const Reader& r, const YAML::Node& node, const std::string& key) {
  const std::string text = r.text(node, key);
  if (text.size() != 1) r.fail(node, key, "expected one character, got '" + text + "'");
  return text[0];
}

}  // namespace

TrackerFormat read_tracker_format(const std::string& path, const ChainModel& model) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeasurementFileError(path, 0, 0, "", "cannot open the format file");
  std::stringstream text;
  text << in.rdbuf();
  const Reader r(path);
  const YAML::Node root = r.load(text.str());
  r.expect_map(root, "", {"delimiter", "decimal", "joints", "position", "position_unit", "orientation"});
  TrackerFormat f;
  if (root["delimiter"]) f.delimiter = single_character(r, root["delimiter"], "delimiter");
  if (root["decimal"]) f.decimal = single_character(r, root["decimal"], "decimal");
  if (f.decimal != '.' && f.decimal != ',') r.fail(root["decimal"], "decimal", "must be '.' or ','");
  if (f.decimal == f.delimiter) r.fail(root["decimal"], "decimal", "cannot be the delimiter");
  if (const YAML::Node j = root["joints"]) {
    if (!j.IsSequence() || static_cast<int>(j.size()) != model.dof()) {
      r.fail(j, "joints", "expected a list of " + std::to_string(model.dof()) + " column names (the robot's joints)");
    }
    for (std::size_t i = 0; i < j.size(); ++i) f.joints.push_back(r.text(j[i], "joints[" + std::to_string(i) + "]"));
  }
  if (root["position"]) f.position = three_names(r, root["position"], "position");
  if (const YAML::Node u = root["position_unit"]) {
    const double file_in_metres = r.choice<double>(u, "position_unit", {{"mm", 1e-3}, {"m", 1.0}});
    f.position_scale = file_in_metres / (model.length_unit == LengthUnit::Millimetre ? 1e-3 : 1.0);
  }
  if (const YAML::Node o = root["orientation"]) {
    r.expect_map(o, "orientation", {"type", "columns", "sequence", "unit"});
    f.orientation = r.choice<std::string>(r.required(o, "orientation", "type"), "orientation.type",
                                          {{"rotation_vector", "rotation_vector"}, {"euler", "euler"}});
    f.orientation_columns = three_names(r, r.required(o, "orientation", "columns"), "orientation.columns");
    if (o["sequence"]) f.euler_sequence = r.text(o["sequence"], "orientation.sequence");
    const std::string& s = f.euler_sequence;
    const bool upper = s.size() == 3 && std::isupper(static_cast<unsigned char>(s[0]));
    bool valid = s.size() == 3;
    for (char c : s) valid = valid && std::string(upper ? "XYZ" : "xyz").find(c) != std::string::npos;
    if (!valid) r.fail(o["sequence"], "orientation.sequence", "expected three axes, all XYZ (intrinsic) or all xyz (extrinsic)");
    if (o["unit"]) f.angle_scale = r.choice<double>(o["unit"], "orientation.unit", {{"rad", 1.0}, {"deg", M_PI / 180}});
  }
  return f;
}

Measurements read_tracker_measurements(const std::string& path, const ChainModel& model, const TrackerFormat& f,
                                       std::vector<std::string>* notes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeasurementFileError(path, 0, 0, "", "cannot open the file");
  std::string line;
  int number = 0;
  while (std::getline(in, line) && (++number, line.find_first_not_of(" \t\r") == std::string::npos)) {
  }
  if (!line.empty() && static_cast<unsigned char>(line[0]) == 0xEF) line = line.substr(3);  // a UTF-8 byte-order mark
  const std::vector<std::string> header = split(line, f.delimiter);
  std::vector<std::string> wanted = f.joints.empty() ? joint_columns(model) : f.joints;
  wanted.insert(wanted.end(), f.position.begin(), f.position.end());
  if (!f.orientation.empty()) wanted.insert(wanted.end(), f.orientation_columns.begin(), f.orientation_columns.end());
  std::vector<int> index;
  for (const std::string& name : wanted) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      std::string list;
      for (const auto& h : header) list += (list.empty() ? "" : ", ") + h;
      throw MeasurementFileError(path, number, 1, name, "not a column of the header (it has: " + list + ")");
    }
    index.push_back(static_cast<int>(it - header.begin()));
  }
  if (notes) {
    std::string ignored;
    for (const auto& h : header) {
      if (std::find(wanted.begin(), wanted.end(), h) == wanted.end()) ignored += (ignored.empty() ? "" : ", ") + h;
    }
    if (!ignored.empty()) notes->push_back(path + ": columns ignored: " + ignored);
  }
  Measurements m;
  m.kind = f.orientation.empty() ? Measurement::Position : Measurement::Pose;
  const int n = model.dof();
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> cells = split(line, f.delimiter);
    if (cells.size() != header.size()) {
      throw MeasurementFileError(path, number, 1, "", "row has " + std::to_string(cells.size()) + " columns, the header has " +
                                                          std::to_string(header.size()));
    }
    std::vector<double> v;
    for (std::size_t c = 0; c < wanted.size(); ++c) {
      std::string cell = cells[index[c]];
      if (f.decimal == ',') std::replace(cell.begin(), cell.end(), ',', '.');
      double x = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(x)) {
        throw MeasurementFileError(path, number, index[c] + 1, wanted[c], "'" + cells[index[c]] + "' is not a finite number");
      }
      v.push_back(x);
    }
    m.q.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), n));
    m.position.push_back(Eigen::Vector3d(v[n], v[n + 1], v[n + 2]) * f.position_scale);
    if (m.kind == Measurement::Pose) {
      const Eigen::Vector3d a = Eigen::Vector3d(v[n + 3], v[n + 4], v[n + 5]) * f.angle_scale;
      m.rotation.push_back(f.orientation == "euler" ? so3::log(euler(f.euler_sequence, a)) : a);
    }
  }
  if (m.q.empty()) throw MeasurementFileError(path, number, 1, "", "no data rows");
  return m;
}

}  // namespace kinegen
