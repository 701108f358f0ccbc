// Cross-validation across sessions (calibrate --cross-validate sessions): with
// measurements from several sessions (files, tracker set-ups) or fixed points
// at several placements, each session is held out in turn, every parameter
// level is fitted on the others (registration, joint offsets, geometric, and
// the options as given when they ask for more), and the held-out session is
// scored as validate scores it. A level worse than the nominal arm on any
// held-out session is a warning; the recommended level is the best one that
// holds on every session. Everything is computed from the sessions given: the
// recommendation depends on them alone.
#pragma once

#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/calibration/fixed_points.hpp"

namespace kinegen {

// One model's figures on one held-out session.
struct HeldOutScore {
  bool solved = true;  // false: the level could not be fitted on the other sessions (`why` says why)
  std::string why;
  // Instruments: the held-out position error (in a sensor's frame through a
  // frame registered in closed form on the held-out rows, as validate --frame
  // sensor). Fixed points: each held-out row's distance from its point's mean.
  ErrorStatistics error;
  double distance_error = -1;  // fixed points: RMS error of the held-out known distances (< 0: none)
  // Several points per pose: each point's error (`error` is all of them together), as validate scores them.
  std::vector<ErrorStatistics> points;
};

struct LevelScores {
  std::string level;                   // "registration", "joint-offsets", "geometric" or "as-given"
  std::string description;             // what it identifies, in words
  std::vector<HeldOutScore> sessions;  // one per session, in order
  double mean_rms = 0;  // of the held-out RMS over the sessions it was fitted without, each counting once (NaN: none)
  // Fitted without more than half of the sessions, and at or below nominal's
  // RMS on every session it was fitted without (a fold the calibration refuses,
  // e.g. a known distance its training contacts contradict, is a warning).
  bool holds = false;
};

struct SessionCrossValidation {
  std::string what;  // "position error" or "spread about each point's mean"
  std::vector<std::string> sessions;
  std::vector<std::size_t> rows;
  std::vector<std::string> points;    // several points per pose: each point's name (HeldOutScore::points), or none
  std::vector<HeldOutScore> nominal;  // the nominal arm on each session
  std::vector<LevelScores> levels;
  std::string recommended;  // a level's name, or "nominal" when none holds
  std::string rule;         // how it was chosen, in a sentence
  std::vector<std::string> warnings;
};

// Where the measurements were taken: the robot's world frame, or each
// session in a sensor's own frame (calibrate_with_sensor_frames).
enum class SessionFrame { World, Sensor };

// Holds each of `sessions` (named by `names`) out in turn, fits each level on
// the others with `options` (their method, loss, pose weights; the levels
// without joint terms or fixed parameters, "as-given" with them), and scores
// it. Throws std::invalid_argument "cross-validate: ..." for fewer than 2
// sessions, or names that do not match, or options that do not validate.
SessionCrossValidation cross_validate_sessions(const Robot& robot, const std::vector<Measurements>& sessions,
                                               const std::vector<std::string>& names, const CalibrationOptions& options,
                                               SessionFrame frame);

// The same with several points per pose (a format with `positions`):
// sessions[s][p] the rows of session s that see point p. Each fold fits the
// arm and every point's offset (calibrate_tool_points) on the other sessions;
// the held-out session is scored on each point and all of them together
// (score_tool_points), in a sensor's frame through a frame registered in closed
// form on its rows with the fitted offsets. The nominal arm, as validate scores
// it: with the offsets (and frame) fitted on the held-out rows themselves, since
// the robot file does not know where the points are. Throws as cross_validate_sessions.
SessionCrossValidation cross_validate_point_sessions(const Robot& robot, const std::vector<std::vector<Measurements>>& sessions,
                                                     const std::vector<std::string>& names, const CalibrationOptions& options,
                                                     SessionFrame frame);

// The placements of fixed points: the points a known distance joins (directly
// or through others) are one placement of one tool; a point without a
// distance is a placement of its own. Each a list of point indices, in order.
std::vector<std::vector<int>> point_placements(const PointContacts& contacts, const std::vector<KnownDistance>& distances);

// The same for contacts at fixed points, each placement held out in turn
// (its points and distances): scored by the spread of its rows about each
// point's mean and the error of its known distances, as validate --points.
// Throws std::invalid_argument "cross-validate: ..." for a single placement.
SessionCrossValidation cross_validate_placements(const Robot& robot, const PointContacts& contacts,
                                                 const std::vector<KnownDistance>& distances, const CalibrationOptions& options);

// calibrate --loss auto: the robust loss chosen on the training sessions alone.
// Each session is held out in turn, every loss the CLI offers (none, huber,
// cauchy) is fitted with `options` (Levenberg-Marquardt) on the others and
// scored on it (validate's position error). In the sensor frame every session
// has its own frame: the folds calibrate_with_sensor_frames on the others and
// score the held-out session through a frame registered with the arm fitted
// without its rows (as cross_validate_sessions). The chosen loss has the
// lowest mean held-out RMS of those fitted on every fold, a robust loss
// replacing none only when it lowers that mean by options.minimum_gain (as
// --terms auto: a difference within the noise keeps least squares).
struct LossCandidate {
  RobustLoss loss = RobustLoss::None;
  std::vector<HeldOutScore> sessions;  // one per held-out session
  double mean_rms = 0;                 // NaN when a fold could not be fitted
  bool chosen = false;
};
struct LossSelection {
  std::vector<std::string> sessions;
  std::vector<LossCandidate> candidates;
  RobustLoss chosen = RobustLoss::None;
  std::string rule;
};
// Throws std::invalid_argument "loss: auto ..." for fewer than 2 sessions, names
// that do not match, or options a calibration refuses with a robust loss (options.loss is replaced).
LossSelection choose_loss_by_sessions(const Robot& robot, const std::vector<Measurements>& sessions,
                                      const std::vector<std::string>& names, const CalibrationOptions& options,
                                      SessionFrame frame = SessionFrame::World);

}  // namespace kinegen
