// The one CSV reader of the io component (measurement, configuration and
// tracker files; internal): a header line that names the columns, then rows
// with as many cells, read one at a time (a 10-million-row file is not held as
// text). Every refusal is a MeasurementFileError "FILE:LINE:COLUMN: column:
// reason": a missing path, anything but a regular file (a directory, a FIFO,
// a device), a file above the size limit, NUL bytes, a byte that is not UTF-8
// text (with its offset), no header, a header of numbers, a short or long row, the row limit, a
// cell that is not a finite number or outside the value limits (limits.hpp).
// A UTF-8 byte-order mark and CR line ends are accepted.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/value_checks.hpp"

namespace kinegen::csv {

struct Dialect {
  char delimiter = ',';
  char decimal = '.';
};

class Reader {
 public:
  Reader(std::string path, Dialect dialect, std::size_t max_rows);

  const std::vector<std::string>& header() const { return header_; }
  // The next data row (blank lines skipped); false after the last one, and a
  // MeasurementFileError if there was none.
  bool next();
  const std::vector<std::string>& cells() const { return cells_; }
  int line() const { return line_; }
  std::size_t rows() const { return rows_; }

  // Cell `column` of the current row as a finite number, |x| <= max (in `unit`).
  double number(std::size_t column, double max, const std::string& unit) const;
  // Joint values q1..qn from the cells `columns` (radians; the length unit for
  // prismatic joints), within the value limits.
  Eigen::VectorXd joints(const std::vector<int>& columns, const ChainModel& model, double scale = 1) const;
  [[noreturn]] void fail(std::size_t column, const std::string& reason) const;
  [[noreturn]] void fail_header(const std::string& reason) const;
  // Names header cell `column` (its line and character column).
  [[noreturn]] void fail_header_cell(std::size_t column, const std::string& reason) const;
  // Whether cell `column` of the current row is empty (blanks and quotes only: cells are trimmed).
  bool empty(std::size_t column) const { return cells_[column].empty(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  Dialect dialect_;
  std::size_t max_rows_;
  std::ifstream in_;
  std::vector<std::string> header_, cells_;
  std::vector<int> offsets_, header_offsets_;  // 1-based character column of each cell (of the current row, of the header)
  int line_ = 0, header_line_ = 0;
  std::size_t rows_ = 0;
  std::uintmax_t offset_ = 0;  // bytes read before the current line (a non-UTF-8 byte is named by its offset)
  bool read_line(std::string& line);
};

// Two measured positions of one arm's workspace lie within a few reaches of
// each other, in any frame; more than 20 reaches from the first row's, the
// numbers are likely in another unit than the robot file's (mm values for a
// metre arm: hundreds of reaches). Fails naming the row, cell `column` and both units.
void check_plausible_position(const Reader& in, std::size_t column, const Eigen::Vector3d& p, const Eigen::Vector3d& first,
                              const ChainModel& model);

}  // namespace kinegen::csv
