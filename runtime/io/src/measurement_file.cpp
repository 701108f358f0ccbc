#include "kinegen/io/measurement_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

bool is_number(const std::string& cell) {
  double v = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return !cell.empty() && ec == std::errc() && end == cell.data() + cell.size();
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // file line of each row
};

std::ifstream open_table(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw MeasurementFileError(path, 0, 0, "", "cannot open the file: no such file");
  if (std::filesystem::is_directory(status)) throw MeasurementFileError(path, 0, 0, "", "is a directory, not a CSV file");
  if (std::filesystem::is_regular_file(status) && std::filesystem::file_size(path, ec) > limits::kMaxDataFileBytes) {
    throw MeasurementFileError(path, 0, 0, "", "the file is larger than " + std::to_string(limits::kMaxDataFileBytes >> 20) +
                                                   " MiB, the limit for a CSV file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeasurementFileError(path, 0, 0, "", "cannot open the file");
  return in;
}

// The header line (a UTF-8 byte-order mark dropped); the first non-blank line,
// which must name the columns.
std::vector<std::string> read_header(std::ifstream& in, const std::string& path, int& number) {
  std::string line;
  bool found = false;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find('\0') != std::string::npos) throw MeasurementFileError(path, number, 1, "", "a binary file (NUL bytes), not a CSV file");
    if (line.find_first_not_of(" \t\r") != std::string::npos) {
      found = true;
      break;
    }
  }
  if (!found) throw MeasurementFileError(path, 0, 0, "", "the file is empty (expected a header line, then data rows)");
  std::vector<std::string> header = split_csv(line);
  for (const auto& cell : header) {
    if (is_number(cell)) {
      throw MeasurementFileError(path, number, 1, "header", "the first line must name the columns, got the number '" + cell + "'");
    }
  }
  return header;
}

std::vector<double> read_row(const std::string& line, const std::vector<std::string>& header, const std::string& path,
                             int number) {
  const std::vector<std::string> cells = split_csv(line);
  if (cells.size() != header.size()) {
    throw MeasurementFileError(path, number, 1, "", "row has " + std::to_string(cells.size()) + " columns, the header has " +
                                                        std::to_string(header.size()));
  }
  std::vector<double> row;
  int column = 1;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!is_number(cells[c])) throw MeasurementFileError(path, number, column, header[c], "'" + cells[c] + "' is not a number");
    double v = 0;
    std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), v);
    if (!std::isfinite(v)) throw MeasurementFileError(path, number, column, header[c], "not finite");
    row.push_back(v);
    column += static_cast<int>(cells[c].size()) + 1;
  }
  return row;
}

// Rows of numbers after a header line; each row has the header's cell count.
Table read_table(const std::string& path, std::size_t max_rows) {
  std::ifstream in = open_table(path);
  Table t;
  int number = 0;
  t.header = read_header(in, path, number);
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (t.rows.size() == max_rows) {
      throw MeasurementFileError(path, number, 1, "", "more than " + std::to_string(max_rows) + " data rows (the limit)");
    }
    t.rows.push_back(read_row(line, t.header, path, number));
    t.lines.push_back(number);
  }
  if (t.rows.empty()) throw MeasurementFileError(path, number, 1, "", "no data rows (only a header)");
  return t;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& c : names) text += (text.empty() ? "" : ",") + c;
  return text;
}

void expect_header(const Table& t, const std::vector<std::string>& columns, const std::string& path) {
  if (t.header != columns) {
    throw MeasurementFileError(path, 1, 1, "header", "expected '" + joined(columns) + "', got '" + joined(t.header) + "'");
  }
}

// Joint values of row `k` within the value limits (limits.hpp), in radians or the length unit.
Eigen::VectorXd joint_values(const Table& t, std::size_t k, const ChainModel& model, const std::string& path) {
  Eigen::VectorXd q(model.dof());
  const double max_length = limits::max_length(model.length_unit == LengthUnit::Millimetre ? 1e-3 : 1.0);
  for (int i = 0; i < model.dof(); ++i) {
    q[i] = t.rows[k][i];
    const bool revolute = model.joints[i].type == JointType::Revolute;
    const std::string problem = limits::range_problem(q[i], revolute ? limits::kMaxAngle : max_length,
                                                      revolute ? "rad" : to_string(model.length_unit));
    if (!problem.empty()) throw MeasurementFileError(path, t.lines[k], 1, t.header[i], problem + ", got " + number_text(q[i]));
  }
  return q;
}

Eigen::Vector3d bounded_triple(const Table& t, std::size_t k, std::size_t first, double max, const std::string& unit,
                               const std::string& path) {
  Eigen::Vector3d v;
  for (int c = 0; c < 3; ++c) {
    v[c] = t.rows[k][first + c];
    const std::string problem = limits::range_problem(v[c], max, unit);
    if (!problem.empty()) throw MeasurementFileError(path, t.lines[k], 1, t.header[first + c], problem + ", got " + number_text(v[c]));
  }
  return v;
}

}  // namespace

std::vector<Eigen::VectorXd> read_rows(const std::string& path, const std::vector<std::string>& columns) {
  const Table t = read_table(path, limits::kMaxConfigurationRows);
  expect_header(t, columns, path);
  std::vector<Eigen::VectorXd> out;
  for (const auto& row : t.rows) out.push_back(Eigen::Map<const Eigen::VectorXd>(row.data(), row.size()));
  return out;
}

std::vector<std::string> joint_columns(const ChainModel& model) {
  std::vector<std::string> names;
  for (int i = 0; i < model.dof(); ++i) names.push_back("q" + std::to_string(i + 1));
  return names;
}

std::string number_text(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

std::string joint_header(const ChainModel& model) {
  std::string h;
  for (int i = 0; i < model.dof(); ++i) h += (i ? ",q" : "q") + std::to_string(i + 1);
  return h;
}

Measurements read_measurements(const std::string& path, const ChainModel& model, std::vector<std::string>* warnings) {
  const Table t = read_table(path, limits::kMaxMeasurementRows);
  Measurements m;
  const std::size_t n = model.dof();
  std::vector<std::string> position = joint_columns(model), pose;
  for (const char* c : {"x", "y", "z"}) position.push_back(c);
  pose = position;
  for (const char* c : {"rx", "ry", "rz"}) pose.push_back(c);
  m.kind = t.header.size() == pose.size() ? Measurement::Pose : Measurement::Position;
  if (t.header != position && t.header != pose) {
    throw MeasurementFileError(path, 1, 1, "header", "robot '" + model.name + "' has " + std::to_string(n) + " joints: expected the columns '" +
                                                         joined(position) + "' or '" + joined(pose) + "', got '" +
                                                         joined(t.header) + "'");
  }
  const std::string unit = to_string(model.length_unit);
  const double max_length = limits::max_length(model.length_unit == LengthUnit::Millimetre ? 1e-3 : 1.0);
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const Eigen::VectorXd q = joint_values(t, k, model, path);
    for (std::size_t i = 0; i < n; ++i) {
      if (warnings && (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper)) {
        warnings->push_back(path + ": pose " + std::to_string(k + 1) + ": joint " + std::to_string(i + 1) + " = " +
                            number_text(q[i]) + " is outside its limits (kept)");
      }
    }
    m.q.push_back(q);
    m.position.push_back(bounded_triple(t, k, n, max_length, unit, path));
    if (m.kind == Measurement::Pose) m.rotation.push_back(bounded_triple(t, k, n + 3, limits::kMaxAngle, "rad", path));
  }
  return m;
}

std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model) {
  const Table t = read_table(path, limits::kMaxConfigurationRows);
  expect_header(t, joint_columns(model), path);
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(t.rows.size());
  for (std::size_t k = 0; k < t.rows.size(); ++k) qs.push_back(joint_values(t, k, model, path));
  return qs;
}

void write_measurements(const std::string& path, const ChainModel& model, const Measurements& m) {
  std::string text = joint_header(model) + ",x,y,z" + (m.kind == Measurement::Pose ? ",rx,ry,rz" : "") + "\n";
  for (std::size_t k = 0; k < m.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) text += number_text(m.q[k][i]) + ",";
    text += number_text(m.position[k].x()) + "," + number_text(m.position[k].y()) + "," +
            number_text(m.position[k].z());
    if (m.kind == Measurement::Pose) {
      text += "," + number_text(m.rotation[k].x()) + "," + number_text(m.rotation[k].y()) + "," +
              number_text(m.rotation[k].z());
    }
    text += "\n";
  }
  write_file_atomically(path, text);
}

void write_configurations(const std::string& path, const ChainModel& model, const std::vector<Eigen::VectorXd>& qs) {
  std::string text = joint_header(model) + "\n";
  for (const auto& q : qs) {
    for (int i = 0; i < model.dof(); ++i) text += (i ? "," : "") + number_text(q[i]);
    text += "\n";
  }
  write_file_atomically(path, text);
}

}  // namespace kinegen
