#include "kinegen/calibration/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/measurement_series.hpp"

namespace kinegen {

namespace {

struct Level {
  std::string name, description;
  CalibrationOptions options;
};

std::string given_description(const CalibrationOptions& o) {
  std::string text = "as given: ";
  if (o.parameters == ParameterLevel::List) {
    std::string names;
    for (const std::string& n : o.parameter_names) names += (names.empty() ? "" : ",") + n;
    text += "the parameters " + names;
  } else {
    text += std::string("the ") + to_string(o.parameters) + " level";
  }
  if (!o.fixed.empty()) {
    std::string names;
    for (const std::string& n : o.fixed) names += (names.empty() ? "" : ",") + n;
    text += ", " + names + " fixed";
  }
  if (o.terms != JointTermSet::None) text += std::string(", joint terms ") + to_string(o.terms);
  return text;
}

// The levels every cross-validation compares, simplest first, and the options
// as given when they ask for more than a level (a list, fixed parameters, joint terms).
std::vector<Level> levels_of(const CalibrationOptions& options, bool points) {
  auto at = [&](ParameterLevel level) {
    CalibrationOptions o = options;
    o.parameters = level;
    o.parameter_names.clear();
    o.fixed.clear();
    o.terms = JointTermSet::None;
    return o;
  };
  std::vector<Level> out = {
      {"registration", points ? "the tool point (the points absorb the base)" : "the base (or the sensor frames) and the tool point",
       at(ParameterLevel::Registration)},
      {"joint-offsets", "the registration and each joint's zero offset", at(ParameterLevel::JointOffsets)},
      {"geometric", "every identifiable parameter", at(ParameterLevel::Geometric)}};
  if (options.parameters == ParameterLevel::List || !options.fixed.empty() || options.terms != JointTermSet::None) {
    out.push_back({"as-given", given_description(options), options});
  }
  for (Level& level : out) level.options.registration_baseline = false;  // a fold is scored, not written
  return out;
}

// A fold's score, or why the level could not be fitted without that session.
HeldOutScore scored(const std::function<HeldOutScore()>& fold) {
  HeldOutScore s;
  try {
    return fold();
  } catch (const std::invalid_argument& e) {
    s.why = e.what();
  } catch (const CalibrationFailure& e) {
    s.why = e.what();
  }
  s.solved = false;
  s.error.rms = s.error.mean = s.error.p95 = s.error.max = std::numeric_limits<double>::quiet_NaN();
  return s;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// mean_rms, holds and the warnings of one level.
void judge(const SessionCrossValidation& cv, LevelScores& level, std::vector<std::string>& warnings) {
  const std::size_t n = cv.sessions.size();
  std::size_t fitted = 0;
  double sum = 0;
  std::string worse, unfitted, why;
  for (std::size_t s = 0; s < n; ++s) {
    const HeldOutScore& h = level.sessions[s];
    if (!h.solved) {
      unfitted += (unfitted.empty() ? "" : ", ") + cv.sessions[s];
      if (why.empty()) why = h.why;
      continue;
    }
    ++fitted, sum += h.error.rms;
    if (h.error.rms > cv.nominal[s].error.rms) {
      worse += (worse.empty() ? "" : ", ") + cv.sessions[s] + " (RMS " + number(h.error.rms) + " against " +
               number(cv.nominal[s].error.rms) + ")";
    }
  }
  level.mean_rms = fitted ? sum / fitted : std::numeric_limits<double>::quiet_NaN();
  level.holds = 2 * fitted > n && worse.empty();
  if (!unfitted.empty()) {
    warnings.push_back("cross-validation: the " + level.level + " level could not be fitted without session(s) " + unfitted +
                       " (" + std::to_string(n - fitted) + " of " + std::to_string(n) + "; the first: " + why + ")");
  }
  if (!worse.empty()) {
    warnings.push_back("cross-validation: the " + level.level + " level is worse than nominal on held-out session(s) " + worse +
                       ": fitted on the other sessions, it extrapolates worse than the nominal arm");
  }
}

// Every level judged, and the recommendation: the holding levels compared on
// the sessions every one of them was fitted without.
void conclude(SessionCrossValidation& cv, double minimum_gain) {
  std::vector<const LevelScores*> holding;
  for (LevelScores& level : cv.levels) {
    judge(cv, level, cv.warnings);
    if (level.holds) holding.push_back(&level);
  }
  cv.recommended = "nominal";
  double best = std::numeric_limits<double>::infinity();
  for (const LevelScores* level : holding) {
    double sum = 0;
    std::size_t common = 0;
    for (std::size_t s = 0; s < cv.sessions.size(); ++s) {
      bool everywhere = true;
      for (const LevelScores* other : holding) everywhere &= other->sessions[s].solved;
      if (everywhere) sum += level->sessions[s].error.rms, ++common;
    }
    const double mean = common ? sum / common : std::numeric_limits<double>::infinity();
    if (cv.recommended == "nominal" || mean < best * (1 - minimum_gain)) cv.recommended = level->level, best = mean;
  }
  cv.rule =
      "a level holds when it was fitted without more than half of the sessions and its held-out RMS is at or below the "
      "nominal arm's on every session it was fitted without; the recommended level is the holding one with the lowest mean "
      "held-out RMS (each session counting once, over the sessions every holding level was fitted without), a level later "
      "in the list replacing an earlier one only when it lowers that mean by at least " +
      number(100 * minimum_gain) + " %; when none holds, nominal (no calibration)";
  if (cv.recommended == "nominal") {
    cv.warnings.push_back(
        "cross-validation: no level holds (fitted without most sessions and at or below nominal on each); the nominal arm "
        "extrapolates best");
  }
}

void check_options(const CalibrationOptions& options, CalibrationKind kind, std::size_t sessions) {
  if (std::string why; !options.validate(&why, kind)) throw std::invalid_argument("cross-validate: " + why);
  if (sessions < 2) {
    throw std::invalid_argument(
        "cross-validate: sessions: holding each session out needs 2 sessions or more (several measurement "
        "files, or fixed points at several placements), got " +
        std::to_string(sessions));
  }
}

// The held-out session through a frame registered in closed form on its own rows (validate --frame sensor).
HeldOutScore sensor_score(const Robot& robot, const Eigen::VectorXd& eps, const JointTerms& terms, const Measurements& held) {
  HeldOutScore s;
  s.error = position_errors(robot, eps, to_world(held, register_series(robot, eps, held, terms)), terms);
  return s;
}

// The arm fitted on `training` with `o` and scored on `held`: in the world
// frame, or each session in its own sensor frame (the held-out one's frame
// registered with the arm fitted without its rows).
HeldOutScore session_fold(const Robot& robot, const std::vector<Measurements>& training, const Measurements& held,
                          const CalibrationOptions& o, bool sensor) {
  if (sensor) {
    const SeriesCalibration c = calibrate_with_sensor_frames(robot, training, o);
    return sensor_score(robot, c.arm.errors, c.arm.joint_terms, held);
  }
  const CalibrationResult r = calibrate(robot, joined_series(training), o);
  HeldOutScore s;
  s.error = position_errors(robot, r.errors, held, r.joint_terms);
  return s;
}

}  // namespace

namespace {

std::size_t rows_of(const Measurements& m) { return m.size(); }
std::size_t rows_of(const std::vector<Measurements>& points) {
  std::size_t rows = 0;
  for (const Measurements& m : points) rows += m.size();
  return rows;
}

// Each of `sessions` held out in turn: the nominal arm scored on it (`nominal`),
// every level fitted on the others and scored on it (`fold(training, held, options)`).
template <class Session, class Nominal, class Fold>
SessionCrossValidation held_out_in_turn(const std::vector<Session>& sessions, const std::vector<std::string>& names,
                                        const CalibrationOptions& options, SessionFrame frame, const Nominal& nominal,
                                        const Fold& fold) {
  const bool sensor = frame == SessionFrame::Sensor;
  check_options(options, sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument, sessions.size());
  if (names.size() != sessions.size()) throw std::invalid_argument("cross-validate: one name per session is needed");
  SessionCrossValidation cv;
  cv.what = "position error";
  cv.sessions = names;
  for (const Session& held : sessions) {
    cv.rows.push_back(rows_of(held));
    cv.nominal.push_back(scored([&] { return nominal(held); }));
  }
  for (const Level& level : levels_of(options, false)) {
    LevelScores scores{level.name, level.description, {}, 0, false};
    for (std::size_t s = 0; s < sessions.size(); ++s) {
      std::vector<Session> training;
      for (std::size_t t = 0; t < sessions.size(); ++t) {
        if (t != s) training.push_back(sessions[t]);
      }
      scores.sessions.push_back(scored([&] { return fold(training, sessions[s], level.options); }));
    }
    cv.levels.push_back(scores);
  }
  conclude(cv, options.minimum_gain);
  return cv;
}

}  // namespace

SessionCrossValidation cross_validate_sessions(const Robot& robot, const std::vector<Measurements>& sessions,
                                               const std::vector<std::string>& names, const CalibrationOptions& options,
                                               SessionFrame frame) {
  const bool sensor = frame == SessionFrame::Sensor;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  return held_out_in_turn(
      sessions, names, options, frame,
      [&](const Measurements& held) {
        return sensor ? sensor_score(robot, zero, {}, held) : HeldOutScore{true, "", position_errors(robot, zero, held)};
      },
      [&](const std::vector<Measurements>& training, const Measurements& held, const CalibrationOptions& o) {
        return session_fold(robot, training, held, o, sensor);
      });
}

namespace {

// Session `held` (one Measurements per point) scored for the arm with errors
// `arm` and the points at `offsets`; in a sensor's frame through a frame
// registered on its rows (`sensor`), or through `frame` when given.
HeldOutScore tool_point_score(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Eigen::Vector3d>& offsets,
                              const std::vector<Measurements>& held, bool sensor, const Eigen::Isometry3d* frame = nullptr) {
  const Eigen::Isometry3d world_from_sensor = frame    ? *frame
                                              : sensor ? register_tool_points(robot, arm, held, offsets)
                                                       : Eigen::Isometry3d::Identity();
  std::vector<Measurements> world;
  for (const Measurements& m : held) world.push_back(to_world(m, world_from_sensor));
  const PointScores scores = score_tool_points(robot, arm, world, offsets);
  HeldOutScore s;
  s.error = scores.all;
  s.points = scores.points;
  return s;
}

}  // namespace

SessionCrossValidation cross_validate_point_sessions(const Robot& robot, const std::vector<std::vector<Measurements>>& sessions,
                                                     const std::vector<std::string>& names, const CalibrationOptions& options,
                                                     SessionFrame frame) {
  const bool sensor = frame == SessionFrame::Sensor;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  using Points = std::vector<Measurements>;
  return held_out_in_turn(
      sessions, names, options, frame,
      [&](const Points& held) {
        const PointFit fit = fit_tool_points(robot, zero, {held}, sensor);
        return tool_point_score(robot, zero, fit.offsets, held, sensor, &fit.world_from_sensor[0]);
      },
      [&](const std::vector<Points>& training, const Points& held, const CalibrationOptions& o) {
        const ToolPointsCalibration c = calibrate_tool_points(robot, training, sensor, o);
        std::vector<Eigen::Vector3d> offsets;
        for (const ToolPoint& p : c.points) offsets.push_back(p.offset);
        return tool_point_score(robot, c.arm.errors, offsets, held, sensor);
      });
}

std::vector<std::vector<int>> point_placements(const PointContacts& contacts, const std::vector<KnownDistance>& distances) {
  const int n = static_cast<int>(contacts.names.size());
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  std::function<int(int)> find = [&](int p) { return root[p] == p ? p : root[p] = find(root[p]); };
  for (const KnownDistance& d : distances) {
    const int a = contacts.find(d.a), b = contacts.find(d.b);
    if (a >= 0 && b >= 0) root[find(a)] = find(b);
  }
  std::vector<std::vector<int>> out;
  std::vector<int> group_of(n, -1);
  for (int p = 0; p < n; ++p) {
    const int r = find(p);
    if (group_of[r] < 0) group_of[r] = static_cast<int>(out.size()), out.emplace_back();
    out[group_of[r]].push_back(p);
  }
  return out;
}

namespace {

// The contacts at `points` (renumbered in that order) and the distances between two of them.
std::pair<PointContacts, std::vector<KnownDistance>> restricted(const PointContacts& c, const std::vector<KnownDistance>& distances,
                                                                const std::vector<int>& points) {
  PointContacts out;
  out.path = c.path;
  std::vector<int> index(c.names.size(), -1);
  for (int p : points) index[p] = static_cast<int>(out.names.size()), out.names.push_back(c.names[p]);
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (index[c.point[k]] < 0) continue;
    out.q.push_back(c.q[k]);
    out.point.push_back(index[c.point[k]]);
    out.line.push_back(c.line[k]);
  }
  std::vector<KnownDistance> kept;
  for (const KnownDistance& d : distances) {
    if (out.find(d.a) >= 0 && out.find(d.b) >= 0) kept.push_back(d);
  }
  return {out, kept};
}

// The spread of the held-out rows about each point's mean, and the error of its distances.
HeldOutScore point_score(const Robot& robot, const Eigen::VectorXd& eps, const JointTerms& terms, const PointContacts& held,
                         const std::vector<KnownDistance>& distances) {
  const PointEvaluation e = evaluate_points(robot, eps, held, distances, terms);
  Measurements at_means;
  at_means.q = held.q;
  for (int p : held.point) at_means.position.push_back(e.points[p].mean);
  HeldOutScore s;
  s.error = position_errors(robot, eps, at_means, terms);
  if (!e.distances.empty()) {
    double squares = 0;
    for (const DistanceError& d : e.distances) squares += d.error * d.error;
    s.distance_error = std::sqrt(squares / e.distances.size());
  }
  return s;
}

}  // namespace

SessionCrossValidation cross_validate_placements(const Robot& robot, const PointContacts& contacts,
                                                 const std::vector<KnownDistance>& distances, const CalibrationOptions& options) {
  const std::vector<std::vector<int>> placements = point_placements(contacts, distances);
  check_options(options, CalibrationKind::FixedPoints, placements.size());
  SessionCrossValidation cv;
  cv.what = "spread about each point's mean";
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  std::vector<std::pair<PointContacts, std::vector<KnownDistance>>> held, training;
  for (const std::vector<int>& placement : placements) {
    std::vector<int> others;
    for (int p = 0; p < static_cast<int>(contacts.names.size()); ++p) {
      if (std::find(placement.begin(), placement.end(), p) == placement.end()) others.push_back(p);
    }
    held.push_back(restricted(contacts, distances, placement));
    training.push_back(restricted(contacts, distances, others));
    std::string name;
    for (const std::string& n : held.back().first.names) name += (name.empty() ? "" : "+") + n;
    cv.sessions.push_back(name);
    cv.rows.push_back(held.back().first.size());
    cv.nominal.push_back(point_score(robot, zero, {}, held.back().first, held.back().second));
  }
  for (const Level& level : levels_of(options, true)) {
    LevelScores scores{level.name, level.description, {}, 0, false};
    for (std::size_t s = 0; s < placements.size(); ++s) {
      scores.sessions.push_back(scored([&] {
        const PointCalibration c = calibrate_with_fixed_points(robot, training[s].first, training[s].second, level.options);
        return point_score(robot, c.arm.errors, c.arm.joint_terms, held[s].first, held[s].second);
      }));
    }
    cv.levels.push_back(scores);
  }
  conclude(cv, options.minimum_gain);
  return cv;
}

LossSelection choose_loss_by_sessions(const Robot& robot, const std::vector<Measurements>& sessions,
                                      const std::vector<std::string>& names, const CalibrationOptions& options, SessionFrame frame) {
  const bool sensor = frame == SessionFrame::Sensor;
  if (sessions.size() < 2 || names.size() != sessions.size()) {
    throw std::invalid_argument("loss: auto holds each session out in turn: it needs 2 measurement files or more, got " +
                                std::to_string(sessions.size()));
  }
  LossSelection out;
  out.sessions = names;
  double best = std::numeric_limits<double>::infinity();
  for (const RobustLoss loss : {RobustLoss::None, RobustLoss::Huber, RobustLoss::Cauchy}) {
    CalibrationOptions o = options;
    o.loss = loss;
    o.registration_baseline = false;  // a fold is scored, not written
    if (std::string why; !o.validate(&why, sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument))
      throw std::invalid_argument("loss: auto: " + why);
    LossCandidate c{loss, {}, 0, false};
    double sum = 0;
    for (std::size_t s = 0; s < sessions.size(); ++s) {
      std::vector<Measurements> training;
      for (std::size_t t = 0; t < sessions.size(); ++t) {
        if (t != s) training.push_back(sessions[t]);
      }
      c.sessions.push_back(scored([&] { return session_fold(robot, training, sessions[s], o, sensor); }));
      sum += c.sessions.back().solved ? c.sessions.back().error.rms : std::numeric_limits<double>::quiet_NaN();
    }
    c.mean_rms = sum / static_cast<double>(sessions.size());
    const double needed = loss == RobustLoss::None ? best : (out.chosen == RobustLoss::None ? 1 - options.minimum_gain : 1) * best;
    if (std::isfinite(c.mean_rms) && (best == std::numeric_limits<double>::infinity() || c.mean_rms < needed)) {
      out.chosen = loss, best = c.mean_rms;
    }
    out.candidates.push_back(c);
  }
  if (!std::isfinite(best)) {
    std::string why;
    for (const HeldOutScore& s : out.candidates.front().sessions) {
      if (!s.solved && why.empty()) why = s.why;
    }
    throw CalibrationFailure("loss: auto: no loss could be fitted with every session held out in turn (" + why +
                             "): no calibration");
  }
  for (LossCandidate& c : out.candidates) c.chosen = c.loss == out.chosen;
  out.rule =
      "each session held out in turn, every loss fitted on the others; the lowest mean held-out RMS of the losses "
      "fitted on every fold, a robust loss replacing none only when it lowers that mean by at least " +
      number(100 * options.minimum_gain) + " %";
  return out;
}

}  // namespace kinegen
