// What the calibrate workflows (calibration_runs.hpp) share.
#pragma once

#include "kinegen/io/measurement_series.hpp"
#include "kinegen/report/calibration_result.hpp"
#include "kinegen/report/calibration_runs.hpp"

namespace kinegen::report {

// The summary's JSON, text, notes and warnings into `run`.
void finish(CalibrationRun& run, const CalibrationSummary& s);
// The readers' notes, and their warnings before the solve's (summary_of's).
void with_read_messages(CalibrationSummary& s, const ReadMessages& read);

}  // namespace kinegen::report
