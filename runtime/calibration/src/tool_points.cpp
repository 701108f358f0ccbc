#include "kinegen/calibration/tool_points.hpp"

#include <optional>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "arm_problem.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/free_frames.hpp"
#include "kinegen/io/measurement_series.hpp"
#include "residuals.hpp"

namespace kinegen {

namespace {

using namespace calibration_detail;

int tool_frame(const ChainModel& model) { return model.dof(); }

// The world-frame rows of series s through its frame.
Measurements in_world(const Measurements& m, const Eigen::Isometry3d& world_from_sensor) {
  return to_world(m, world_from_sensor);
}

// Point p's offset by linear least squares for the arm `arm` (rows in the world frame):
// the measured point = W_n(q) o, W_n the arm's frame n.
Eigen::Vector3d fitted_offset(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Measurements>& rows) {
  const ChainModel& model = robot.model();
  const Eigen::VectorXd eps = point_errors(model, arm, model.tool.translation());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const Measurements& m : rows) {
    for (std::size_t k = 0; k < m.size(); ++k, ++count) {
      const Eigen::Isometry3d Wn = robot.fk_errors(m.q[k], eps) * model.tool.inverse();
      sum += Wn.inverse() * m.position[k];  // W_n is rigid: the least-squares o is the mean of W_n^-1 x
    }
  }
  return count ? Eigen::Vector3d(sum / static_cast<double>(count)) : model.tool.translation();
}

}  // namespace

Eigen::VectorXd point_errors(const ChainModel& model, const Eigen::VectorXd& arm, const Eigen::Vector3d& offset) {
  Eigen::VectorXd eps = arm.size() ? arm : Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  const int n = kErrorsPerFrame * tool_frame(model);
  eps.segment(n, kErrorsPerFrame).setZero();
  eps.segment(n, 3) = offset - model.tool.translation();
  return eps;
}

PointFit fit_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const PointSeries& series, bool sensor) {
  const ChainModel& model = robot.model();
  const std::size_t points = series.empty() ? 0 : series.front().size();
  PointFit fit;
  fit.offsets.assign(points, model.tool.translation());
  fit.world_from_sensor.assign(series.size(), Eigen::Isometry3d::Identity());
  for (int round = 0; round < (sensor ? 20 : 1); ++round) {
    for (std::size_t s = 0; sensor && s < series.size(); ++s) {
      std::vector<Eigen::Vector3d> world, measured;
      for (std::size_t p = 0; p < points; ++p) {
        const Eigen::VectorXd eps = point_errors(model, arm, fit.offsets[p]);
        for (std::size_t k = 0; k < series[s][p].size(); ++k) {
          world.push_back(robot.fk_errors(series[s][p].q[k], eps).translation());
          measured.push_back(series[s][p].position[k]);
        }
      }
      fit.world_from_sensor[s] = register_points(world, measured);
    }
    for (std::size_t p = 0; p < points; ++p) {
      std::vector<Measurements> rows;
      for (std::size_t s = 0; s < series.size(); ++s) rows.push_back(in_world(series[s][p], fit.world_from_sensor[s]));
      fit.offsets[p] = fitted_offset(robot, arm, rows);
    }
  }
  return fit;
}

namespace {

// The series' rows of point p through the fit's frames, their position RMS.
double point_rms(const Robot& robot, const Eigen::VectorXd& eps, const PointSeries& series, std::size_t p,
                 const std::vector<Eigen::Isometry3d>& frames) {
  double sum = 0;
  std::size_t rows = 0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Measurements world = in_world(series[s][p], frames[s]);
    for (std::size_t k = 0; k < world.size(); ++k, ++rows) {
      sum += (robot.fk_errors(world.q[k], eps).translation() - world.position[k]).squaredNorm();
    }
  }
  return rows ? std::sqrt(sum / static_cast<double>(rows)) : 0;
}

// The stacked scaled Jacobian of every row: the frames' columns (sensor: E_0's, a rigid motion of the
// series), the offsets', then the arm candidates'.
Eigen::MatrixXd data_columns(const Robot& robot, const PointSeries& series, const std::vector<int>& candidates, bool sensor,
                             const PointFit& start) {
  const ChainModel& model = robot.model();
  const std::size_t S = series.size(), P = start.offsets.size();
  const int frames = sensor ? 6 * static_cast<int>(S) : 0, offsets = 3 * static_cast<int>(P);
  const int n = kErrorsPerFrame * tool_frame(model);
  std::vector<int> columns = {0, 1, 2, 3, 4, 5, n, n + 1, n + 2};
  columns.insert(columns.end(), candidates.begin(), candidates.end());
  std::vector<Eigen::MatrixXd> blocks;
  for (std::size_t s = 0; s < S; ++s) {
    for (std::size_t p = 0; p < P; ++p) {
      const Eigen::VectorXd eps = point_errors(model, Eigen::VectorXd(), start.offsets[p]);
      for (const Eigen::VectorXd& q : series[s][p].q) {
        Eigen::MatrixXd J = residual_jacobian(robot, Measurement::Position, q, eps, columns);
        for (std::size_t c = 0; c < columns.size(); ++c) {
          if (is_rotation_parameter(columns[c])) J.col(c) /= model.reach();
        }
        Eigen::MatrixXd row = Eigen::MatrixXd::Zero(3, frames + offsets + static_cast<int>(candidates.size()));
        if (sensor) row.middleCols(6 * s, 6) = J.leftCols(6);
        row.middleCols(frames + 3 * p, 3) = J.middleCols(6, 3);
        row.rightCols(candidates.size()) = J.rightCols(candidates.size());
        blocks.push_back(row);
      }
    }
  }
  Eigen::MatrixXd A(3 * static_cast<Eigen::Index>(blocks.size()), frames + offsets + static_cast<int>(candidates.size()));
  for (std::size_t b = 0; b < blocks.size(); ++b) A.middleRows(3 * b, 3) = blocks[b];
  return A;
}

int rank_of(const Eigen::MatrixXd& A, const std::vector<int>& columns) {
  Eigen::MatrixXd S(A.rows(), columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) S.col(i) = A.col(columns[i]);
  return linalg::PivotedQr(S, 1e-9).rank();
}

// The arm's identifiable errors for these points: a pose measurement's of the
// chosen set, less E_n (the offsets) and E_0 (sensor frames) and what they absorb,
// less what the rows leave undetermined (kept while each raises the rank of the stacked columns).
std::vector<int> arm_unknowns(const Robot& robot, const PointSeries& series, bool sensor, const PointFit& start,
                              const ParameterChoice& choice, IdentifiabilityReport& report) {
  const ChainModel& model = robot.model();
  report = analyze_identifiability(model, Measurement::Pose);
  apply_choice(model, report, choice);  // the level or list asked for (registration: E_0 alone; the offsets are E_n)
  std::vector<FreeFrame> free = {{tool_frame(model), "tool-points", "the points' own offsets on the last link take E_n's place"}};
  if (sensor) free.push_back({0, "sensor-frame", "the base error E_0 is absorbed by the sensor frames"});
  std::vector<int> candidates = kept_with_free_frames(model, report, free,
                                                      "a rigid motion of the last link (or of the sensor frame) has "
                                                      "the same effect");
  const Eigen::MatrixXd A = data_columns(robot, series, candidates, sensor, start);
  const int fixed = static_cast<int>(A.cols() - candidates.size());
  std::vector<int> columns;
  for (int c = 0; c < fixed; ++c) columns.push_back(c);
  const int base_rank = rank_of(A, columns);
  if (base_rank < fixed)
    throw std::invalid_argument("these rows do not determine every point's offset (or sensor frame): use more varied poses");
  int rank = base_rank;
  std::vector<int> kept;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    columns.push_back(fixed + static_cast<int>(i));
    const int grown = rank_of(A, columns);
    if (grown > rank) {
      rank = grown;
      kept.push_back(candidates[i]);
      continue;
    }
    columns.pop_back();
    ErrorParameter& e = report.parameters[candidates[i]];
    e.kept = false;
    e.rule = "tool-points";
    e.explanation = "these points and rows do not determine it (one point, points on one line, or poses that do not excite it)";
  }
  report.kept = kept;
  return kept;
}

}  // namespace

namespace {

// The problem's series, point by point within each series, and their chains:
// the geometric unknowns are the arm's `kept`, then three per point (its E_n
// translation; no other point's chain has it).
struct PointProblem {
  std::vector<Measurements> series;
  std::vector<int> unknowns;  // the arm's kept, then placeholders for the offsets
  std::vector<SeriesChain> chains;
};

PointProblem point_problem(const Robot& robot, const PointSeries& series, const std::vector<int>& kept) {
  PointProblem out;
  const std::size_t P = series.front().size();
  const int n = kErrorsPerFrame * tool_frame(robot.model());
  out.unknowns = kept;
  for (std::size_t p = 0; p < P; ++p) out.unknowns.insert(out.unknowns.end(), {n, n + 1, n + 2});
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (std::size_t p = 0; p < P; ++p) {
      out.series.push_back(series[s][p]);
      SeriesChain c{&robot, kept, static_cast<int>(s)};
      for (std::size_t o = 0; o < P; ++o) {
        for (int i = 0; i < 3; ++i) c.kept.push_back(o == p ? n + i : -1);
      }
      out.chains.push_back(c);
    }
  }
  return out;
}

void check_series(const Robot& robot, const PointSeries& series, const CalibrationOptions& options, bool sensor) {
  if (std::string why; !options.validate(&why, sensor ? CalibrationKind::SensorFrames : CalibrationKind::Instrument)) {
    throw std::invalid_argument("tool points: " + why);
  }
  if (options.method != CalibrationMethod::LevenbergMarquardt || options.loss != RobustLoss::None ||
      options.terms != JointTermSet::None) {
    throw std::invalid_argument(
        "tool points: several points per pose take Levenberg-Marquardt without a robust loss or joint terms");
  }
  if (series.empty() || series.front().empty()) throw std::invalid_argument("tool points: no series or no points");
  for (std::size_t s = 0; s < series.size(); ++s) {
    if (series[s].size() != series.front().size())
      throw std::invalid_argument("tool points: every series must have the same points");
    for (std::size_t p = 0; p < series[s].size(); ++p) {
      const Measurements& m = series[s][p];
      if (m.kind != Measurement::Position) throw std::invalid_argument("tool points: the points are positions");
      if (const std::string why = measurements_problem(robot.model(), m); !why.empty()) {
        throw std::invalid_argument("tool points: series " + std::to_string(s + 1) + " point " + std::to_string(p + 1) + ": " + why);
      }
    }
  }
}

// Each point's rows with every coordinate's sigma its level (PoseWeights::Estimated), all relative to one reference.
PointSeries weighted(const PointSeries& series, const std::vector<double>& levels) {
  PointSeries out = series;
  double squares = 0;
  for (double l : levels) squares += l * l;
  const double reference = std::sqrt(squares / static_cast<double>(levels.size()));
  for (auto& s : out) {
    for (std::size_t p = 0; p < s.size(); ++p) {
      s[p].position_sigma.assign(s[p].size(), Eigen::Vector3d::Constant(levels[p]));
      s[p].sigma_reference = reference;
    }
  }
  return out;
}

ToolPointsCalibration solve_points(const Robot& robot, const PointSeries& series, bool sensor, const CalibrationOptions& options) {
  const ChainModel& model = robot.model();
  const std::size_t P = series.front().size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  const PointFit start = fit_tool_points(robot, zero, series, sensor);
  ToolPointsCalibration out;
  out.arm.identifiability = chosen_analysis(
      model, Measurement::Pose, options,
      [&](const ParameterChoice& choice) {
        IdentifiabilityReport report;
        arm_unknowns(robot, series, sensor, start, choice, report);
        return report;
      },
      out.arm);
  const std::vector<int> kept = out.arm.identifiability.kept;
  PointProblem pp = point_problem(robot, series, kept);
  std::size_t rows = 0;
  for (const Measurements& m : pp.series) rows += m.size();
  const std::size_t unknowns = pp.unknowns.size() + (sensor ? 6 * series.size() : 0);
  if (3 * rows < unknowns) {
    throw std::invalid_argument("tool points: " + std::to_string(rows) + " point measurements give " + std::to_string(3 * rows) +
                                " equations, fewer than the " + std::to_string(unknowns) + " unknowns");
  }
  ArmProblem problem{pp.series, pp.unknowns, {}, sensor, false, {}};
  problem.chains = pp.chains;
  ArmSolution x;
  x.geometric = Eigen::VectorXd::Zero(pp.unknowns.size());
  for (std::size_t p = 0; p < P; ++p) x.geometric.segment(kept.size() + 3 * p, 3) = start.offsets[p] - model.tool.translation();
  for (std::size_t s = 0; sensor && s < series.size(); ++s) x.frames.push_back(frame_parameters(start.world_from_sensor[s]));
  x = solve_arm(robot, problem, x, std::max(options.max_iterations, 100), true);
  note_termination(x.termination, x.message, out.arm);
  out.arm.iterations = x.iterations;
  out.arm.sigma = x.sigma;
  out.arm.errors = expand_kept(x.geometric.data(), kept, model.dof());
  out.arm.stddev = Eigen::VectorXd::Zero(out.arm.errors.size());
  out.arm.covariance = x.covariance.topLeftCorner(kept.size(), kept.size());
  for (std::size_t c = 0; c < kept.size(); ++c) out.arm.stddev[kept[c]] = std::sqrt(x.covariance(c, c));
  warn_poorly_observable(x, kept, out.arm);
  std::vector<Eigen::Isometry3d> frames(series.size(), Eigen::Isometry3d::Identity());
  for (std::size_t s = 0; sensor && s < series.size(); ++s) frames[s] = frame_isometry(x.frames[s]);
  double before = 0, after = 0;
  for (std::size_t p = 0; p < P; ++p) {
    ToolPoint t;
    const std::size_t at = kept.size() + 3 * p;
    t.offset = model.tool.translation() + x.geometric.segment<3>(at);
    for (int i = 0; i < 3; ++i) t.stddev[i] = std::sqrt(x.covariance(at + i, at + i));
    for (const auto& s : series) t.rows += s[p].size();
    t.rms_before = point_rms(robot, point_errors(model, zero, start.offsets[p]), series, p, start.world_from_sensor);
    t.rms_after = point_rms(robot, point_errors(model, out.arm.errors, t.offset), series, p, frames);
    before += t.rms_before * t.rms_before * t.rows;
    after += t.rms_after * t.rms_after * t.rows;
    out.points.push_back(t);
  }
  out.arm.rms_before = std::sqrt(before / rows);
  out.arm.rms_after = std::sqrt(after / rows);
  if (!std::isfinite(out.arm.rms_after))
    throw CalibrationFailure("the Levenberg-Marquardt solve ended with a residual that is not finite: no calibration");
  for (std::size_t s = 0; sensor && s < series.size(); ++s) {
    SensorFrame f;
    f.world_from_sensor = frames[s];
    double sum = 0;
    for (std::size_t p = 0; p < P; ++p) {
      const double r = point_rms(robot, point_errors(model, out.arm.errors, out.points[p].offset), {series[s]}, p, {frames[s]});
      sum += r * r * series[s][p].size();
      f.rows += series[s][p].size();
    }
    f.rms_after = std::sqrt(sum / std::max<std::size_t>(f.rows, 1));
    for (int i = 0; i < 6; ++i) {
      const std::size_t c = pp.unknowns.size() + 6 * s + i;
      f.stddev[i] = std::sqrt(x.covariance(c, c));
    }
    out.frames.push_back(f);
  }
  return out;
}

}  // namespace

PointScores score_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Measurements>& world,
                              const std::vector<Eigen::Vector3d>& offsets) {
  PointScores out;
  std::vector<Measurements> moved;  // point p's rows moved so that point 0's errors give point p's distances
  const Eigen::VectorXd eps_0 = point_errors(robot.model(), arm, offsets[0]);
  for (std::size_t p = 0; p < world.size(); ++p) {
    const Eigen::VectorXd eps = point_errors(robot.model(), arm, offsets[p]);
    out.points.push_back(position_errors(robot, eps, world[p]));
    Measurements m = world[p];
    for (std::size_t k = 0; k < m.size(); ++k) {
      m.position[k] += robot.fk_errors(m.q[k], eps_0).translation() - robot.fk_errors(m.q[k], eps).translation();
    }
    moved.push_back(m);
  }
  out.all = position_errors(robot, eps_0, joined_series(moved));
  return out;
}

Eigen::Isometry3d register_tool_points(const Robot& robot, const Eigen::VectorXd& arm, const std::vector<Measurements>& rows,
                                       const std::vector<Eigen::Vector3d>& offsets) {
  std::vector<Eigen::Vector3d> world, measured;
  for (std::size_t p = 0; p < offsets.size(); ++p) {
    const Eigen::VectorXd eps = point_errors(robot.model(), arm, offsets[p]);
    for (std::size_t k = 0; k < rows[p].size(); ++k) {
      world.push_back(robot.fk_errors(rows[p].q[k], eps).translation());
      measured.push_back(rows[p].position[k]);
    }
  }
  return register_points(world, measured);
}

namespace {

ToolPointsCalibration weighted_points(const Robot& robot, const PointSeries& series, bool sensor,
                                      const CalibrationOptions& options) {
  if (options.pose_weights != PoseWeights::Estimated) return solve_points(robot, series, sensor, options);
  for (const auto& s : series) {
    for (const Measurements& m : s) {
      if (!m.position_sigma.empty())
        throw std::invalid_argument("pose_weights: estimated is for rows without standard deviations");
    }
  }
  // Variance components: each point's rows weighted by its own residual level until the levels settle (1 %).
  const std::size_t P = series.front().size();
  ToolPointsCalibration c = solve_points(robot, series, sensor, options);
  std::vector<double> levels(P);
  for (int solve = 0; solve < 6; ++solve) {
    std::vector<double> next(P);
    for (std::size_t p = 0; p < P; ++p) next[p] = c.points[p].rms_after / std::sqrt(3.0);
    if (*std::min_element(next.begin(), next.end()) <= 1e-12 * robot.model().reach()) return c;  // exact data: nothing to weigh
    bool settled = solve > 0;
    for (std::size_t p = 0; p < P; ++p)
      settled = settled && std::abs(next[p] / next[0] - levels[p] / levels[0]) <= 0.01 * levels[p] / levels[0];
    levels = next;
    if (settled) break;
    c = solve_points(robot, weighted(series, levels), sensor, options);
  }
  for (std::size_t p = 0; p < P; ++p) c.points[p].estimated_sigma = levels[p];
  return c;
}

}  // namespace

ToolPointsCalibration calibrate_tool_points(const Robot& robot, const PointSeries& series, bool sensor,
                                            const CalibrationOptions& options) {
  check_series(robot, series, options, sensor);
  ToolPointsCalibration c = weighted_points(robot, series, sensor, options);
  if (!options.registration_baseline) return c;
  // The baseline: E_0 (world frame) or the frames, and the points' offsets, alone fitted on the same rows.
  // The calibration stands without it (a warning) if they cannot be fitted alone.
  std::optional<ToolPointsCalibration> baseline;
  std::string why;
  try {
    baseline = is_registration_level(options) ? c : weighted_points(robot, series, sensor, registration_options(options));
  } catch (const std::invalid_argument& e) {
    why = e.what();
  } catch (const CalibrationFailure& e) {
    why = e.what();
  }
  if (!baseline) {
    c.arm.warnings.push_back(
        "no registration baseline (validate's registration row): the points' offsets alone cannot be fitted: " + why);
    return c;
  }
  const ToolPointsCalibration& r = *baseline;
  c.arm.registration = r.arm.errors;
  for (const ToolPoint& t : r.points) c.registration_points.push_back(t.offset);
  for (const SensorFrame& f : r.frames) c.registration_frames.push_back(f.world_from_sensor);
  return c;
}

std::vector<Measurements> simulate_tool_points(const Robot& robot, const Eigen::VectorXd& truth,
                                               const std::vector<Eigen::Vector3d>& offsets,
                                               const std::vector<Eigen::VectorXd>& configurations, double noise, double hidden,
                                               std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Measurements> out(offsets.size());
  const Eigen::Isometry3d to_n = robot.model().tool.inverse();
  for (const Eigen::VectorXd& q : configurations) {
    const Eigen::Isometry3d Wn = robot.fk_errors(q, truth) * to_n;  // the true frame n (E_n included)
    std::vector<bool> seen(offsets.size());
    bool any = false;
    for (std::size_t p = 0; p < offsets.size(); ++p) {
      seen[p] = uniform(rng) >= hidden;
      any = any || seen[p];
    }
    if (!any) seen[std::uniform_int_distribution<std::size_t>(0, offsets.size() - 1)(rng)] = true;
    for (std::size_t p = 0; p < offsets.size(); ++p) {
      if (!seen[p]) continue;
      out[p].q.push_back(q);
      out[p].position.push_back(Wn * offsets[p] + noise * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)));
    }
  }
  return out;
}

}  // namespace kinegen
