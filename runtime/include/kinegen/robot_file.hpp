// The robot-file parser: the single front end that turns a YAML robot
// description (docs/robot-format.md) into a ChainModel.
#pragma once

#include <stdexcept>
#include <string>

#include "kinegen/chain_model.hpp"

namespace kinegen {

// A robot file that cannot be used. what() reads "FILE:LINE:COLUMN: KEY: reason";
// line and column are 1-based (0 when the problem has no position).
class RobotFileError : public std::runtime_error {
 public:
  RobotFileError(std::string file, int line, int column, std::string key, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
};

// Reads and validates a robot file: YAML (a DH table), or a URDF (*.urdf,
// urdf_file.hpp) that names its chain in a <kinegen> element. Throws RobotFileError.
ChainModel load_robot_file(const std::string& path);
// Same, from text already in memory; `path` names it in messages.
ChainModel parse_robot_text(const std::string& text, const std::string& path);

}  // namespace kinegen
