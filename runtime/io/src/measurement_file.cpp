#include "kinegen/io/measurement_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <limits>

#include "kinegen/core/atomic_file.hpp"
#include "csv_reader.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"

namespace kinegen {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& c : names) text += (text.empty() ? "" : ",") + c;
  return text;
}

void expect_header(const csv::Reader& in, const std::vector<std::string>& columns) {
  if (in.header() != columns) in.fail_header("expected '" + joined(columns) + "', got '" + joined(in.header()) + "'");
}

std::vector<int> first_columns(int count) {
  std::vector<int> columns(count);
  for (int i = 0; i < count; ++i) columns[i] = i;
  return columns;
}

Eigen::Vector3d triple(const csv::Reader& in, std::size_t first, double max, const std::string& unit) {
  return {in.number(first, max, unit), in.number(first + 1, max, unit), in.number(first + 2, max, unit)};
}

}  // namespace

std::vector<Eigen::VectorXd> read_rows(const std::string& path, const std::vector<std::string>& columns) {
  csv::Reader in(path, {}, limits::kMaxConfigurationRows);
  expect_header(in, columns);
  std::vector<Eigen::VectorXd> out;
  while (in.next()) {
    Eigen::VectorXd row(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = in.number(c, std::numeric_limits<double>::max(), "");
    out.push_back(row);
  }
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

double median_position_sigma(const Measurements& m) {
  if (m.position_sigma.empty()) return 0;
  std::vector<double> all;
  for (const auto& s : m.position_sigma) all.insert(all.end(), {s.x(), s.y(), s.z()});
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  return all[all.size() / 2];
}

namespace {

std::string sigma_problem(const std::vector<Eigen::Vector3d>& sigmas, std::size_t rows, const char* what) {
  if (sigmas.empty()) return "";
  if (sigmas.size() != rows)
    return std::string(what) + ": expected " + std::to_string(rows) + " rows, got " + std::to_string(sigmas.size());
  for (std::size_t k = 0; k < rows; ++k) {
    if (!sigmas[k].allFinite() || sigmas[k].minCoeff() <= 0)
      return std::string(what) + ": row " + std::to_string(k) + " is not positive and finite";
  }
  return "";
}

}  // namespace

std::string measurements_problem(const ChainModel& model, const Measurements& m) {
  const std::size_t rows = m.size();
  if (rows == 0) return "no rows (at least one is needed)";
  if (m.position.size() != rows || (m.kind == Measurement::Pose && m.rotation.size() != rows)) {
    return "the joint values and the measured positions (or rotations) have different row counts";
  }
  for (std::size_t k = 0; k < rows; ++k) {
    const std::string at = "row " + std::to_string(k) + ": ";
    if (m.q[k].size() != model.dof()) {
      return at + "expected " + std::to_string(model.dof()) + " joint values, got " + std::to_string(m.q[k].size());
    }
    std::string problem = configuration_problem(model, m.q[k].data(), 1);
    if (problem.empty()) problem = position_problem(model, m.position[k], &m.position.front());
    for (int c = 0; problem.empty() && m.kind == Measurement::Pose && c < 3; ++c) {
      problem = limits::range_problem(m.rotation[k][c], limits::kMaxAngle, "rad");
      if (!problem.empty()) problem = std::string("r") + "xyz"[c] + " " + problem + ", got " + number_text(m.rotation[k][c]);
    }
    if (!problem.empty()) return at + problem;
  }
  const std::string position = sigma_problem(m.position_sigma, rows, "position_sigma");
  return position.empty() ? sigma_problem(m.rotation_sigma, rows, "rotation_sigma") : position;
}

std::string repeated_series_problem(const std::vector<Measurements>& series, const std::vector<std::string>& names) {
  auto values = [](const Measurements& m, std::size_t k) {
    std::vector<double> row(m.q[k].data(), m.q[k].data() + m.q[k].size());
    row.insert(row.end(), m.position[k].data(), m.position[k].data() + 3);
    if (k < m.rotation.size()) row.insert(row.end(), m.rotation[k].data(), m.rotation[k].data() + 3);
    return row;
  };
  std::map<std::vector<double>, std::pair<std::size_t, std::size_t>> earlier;  // a row of an earlier series -> (series, row)
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (std::size_t k = 0; k < series[s].size(); ++k) {
      const auto it = earlier.find(values(series[s], k));
      if (it == earlier.end()) continue;
      return names[s] + " row " + std::to_string(k + 1) + " repeats row " + std::to_string(it->second.second + 1) + " of " +
             names[it->second.first] +
             " exactly: a measurement given twice would count twice (and shrink the standard deviations)";
    }
    for (std::size_t k = 0; k < series[s].size(); ++k) earlier.emplace(values(series[s], k), std::make_pair(s, k));
  }
  return "";
}

Measurements read_measurements(const std::string& path, const ChainModel& model, std::vector<std::string>* warnings) {
  csv::Reader in(path, {}, limits::kMaxMeasurementRows);
  const std::size_t n = model.dof();
  std::vector<std::string> position = joint_columns(model), pose;
  for (const char* c : {"x", "y", "z"}) position.push_back(c);
  pose = position;
  for (const char* c : {"rx", "ry", "rz"}) pose.push_back(c);
  if (in.header() != position && in.header() != pose) {
    in.fail_header("robot '" + model.name + "' has " + std::to_string(n) + " joints: expected the columns '" + joined(position) +
                   "' or '" + joined(pose) + "', got '" + joined(in.header()) + "'");
  }
  Measurements m;
  m.kind = in.header() == pose ? Measurement::Pose : Measurement::Position;
  const std::vector<int> joints = first_columns(model.dof());
  while (in.next()) {
    const Eigen::VectorXd q = in.joints(joints, model);
    for (std::size_t i = 0; i < n; ++i) {
      if (warnings && (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper)) {
        warnings->push_back(path + ": pose " + std::to_string(in.rows()) + ": joint " + std::to_string(i + 1) + " = " +
                            number_text(q[i]) + " is outside its limits (kept)");
      }
    }
    m.q.push_back(q);
    m.position.push_back(triple(in, n, length_value_max(model), to_string(model.length_unit)));
    csv::check_plausible_position(in, n, m.position.back(), m.position.front(), model);
    if (m.kind == Measurement::Pose) m.rotation.push_back(triple(in, n + 3, limits::kMaxAngle, "rad"));
  }
  return m;
}

std::vector<Eigen::VectorXd> read_configurations(const std::string& path, const ChainModel& model) {
  csv::Reader in(path, {}, limits::kMaxConfigurationRows);
  expect_header(in, joint_columns(model));
  const std::vector<int> joints = first_columns(model.dof());
  std::vector<Eigen::VectorXd> qs;
  while (in.next()) qs.push_back(in.joints(joints, model));
  return qs;
}

void write_measurements(const std::string& path, const ChainModel& model, const Measurements& m) {
  std::string text = joint_header(model) + ",x,y,z" + (m.kind == Measurement::Pose ? ",rx,ry,rz" : "") + "\n";
  for (std::size_t k = 0; k < m.size(); ++k) {
    for (int i = 0; i < model.dof(); ++i) text += number_text(m.q[k][i]) + ",";
    text += number_text(m.position[k].x()) + "," + number_text(m.position[k].y()) + "," + number_text(m.position[k].z());
    if (m.kind == Measurement::Pose) {
      text += "," + number_text(m.rotation[k].x()) + "," + number_text(m.rotation[k].y()) + "," + number_text(m.rotation[k].z());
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
