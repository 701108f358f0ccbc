// calibrate --cross-validate sessions in the one calibration schema: the
// "cross_validation" section of calibrate --json (docs/calibration-json.md),
// its lines in the text, its warnings, and its section of the report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/report/calibration_result.hpp"

namespace kinegen::report {

// {by, what, unit, sessions: [{name, rows, nominal}], levels: [{level, description,
// held_out: [...], mean_rms, holds}], recommended, rule}; each score {solved, rms,
// mean, p95, max[, distance_error]} or {solved: false, why}.
nlohmann::ordered_json cross_validation_json(const SessionCrossValidation& cv, const std::string& length_unit);

// One line per session and model (RMS, p95, max), the mean of each level, and the recommendation.
std::string cross_validation_text(const SessionCrossValidation& cv, const std::string& length_unit);

// Adds it to a calibration's summary: the section, its lines and its warnings.
void add_cross_validation(CalibrationSummary& s, const SessionCrossValidation& cv);

// calibrate --loss auto: the "loss_selection" section ({by, unit, sessions,
// candidates: [{loss, held_out, mean_rms, chosen}], chosen, rule}) and its
// lines in the text, added to a calibration's summary.
void add_loss_selection(CalibrationSummary& s, const LossSelection& losses);

// The report's section (HTML) from the JSON above.
std::string cross_validation_html(const nlohmann::ordered_json& cv);

}  // namespace kinegen::report
