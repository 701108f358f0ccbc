#include "kinegen/io/measurement_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "kinegen/core/atomic_file.hpp"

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

// Rows of numbers after a header; each row must have `columns` cells.
std::vector<std::vector<double>> read_table(const std::string& path, std::size_t min_columns,
                                            std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) throw MeasurementFileError(path, 0, 0, "", "cannot open the file");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  header = split_csv(line);
  if (header.size() < min_columns) {
    throw MeasurementFileError(path, number, 1, "", "header has " + std::to_string(header.size()) +
                               " columns, expected at least " + std::to_string(min_columns));
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size()) {
      throw MeasurementFileError(path, number, 1, "", "row has " + std::to_string(cells.size()) +
                                 " columns, the header has " + std::to_string(header.size()));
    }
    std::vector<double> row;
    int column = 1;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      const auto [end, ec] = std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), v);
      if (cells[c].empty() || ec != std::errc() || end != cells[c].data() + cells[c].size()) {
        throw MeasurementFileError(path, number, column, header[c], "'" + cells[c] + "' is not a number");
      }
      if (!std::isfinite(v)) throw MeasurementFileError(path, number, column, header[c], "not finite");
      row.push_back(v);
      column += static_cast<int>(cells[c].size()) + 1;
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw MeasurementFileError(path, number, 1, "", "no data rows");
  return rows;
}

}  // namespace

std::vector<Eigen::VectorXd> read_rows(const std::string& path, const std::vector<std::string>& columns) {
  std::vector<std::string> header;
  const auto rows = read_table(path, columns.size(), header);
  if (header != columns) {
    std::string expected;
    for (const auto& c : columns) expected += (expected.empty() ? "" : ",") + c;
    std::string given;
    for (const auto& c : header) given += (given.empty() ? "" : ",") + c;
    throw MeasurementFileError(path, 1, 1, "header", "expected '" + expected + "', got '" + given + "'");
  }
  std::vector<Eigen::VectorXd> out;
  for (const auto& row : rows) out.push_back(Eigen::Map<const Eigen::VectorXd>(row.data(), row.size()));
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
  std::vector<std::string> header;
  const auto rows = read_table(path, model.dof() + 3, header);
  Measurements m;
  const std::size_t n = model.dof();
  if (header.size() == n + 3) {
    m.kind = Measurement::Position;
  } else if (header.size() == n + 6) {
    m.kind = Measurement::Pose;
  } else {
    throw MeasurementFileError(path, 1, 1, "", "robot '" + model.name + "' has " + std::to_string(n) +
                               " joints: expected " + std::to_string(n + 3) + " columns (q1..q" + std::to_string(n) +
                               ",x,y,z) or " + std::to_string(n + 6) + " (with rx,ry,rz), got " +
                               std::to_string(header.size()));
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    Eigen::VectorXd q(n);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = row[i];
      if (warnings && (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper)) {
        warnings->push_back(path + ": pose " + std::to_string(k + 1) + ": joint " + std::to_string(i + 1) + " = " +
                            number_text(q[i]) + " is outside its limits (kept)");
      }
    }
    m.q.push_back(q);
    m.position.emplace_back(row[n], row[n + 1], row[n + 2]);
    if (m.kind == Measurement::Pose) m.rotation.emplace_back(row[n + 3], row[n + 4], row[n + 5]);
  }
  return m;
}

std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model) {
  std::vector<std::string> header;
  const auto rows = read_table(path, model.dof(), header);
  std::vector<Eigen::VectorXd> qs;
  for (const auto& row : rows) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i) q[i] = row[i];
    qs.push_back(q);
  }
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
