// Several measurement files measured together (calibrate --measurements A
// --measurements B, a sensor frame per file): read through a tracker format or
// as the CSV of docs/calibration.md, the same file twice and a repeated
// measurement refused, and joined into one campaign. Messages name the files
// as the caller calls them (`name`: the CLI's "--measurements").
#pragma once

#include <string>
#include <vector>

#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/tracker_file.hpp"

namespace kinegen {

// What reading measurement files said: warnings (a joint value outside its
// limits) and notes (the columns a tracker format leaves unused).
struct ReadMessages {
  std::vector<std::string> warnings, notes;
};

// std::invalid_argument when two files are the same (by name or identity): its rows would count twice.
void check_distinct_files(const std::vector<std::string>& files, const std::string& name = "measurements");

// The measurements of each file: through the `format` file when given, else the
// CSV of docs/calibration.md. The same file given twice or a measurement
// repeated from an earlier file (repeated_series_problem) is refused
// (std::invalid_argument "NAME: ..."); a file's own errors are MeasurementFileError.
std::vector<Measurements> read_measurement_series(const ChainModel& model, const std::vector<std::string>& files,
                                                  const std::string& format, ReadMessages* messages,
                                                  const std::string& name = "measurements");

// Several points per pose (a format with `positions`): each file's rows of each
// point (read_tracker_points), a measurement repeated in another file refused per point.
using PointSeries = std::vector<std::vector<Measurements>>;
PointSeries read_point_series(const ChainModel& model, const std::vector<std::string>& files, const TrackerFormat& format,
                              ReadMessages* messages, const std::string& name = "measurements");

// Measurements of several files in one frame, as one campaign (std::invalid_argument
// "NAME: ..." when they measure different things or only some give standard deviations).
Measurements joined_series(const std::vector<Measurements>& series, const std::string& name = "measurements");

// The files as one text, "a.csv, b.csv" (a calibration's sources).
std::string joined_names(const std::vector<std::string>& files);

}  // namespace kinegen
