#include "csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "kinegen/core/limits.hpp"
#include "kinegen/core/value_checks.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace kinegen::csv {

namespace {

// Cells with surrounding blanks, CR and double quotes removed; `offsets` gets
// the 1-based character column where each starts.
std::vector<std::string> split(const std::string& line, char delimiter, std::vector<int>& offsets) {
  std::vector<std::string> cells;
  offsets.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(delimiter, start), line.size());
    const std::string cell = line.substr(start, end - start);
    const auto b = cell.find_first_not_of(" \t\r\"");
    const auto e = cell.find_last_not_of(" \t\r\"");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    offsets.push_back(static_cast<int>(start + (b == std::string::npos ? 0 : b)) + 1);
    if (end == line.size()) break;
    start = end + 1;
  }
  return cells;
}

bool parse_number(std::string cell, char decimal, double& value) {
  if (decimal == ',') std::replace(cell.begin(), cell.end(), ',', '.');
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return !cell.empty() && ec == std::errc() && end == cell.data() + cell.size();
}

}  // namespace

void check_plausible_position(const Reader& in, std::size_t column, const Eigen::Vector3d& p, const Eigen::Vector3d& first,
                              const ChainModel& model) {
  const std::string problem = position_problem(model, p, &first);
  if (!problem.empty()) in.fail(column, problem);
}

Reader::Reader(std::string path, Dialect dialect, std::size_t max_rows)
    : path_(std::move(path)), dialect_(dialect), max_rows_(max_rows) {
  if (const std::string problem = input_file_problem(path_, "CSV file"); !problem.empty()) {
    throw MeasurementFileError(path_, 0, 0, "", problem);
  }
  std::error_code ec;
  if (std::filesystem::file_size(path_, ec) > limits::kMaxDataFileBytes && !ec) {
    throw MeasurementFileError(
        path_, 0, 0, "",
        "the file is larger than " + std::to_string(limits::kMaxDataFileBytes >> 20) + " MiB, the limit for a CSV file");
  }
  in_.open(path_, std::ios::binary);
  if (!in_) throw MeasurementFileError(path_, 0, 0, "", "cannot open the file");
  std::string line;
  if (!read_line(line)) throw MeasurementFileError(path_, 0, 0, "", "the file is empty (expected a header line, then data rows)");
  header_line_ = line_;
  header_ = split(line, dialect_.delimiter, offsets_);
  header_offsets_ = offsets_;
  for (std::size_t c = 0; c < header_.size(); ++c) {
    double v = 0;
    if (parse_number(header_[c], dialect_.decimal, v)) {
      throw MeasurementFileError(path_, line_, offsets_[c], "header",
                                 "the first line must name the columns, got the number '" + header_[c] + "'");
    }
  }
}

// The next non-blank line (a byte-order mark dropped from the first).
bool Reader::read_line(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_;
    const std::uintmax_t start = offset_;
    offset_ += line.size() + 1;
    if (line.find('\0') != std::string::npos)
      throw MeasurementFileError(path_, line_, 1, "", "a binary file (NUL bytes), not a CSV file");
    std::size_t at = 0;
    if (const std::string problem = utf8_problem(line, start, nullptr, &at); !problem.empty()) {
      throw MeasurementFileError(path_, line_, static_cast<int>(at) + 1, "", problem);
    }
    if (line_ == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

bool Reader::next() {
  std::string line;
  if (!read_line(line)) {
    if (rows_ == 0) throw MeasurementFileError(path_, line_, 1, "", "no data rows (only a header)");
    return false;
  }
  if (rows_ == max_rows_)
    throw MeasurementFileError(path_, line_, 1, "", "more than " + std::to_string(max_rows_) + " data rows (the limit)");
  cells_ = split(line, dialect_.delimiter, offsets_);
  if (cells_.size() != header_.size()) {
    throw MeasurementFileError(
        path_, line_, 1, "",
        "row has " + std::to_string(cells_.size()) + " columns, the header has " + std::to_string(header_.size()));
  }
  ++rows_;
  return true;
}

void Reader::fail(std::size_t column, const std::string& reason) const {
  throw MeasurementFileError(path_, line_, offsets_[column], header_[column], reason);
}

void Reader::fail_header(const std::string& reason) const {
  throw MeasurementFileError(path_, header_line_, 1, "header", reason);
}

void Reader::fail_header_cell(std::size_t column, const std::string& reason) const {
  throw MeasurementFileError(path_, header_line_, header_offsets_[column], header_[column], reason);
}

namespace {

// A cell as quoted in a message: at most 40 characters of it (a 10 MB cell is not echoed whole).
std::string quoted(const std::string& cell) {
  if (cell.size() <= 40) return cell;
  return cell.substr(0, 40) + "... (" + std::to_string(cell.size()) + " characters)";
}

}  // namespace

double Reader::number(std::size_t column, double max, const std::string& unit) const {
  double v = 0;
  if (!parse_number(cells_[column], dialect_.decimal, v)) fail(column, "'" + quoted(cells_[column]) + "' is not a number");
  const std::string problem = limits::range_problem(v, max, unit);
  if (!problem.empty()) fail(column, problem + ", got " + quoted(cells_[column]));
  return v;
}

Eigen::VectorXd Reader::joints(const std::vector<int>& columns, const ChainModel& model, double scale) const {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const bool revolute = model.joints[i].type == JointType::Revolute;
    q[i] = number(columns[i], joint_value_max(model, i) / (revolute ? scale : 1.0),
                  revolute && scale != 1 ? "deg" : joint_value_unit(model, i)) *
           (revolute ? scale : 1.0);
  }
  return q;
}

}  // namespace kinegen::csv
