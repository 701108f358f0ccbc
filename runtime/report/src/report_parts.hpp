// Pieces every calibration report shares (internal to the report component):
// the identified parameters and why the others are not, the joint terms, the
// correlation matrix (data and figure), the page's head and the embedded 3D view.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/core/atomic_file.hpp"

namespace kinegen::report::parts {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// The correlation matrix of the kept parameters from the covariance.
Eigen::MatrixXd correlation(const Eigen::MatrixXd& covariance);
// {"identified": [{name, estimate, stddev, unit}], "eliminated": [{name, rule, explanation, absorbed}], "correlation": rows}.
json parameters_json(const Robot& robot, const CalibrationResult& r, const Eigen::MatrixXd& corr);
// The tables of the identified parameters ({name, estimate, stddev, unit, held_by_prior?, in_tree?, true?}), then why the
// others are not ({name, rule, explanation, absorbed, in_tree?}): parameters_json's, or a calibration result's.
// `choice`: the parameter level's sentence (choice_summary), empty for none.
std::string html_parameters(const json& identified, const json& eliminated, const std::string& choice = "");
// The joint terms' section (joint_terms_json), or "" without terms.
std::string html_terms(const json& terms, const std::string& unit);
// DIR/correlation.dat, and DIR/correlation.png drawn from it (false when gnuplot could not).
void write_correlation_data(const fs::path& dir, const Eigen::MatrixXd& corr);
bool draw_correlation(const fs::path& dir, const std::vector<int>& kept);
// Bars (points beyond 120 postures) of one quantity per posture for several
// models (series[m][k]: model m at posture k, in `unit`): DIR/NAME.dat and
// DIR/NAME.png (false when gnuplot could not draw it).
bool draw_per_posture(const fs::path& dir, const std::string& name, const std::string& title, const std::string& unit,
                      const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                      const std::string& xlabel = "posture");
// The end of a solve's summary paragraph: the relevance prior's sentence (`rows`: what the rows are, "poses"),
// the solve's status, "</p>", then the notes as a list.
std::string html_prior_and_solve(const json& j, const std::string& rows, const std::vector<std::string>& notes);
// The page up to <body>, with the reports' style.
std::string html_head(const std::string& title);
// The section embedding view.html, saying what it shows.
std::string html_view(const std::string& what);
// The end of every report: DIR/view.html from `view_page` when the build has the
// page (j["view"] then names it), j["notes"], report.json, report.html from
// `html` (given the final JSON), then the stage moved in.
void finish_report(StagedDirectory& staged, json& j, const std::vector<std::string>& notes,
                   const std::function<std::string()>& view_page, const std::function<std::string(const json&)>& html);

}  // namespace kinegen::report::parts
