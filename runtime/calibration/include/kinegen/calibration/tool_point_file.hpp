// The tool-points file (`calibrate --tool-points-out`, read by `validate
// --tool-points`): each point measured on the tool link, in the last link's
// frame (frame n, where the robot file's tool xyz is given), in YAML.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "kinegen/calibration/tool_points.hpp"

namespace kinegen {

// The file's text: units, then one point per entry of c.points (`columns[p]`
// names point p: its three measurement columns): xyz, its standard
// deviations, the residual RMS and the rows that see it, and the registration
// baseline's point (c.registration_points) when fitted.
std::string tool_points_text(const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                             const ToolPointsCalibration& c);
// Writes it atomically (core/atomic_file.hpp; OutputError).
void write_tool_points(const std::string& path, const ChainModel& model, const std::vector<std::array<std::string, 3>>& columns,
                       const ToolPointsCalibration& c);

// Each point's xyz of a tool-points file, read as every input file is (size,
// binary and UTF-8 checks; MeasurementFileError naming the file, line and key),
// its units.length `model`'s length unit.
std::vector<Eigen::Vector3d> read_tool_points(const std::string& path, const ChainModel& model);
// The registration baseline's point of each entry (`registration: [x, y, z]`),
// or none when an entry lacks it (a file written before, or without the baseline).
std::vector<Eigen::Vector3d> read_registration_tool_points(const std::string& path, const ChainModel& model);

}  // namespace kinegen
