// A simulated measurement campaign as `kinegen simulate` runs it: the true arm
// (errors drawn, or a given robot file's errors and joint terms), the
// configurations (random inside the limits, a file's, or a loop's postures),
// the measurements with noise and outliers (or several markers per pose), and
// the files: the measurements in the format calibrate reads (a measurement
// CSV, a CSV of several points per pose, a loop's target poses) and the true
// arm as a robot file. Both outputs are checked writable before either is
// written. What it did as JSON and text.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/report/run_output.hpp"

namespace kinegen::report {

// Postures drawn by the caller (a loop's, where its camera sees the target), and what their draw refused.
struct DrawnPostures {
  std::vector<Eigen::VectorXd> q;
  nlohmann::ordered_json view;  // what the view limits refused (JSON), or null
  std::string text;             // the same in words ("": nothing to say)
  std::vector<std::string> warnings;
};

// simulate --loop's postures of `view`'s loop: a postures file's (`configurations`;
// a warning counts the rows outside the view limits), else `count` random ones
// where the camera sees the target or, `anywhere`, inside the joint limits alone.
DrawnPostures draw_loop_postures(const LoopView& view, const TreeModel& tree, const TreeChain& loop,
                                 const std::string& configurations, int count, bool anywhere, std::mt19937_64& rng);

struct CampaignSimulation {
  // The true arm's robot file (its errors and joint terms; a calibrated URDF's geometry), or none: errors drawn.
  const ChainModel* true_arm = nullptr;
  std::string truth_out, out;                   // the true arm's robot file ("": none) and the measurements
  std::vector<Eigen::VectorXd> configurations;  // given configurations, or none: `poses` random ones
  int poses = 100;
  double translation_error = -1, rotation_error = 0.15 * M_PI / 180;  // the drawn errors' sigmas (< 0: 5e-4 x reach)
  double compliance = 0;                                              // the true arm sags: every joint's compliance
  SimulationOptions options;  // kind, noise, rotation noise, outliers (outlier_size < 0: 10 x noise)
  std::uint64_t seed = 1;
  std::vector<Eigen::Vector3d> markers;  // several points per pose on the last link, or none
  double hidden = 0;                     // with markers: the fraction of rows that miss each
  // A loop's postures (simulate --loop), drawn after the true errors; empty: none.
  std::function<DrawnPostures(std::mt19937_64&)> draw_postures;
};

RunOutput simulate_campaign(const Robot& robot, const CampaignSimulation& in);

// simulate --marker: the CSV of several points per pose on the arm with errors
// `truth` (q1..qn, then x1,y1,z1, x2,y2,z2, ...; a hidden point's cells empty,
// with probability `hidden`, at least one seen per row), for a format
// `positions: [[x1, y1, z1], ...]`; the markers in the last link's frame.
std::string simulated_markers_csv(const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::VectorXd>& qs,
                                  const std::vector<Eigen::Vector3d>& markers, double noise, double hidden, std::mt19937_64& rng);

}  // namespace kinegen::report
