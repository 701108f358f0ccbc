#include "kinegen/io/point_file.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "csv_reader.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen {

namespace {

std::string names_text(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

std::string point_name_problem(const std::string& name) {
  const bool valid = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return (c < 0x80 && std::isalnum(c)) || c == '_' || c == '-' || c == '.';
  });
  if (valid) return "";
  return "'" + (name.size() > 64 ? name.substr(0, 64) + "..." : name) +
         "' is not a point name (1 to 64 letters, digits, '_', '-', '.')";
}

NamedPoint parse_named_point(const std::string& text) {
  const std::size_t comma = text.find(',');
  const std::string expected = "'" + text + "': expected NAME,X,Y,Z (the point's position in the robot's length unit)";
  if (comma == std::string::npos) throw std::invalid_argument(expected);
  NamedPoint p;
  p.name = text.substr(0, comma);
  if (const std::string problem = point_name_problem(p.name); !problem.empty())
    throw std::invalid_argument("'" + text + "': " + problem);
  std::vector<double> x;
  std::stringstream in(text.substr(comma + 1));
  for (std::string part; std::getline(in, part, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size()) throw std::invalid_argument(expected);
    x.push_back(v);
  }
  if (x.size() != 3 || text.back() == ',') throw std::invalid_argument(expected);
  p.position = Eigen::Vector3d(x[0], x[1], x[2]);
  return p;
}

std::size_t PointContacts::count(int p) const { return static_cast<std::size_t>(std::count(point.begin(), point.end(), p)); }

int PointContacts::find(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

PointContacts read_point_contacts(const std::string& path, const ChainModel& model) {
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  std::vector<std::string> columns = joint_columns(model);
  columns.push_back("point");
  if (in.header() != columns) {
    std::string got;
    for (const auto& c : in.header()) got += (got.empty() ? "" : ",") + c;
    in.fail_header("expected '" + joint_header(model) + ",point' (" + std::to_string(model.dof()) + " joints of " + model.name +
                   ", then the point's name), got '" + got + "'");
  }
  std::vector<int> joint_cells(model.dof());
  for (int i = 0; i < model.dof(); ++i) joint_cells[i] = i;
  PointContacts out;
  out.path = path;
  std::vector<int> first_line;
  while (in.next()) {
    const std::string& name = in.cells()[model.dof()];
    if (const std::string problem = point_name_problem(name); !problem.empty()) in.fail(model.dof(), problem);
    out.q.push_back(in.joints(joint_cells, model));
    int p = out.find(name);
    if (p < 0) {
      p = static_cast<int>(out.names.size());
      out.names.push_back(name);
      first_line.push_back(in.line());
    }
    out.point.push_back(p);
    out.line.push_back(in.line());
  }
  for (std::size_t p = 0; p < out.names.size(); ++p) {
    if (out.count(static_cast<int>(p)) < 2) {
      throw MeasurementFileError(
          path, first_line[p], 1, "point",
          "point '" + out.names[p] + "' has 1 row; a fixed point needs 2 rows or more (its position is unknown)");
    }
  }
  return out;
}

std::vector<CornerTouch> read_corner_touches(const std::string& path, const ChainModel& model, int corners) {
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  std::vector<std::string> columns = joint_columns(model);
  columns.push_back("corner");
  if (in.header() != columns) {
    in.fail_header("expected '" + joint_header(model) + ",corner' (" + std::to_string(model.dof()) + " joints of " + model.name +
                   ", then the board corner's index)");
  }
  std::vector<int> joint_cells(model.dof());
  for (int i = 0; i < model.dof(); ++i) joint_cells[i] = i;
  std::vector<CornerTouch> out;
  while (in.next()) {
    const double corner = in.number(model.dof(), 1e6, "");
    if (corner != std::floor(corner) || corner < 0 || corner >= corners) {
      in.fail(model.dof(), in.cells()[model.dof()] + " is not a corner of the board: an index from 0 to " +
                               std::to_string(corners - 1) + ", row by row");
    }
    out.push_back({in.joints(joint_cells, model), static_cast<int>(corner)});
  }
  return out;
}

void write_point_contacts(const std::string& path, const ChainModel& model, const PointContacts& contacts) {
  std::ostringstream text;
  text << joint_header(model) << ",point\n";
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) text << number_text(contacts.q[k][i]) << ",";
    text << contacts.names[contacts.point[k]] << "\n";
  }
  write_file_atomically(path, text.str());
}

KnownDistance parse_known_distance(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (parts.size() != 3) throw std::invalid_argument("'" + text + "': expected A,B,VALUE (two point names and a length)");
  KnownDistance d{parts[0], parts[1], 0};
  std::size_t used = 0;
  try {
    d.value = std::stod(parts[2], &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != parts[2].size() || !std::isfinite(d.value) || d.value <= 0 || d.value > 1e9) {
    throw std::invalid_argument("'" + text + "': the length '" + parts[2] + "' is not a positive number");
  }
  if (d.a == d.b) throw std::invalid_argument("'" + text + "': a distance is between two different points");
  return d;
}

void check_distances(const PointContacts& contacts, const std::vector<KnownDistance>& distances, const std::string& named) {
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const KnownDistance& d = distances[i];
    const std::string text = named + d.a + "," + d.b + "," + number_text(d.value);
    if (!std::isfinite(d.value) || d.value <= 0 || d.value > 1e9) {
      throw std::invalid_argument(text + ": the length is not a positive number up to 1e9");
    }
    if (d.a == d.b) throw std::invalid_argument(text + ": a distance is between two different points");
    for (const std::string& name : {d.a, d.b}) {
      if (contacts.find(name) < 0) {
        throw std::invalid_argument(text + ": no point '" + name + "' in " + contacts.path +
                                    " (its points: " + names_text(contacts.names) + ")");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {  // one pair, one distance: twice weighs it double, two values contradict
      const KnownDistance& e = distances[j];
      if ((e.a == d.a && e.b == d.b) || (e.a == d.b && e.b == d.a)) {
        throw std::invalid_argument(text + ": the pair " + e.a + "-" + e.b + " already has a distance (" + e.a + "," + e.b + "," +
                                    number_text(e.value) + "): expected each pair once");
      }
    }
  }
}

namespace {

// The header's cells of `point`, `tool` and each tree joint (the rest must be joints, once each).
std::map<std::string, int> contact_columns(const csv::Reader& in, const TreeModel& tree, const std::map<std::string, double>& held) {
  std::map<std::string, int> cells;
  for (std::size_t c = 0; c < in.header().size(); ++c) {
    const std::string& name = in.header()[c];
    if (name != "point" && name != "tool" && tree.joint(name) < 0) {
      in.fail_header_cell(
          c, "'" + name + "' is not a joint of " + tree.robot_name + " (the header names URDF joints, point and tool)");
    }
    if (!cells.emplace(name, static_cast<int>(c)).second) in.fail_header_cell(c, "'" + name + "' has a second column");
    if (held.count(name)) in.fail_header_cell(c, "joint '" + name + "' has a column and a --joint value: give one");
  }
  for (const char* key : {"point", "tool"}) {
    if (!cells.count(key)) in.fail_header(std::string("no '") + key + "' column (the header names URDF joints, point and tool)");
  }
  return cells;
}

// The current row's tool (a new one gets its chain from `base`) and its chain's joint values.
int contact_tool(const csv::Reader& in, const TreeModel& tree, const std::string& base, const std::map<std::string, int>& cells,
                 const std::map<std::string, double>& held, TreeContacts& out) {
  const std::size_t column = static_cast<std::size_t>(cells.at("tool"));
  const std::string& link = in.cells()[column];
  const auto it = std::find(out.tools.begin(), out.tools.end(), link);
  if (it != out.tools.end()) return static_cast<int>(it - out.tools.begin());
  if (tree.link(link) < 0) in.fail(column, "'" + link + "' is not a link of " + tree.robot_name + " (the tool's link)");
  try {
    out.chains.push_back(tree_chain(tree, base, link));
  } catch (const FileError& e) {
    in.fail(column, "no chain from " + base + " to " + link + ": " + e.key() + ": " + e.reason());
  }
  for (int t : out.chains.back().joints) {
    const std::string& name = tree.joints[t].name;
    if (!cells.count(name) && !held.count(name)) {
      in.fail(column, "joint '" + name + "' moves tool " + link + " and has no column (give it one, or hold it: --joint " + name +
                          "=VALUE)");
    }
  }
  out.tools.push_back(link);
  return static_cast<int>(out.tools.size()) - 1;
}

}  // namespace

TreeContacts read_tree_contacts(const std::string& path, const TreeModel& tree, const std::string& base,
                                const std::map<std::string, double>& held) {
  if (tree.link(base) < 0) throw MeasurementFileError(path, 0, 0, "base link '" + base + "'", "not a link of " + tree.robot_name);
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  const std::map<std::string, int> cells = contact_columns(in, tree, held);
  TreeContacts out;
  std::vector<int> first_line;
  while (in.next()) {
    const int tool = contact_tool(in, tree, base, cells, held, out);
    const TreeChain& chain = out.chains[tool];
    Eigen::VectorXd q(chain.chain.dof());
    for (int k = 0; k < chain.chain.dof(); ++k) {
      const std::string& name = tree.joints[chain.joints[k]].name;
      q[k] = cells.count(name) ? in.number(static_cast<std::size_t>(cells.at(name)), joint_value_max(chain.chain, k),
                                           joint_value_unit(chain.chain, k))
                               : held.at(name);
    }
    const std::size_t point_cell = static_cast<std::size_t>(cells.at("point"));
    const std::string& name = in.cells()[point_cell];
    if (const std::string problem = point_name_problem(name); !problem.empty()) in.fail(point_cell, problem);
    auto at = std::find(out.names.begin(), out.names.end(), name);
    if (at == out.names.end()) {
      out.names.push_back(name);
      first_line.push_back(in.line());
      at = out.names.end() - 1;
    }
    out.q.push_back(q);
    out.point.push_back(static_cast<int>(at - out.names.begin()));
    out.tool.push_back(tool);
    out.line.push_back(in.line());
  }
  for (std::size_t p = 0; p < out.names.size(); ++p) {
    if (std::count(out.point.begin(), out.point.end(), static_cast<int>(p)) < 2) {
      throw MeasurementFileError(
          path, first_line[p], cells.at("point") + 1, "point",
          "point '" + out.names[p] + "' has 1 row; a fixed point needs 2 rows or more (its position is unknown)");
    }
  }
  return out;
}

}  // namespace kinegen
