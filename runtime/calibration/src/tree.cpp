#include "kinegen/calibration/tree.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

#include "arm_problem.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/identification/point_identifiability.hpp"
#include "relevance.hpp"
#include "residuals.hpp"

namespace kinegen {

namespace {

using namespace calibration_detail;

// What error frame k of a chain is, as a key several chains can share: a
// joint's placement, the way up, the turn, A's mount; the chain's end is its own.
std::string gap_key(const TreeChain& loop, int k, std::size_t c) {
  const ChainGap& g = loop.gaps[k];
  switch (g.kind) {
    case GapKind::EndA: return g.joint2 >= 0 ? "place " + std::to_string(g.joint2) : "mount a";
    case GapKind::Up: return "up " + std::to_string(g.joint);
    case GapKind::Junction: return "turn " + std::to_string(g.joint) + " " + std::to_string(g.joint2);
    case GapKind::Down: return "place " + std::to_string(g.joint);
    case GapKind::EndB: break;
  }
  return "end " + std::to_string(c);
}

struct Layout {
  std::vector<TreeUnknown> unknowns;
  std::vector<bool> end;                // per unknown: a chain's end (its point on its link)
  std::vector<std::vector<int>> index;  // per chain, per unknown: its error parameter, or -1
};

Layout layout_of(const TreeModel& tree, const std::vector<TreeChain>& chains) {
  Layout l;
  std::map<std::string, int> first;  // key -> its first unknown
  l.index.assign(chains.size(), {});
  for (std::size_t c = 0; c < chains.size(); ++c) {
    for (int k = 0; k <= chains[c].chain.dof(); ++k) {
      const std::string key = gap_key(chains[c], k, c);
      auto [it, added] = first.emplace(key, static_cast<int>(l.unknowns.size()));
      for (int comp = 0; comp < kErrorsPerFrame; ++comp) {
        if (added)
          l.unknowns.push_back({error_parameter_name(comp).substr(0, 5), describe_gap(tree, chains[c], k), {}, false, "", 0, 0});
        if (added) l.end.push_back(chains[c].gaps[k].kind == GapKind::EndB && key.rfind("end ", 0) == 0);
        l.unknowns[it->second + comp].chains.push_back(c);
      }
    }
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    l.index[c].assign(l.unknowns.size(), -1);
    for (int k = 0; k <= chains[c].chain.dof(); ++k) {
      const int at = first.at(gap_key(chains[c], k, c));
      for (int comp = 0; comp < kErrorsPerFrame; ++comp) l.index[c][at + comp] = kErrorsPerFrame * k + comp;
    }
  }
  return l;
}

// What comes before the unknowns' columns: a sensor frame's six (each
// chain's E_0, the base link's frame) or three per fixed point.
int extra_columns(TreeFrame frame, std::size_t points) {
  return frame == TreeFrame::Sensor ? kErrorsPerFrame : frame == TreeFrame::FixedPoints ? 3 * static_cast<int>(points) : 0;
}

// The scaled error Jacobians of every rows entry at its configurations (or 40
// random configurations of its chain), stacked, in the unknowns' columns,
// after the frame's or the points' columns.
Eigen::MatrixXd stacked_columns(const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows, const Layout& l,
                                TreeFrame tree_frame, std::size_t points, bool random) {
  std::mt19937_64 rng(7);
  const bool frame = tree_frame == TreeFrame::Sensor;
  const int extra = extra_columns(tree_frame, points);
  std::vector<Eigen::MatrixXd> blocks;
  for (const ChainRows& r : rows) {
    const ChainModel& model = chains[r.chain].chain;
    const auto robot = numeric_robot(model);
    const int per = r.rows.kind == Measurement::Position ? 3 : 6;
    std::vector<Eigen::VectorXd> qs = r.rows.q;
    if (random) {
      qs.clear();
      for (int i = 0; i < 40; ++i) qs.push_back(random_configuration(model, rng));
    }
    for (const Eigen::VectorXd& q : qs) {
      Eigen::MatrixXd J = robot->error_jacobian(q).topRows(per);
      if (per == 6) J.bottomRows(3) *= model.reach();
      Eigen::MatrixXd out = Eigen::MatrixXd::Zero(per, extra + static_cast<int>(l.unknowns.size()));
      for (int c = 0; c < J.cols(); ++c) {
        if (is_rotation_parameter(c)) J.col(c) /= model.reach();
      }
      if (frame) out.leftCols(kErrorsPerFrame) = J.leftCols(kErrorsPerFrame);
      if (r.point >= 0) out.block(0, 3 * r.point, 3, 3) = -Eigen::Matrix3d::Identity();
      for (std::size_t u = 0; u < l.unknowns.size(); ++u) {
        if (l.index[r.chain][u] >= 0) out.col(extra + static_cast<int>(u)) = J.col(l.index[r.chain][u]);
      }
      blocks.push_back(out);
    }
  }
  Eigen::Index total = 0;
  for (const auto& b : blocks) total += b.rows();
  Eigen::MatrixXd A(total, extra + static_cast<int>(l.unknowns.size()));
  Eigen::Index at = 0;
  for (const auto& b : blocks) A.middleRows(at, b.rows()) = b, at += b.rows();
  return A;
}

// Which unknowns raise the rank of A's columns after its first `extra` (always kept), tried in order: the
// chains' ends first (a point's offset along its last joint's axis is the point's, not the joint's placement).
std::vector<bool> raising(const Eigen::MatrixXd& A, int extra, const std::vector<bool>& end, double tolerance) {
  std::vector<int> columns;
  for (int f = 0; f < extra; ++f) columns.push_back(f);
  auto rank_of = [&](const std::vector<int>& cols) {
    Eigen::MatrixXd S(A.rows(), cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) S.col(i) = A.col(cols[i]);
    return linalg::numeric_rank(S, tolerance);
  };
  int rank = extra > 0 ? rank_of(columns) : 0;
  std::vector<bool> out(end.size(), false);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t u = 0; u < end.size(); ++u) {
      if (end[u] != (pass == 0)) continue;
      columns.push_back(extra + static_cast<int>(u));
      const int grown = rank_of(columns);
      if (grown > rank) rank = grown, out[u] = true;
      else columns.pop_back();
    }
  }
  return out;
}

// A with one more row: a known distance between fixed points 0 and 1 (at `points`), as the chain mode's
// analysis adds one to tell the scale apart (point_identifiability.hpp).
Eigen::MatrixXd with_a_distance(const Eigen::MatrixXd& A, const std::vector<FrameParameters>& points) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(A.rows() + 1, A.cols());
  out.topRows(A.rows()) = A;
  const Eigen::Vector3d u = (points[0].tail<3>() - points[1].tail<3>()).normalized();
  out.block(A.rows(), 0, 1, 3) = u.transpose(), out.block(A.rows(), 3, 1, 3) = -u.transpose();
  return out;
}

// Fixed points without a known distance: the one length the greedy order leaves out for the common scale
// swapped for the one the scale moves most (the null direction's largest component: the longest lever, so that
// its error, held at nominal, scales every length least), when one length is left out for it.
void hold_longest_length(const Eigen::MatrixXd& A, int extra, std::vector<bool>& raises, const std::vector<bool>& with_distance) {
  std::vector<int> columns, left_out;
  std::vector<std::size_t> units;
  for (int f = 0; f < extra; ++f) columns.push_back(f);
  for (std::size_t u = 0; u < raises.size(); ++u) {
    if (!raises[u] && with_distance[u]) left_out.push_back(static_cast<int>(u));
    if (raises[u] || with_distance[u]) columns.push_back(extra + static_cast<int>(u)), units.push_back(u);
  }
  if (left_out.size() != 1) return;
  Eigen::MatrixXd S(A.rows(), columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) S.col(i) = A.col(columns[i]);
  const Eigen::VectorXd v = linalg::smallest_right_singular_vector(S).tail(units.size()).cwiseAbs();
  // The first of the longest (two arms' equal links tie; the noise must not choose between them).
  std::size_t best = 0;
  while (v[static_cast<Eigen::Index>(best)] < 0.9 * v.maxCoeff()) ++best;
  raises[left_out.front()] = true;
  raises[units[best]] = false;
}

// The unknowns that raise the rank, in order, after the frame's or the points' columns; each other one says why.
std::vector<int> identifiable(const Eigen::MatrixXd& A, int extra, const std::vector<FrameParameters>& points, Layout& l) {
  const double tolerance = 1e-9;
  std::vector<bool> raises = raising(A, extra, l.end, tolerance);
  const std::vector<bool> with_distance =
      points.size() >= 2 ? raising(with_a_distance(A, points), extra, l.end, tolerance) : raises;
  if (!points.empty()) hold_longest_length(A, extra, raises, with_distance);
  auto absorbed = [&](std::size_t u) {
    std::vector<int> cols = {0, 1, 2, 3, 4, 5, extra + static_cast<int>(u)};
    Eigen::MatrixXd S(A.rows(), cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) S.col(i) = A.col(cols[i]);
    return linalg::numeric_rank(S, 1e-9) <= 6;
  };
  std::vector<int> kept;
  for (std::size_t u = 0; u < l.unknowns.size(); ++u) {
    TreeUnknown& unknown = l.unknowns[u];
    if (raises[u]) {
      unknown.kept = true;
      kept.push_back(static_cast<int>(u));
      continue;
    }
    unknown.why = A.col(extra + static_cast<int>(u)).norm() < 1e-12 ? "the rows do not see it (no effect on what is measured)"
                  : !points.empty() && with_distance[u]
                      ? "with no known distance between the fixed points, a common scale of the tree's lengths fits unknown "
                        "points as well (one length is held)"
                  : !points.empty() ? "the contacts do not determine it apart from the points and the unknowns kept before it"
                  : extra > 0 && absorbed(u)
                      ? "the instrument's frame absorbs it"
                      : "a combination of the unknowns kept before it (over random configurations of every chain)";
  }
  return kept;
}

// Fixed points: the rows as the rank checks see them (as the chain mode's, point_identifiability.hpp): each
// contact moved to where its nominal chain holds the tool exactly at its point (`points`: where the nominal
// chains put that point's tools on average). At the contacts themselves, which miss their point by the tree's
// errors and the noise, the gauges of unknown points (a common scale of every length and of the points; a
// rotation of everything about the base) are observed by the residuals' size only: kept, they make the
// covariance huge along them, and the solve slides along the scale to the zero-spread solution.
std::vector<ChainRows> held_rows(const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows,
                                 const std::vector<FrameParameters>& points) {
  std::vector<ChainRows> out = rows;
  for (ChainRows& r : out) {
    r.rows.q = held_at(chains[r.chain].chain, points[r.point].tail<3>(), r.rows.q);
    r.rows.position.assign(r.rows.q.size(), points[r.point].tail<3>());
  }
  return out;
}

// The number of fixed points (the largest point index + 1), checking that rows name one exactly with fixed points.
std::size_t check_rows(const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows, TreeFrame frame) {
  if (chains.empty() || rows.empty()) throw std::invalid_argument("tree calibration: no chains or no rows");
  std::size_t points = 0;
  for (const ChainRows& r : rows) {
    if ((frame == TreeFrame::FixedPoints) != (r.point >= 0)) {
      throw std::invalid_argument("tree calibration: fixed-point rows name their point, instrument rows none");
    }
    points = std::max(points, static_cast<std::size_t>(r.point + 1));
  }
  for (const TreeChain& c : chains) {
    if (c.a != chains.front().a) throw std::invalid_argument("tree calibration: every chain must start at the same base link");
  }
  for (const ChainRows& r : rows) {
    if (r.chain >= chains.size())
      throw std::invalid_argument("tree calibration: rows of chain " + std::to_string(r.chain) + ", which is not given");
    Measurements checked = r.rows;  // fixed points: only the joint values count
    if (frame == TreeFrame::FixedPoints) checked.position.assign(r.rows.size(), Eigen::Vector3d::Zero());
    if (const std::string p = measurements_problem(chains[r.chain].chain, checked); !p.empty())
      throw std::invalid_argument("tree calibration: " + p);
  }
  return points;
}

// Each fixed point where the nominal chains put the tools that touch it.
std::vector<FrameParameters> start_points(const std::vector<std::unique_ptr<Robot>>& robots, const std::vector<ChainRows>& rows,
                                          std::size_t points) {
  std::vector<FrameParameters> out(points, FrameParameters::Zero());
  std::vector<double> count(points, 0);
  for (const ChainRows& r : rows) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robots[r.chain]->model().dof()));
    for (const Eigen::VectorXd& q : r.rows.q) out[r.point].tail<3>() += robots[r.chain]->fk_errors(q, zero).translation();
    count[r.point] += static_cast<double>(r.rows.size());
  }
  for (std::size_t p = 0; p < points; ++p) out[p].tail<3>() /= std::max(count[p], 1.0);
  return out;
}

// The instrument's frame in closed form from the nominal chains' tool positions.
FrameParameters start_frame(const std::vector<std::unique_ptr<Robot>>& robots, const std::vector<ChainRows>& rows) {
  std::vector<Eigen::Vector3d> world, sensor;
  for (const ChainRows& r : rows) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robots[r.chain]->model().dof()));
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      world.push_back(robots[r.chain]->fk_errors(r.rows.q[k], zero).translation());
      sensor.push_back(r.rows.position[k]);
    }
  }
  return frame_parameters(register_points(world, sensor));
}

}  // namespace

namespace {

// Equations enough, and rows that excite every kept unknown (with the frame's or points' columns).
void check_excitation(const Eigen::MatrixXd& data, int extra, const std::vector<int>& kept, const Layout& l) {
  if (data.rows() < static_cast<Eigen::Index>(kept.size()) + extra) {
    throw std::invalid_argument("tree calibration: " + std::to_string(data.rows()) + " equations, fewer than the " +
                                std::to_string(kept.size() + extra) + " unknowns");
  }
  std::vector<int> columns;
  for (int f = 0; f < extra; ++f) columns.push_back(f);
  for (int u : kept) columns.push_back(extra + u);
  Eigen::MatrixXd S(data.rows(), columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) S.col(i) = data.col(columns[i]);
  const linalg::PivotedQr qr(S, 1e-9);
  if (qr.rank() == S.cols()) return;
  const int c = qr.column_order()[qr.rank()] - extra;
  throw std::invalid_argument(
      "tree calibration: these rows leave " + std::to_string(S.cols() - qr.rank()) + " unknown(s) unidentifiable, e.g. " +
      (c < 0 ? std::string("the instrument's frame or a point") : l.unknowns[kept[c]].name + " of " + l.unknowns[kept[c]].frame) +
      "; use more varied configurations");
}

// Each rows entry's position residuals: against the instrument (through its frame) or about its point.
std::vector<std::vector<double>> residuals_of(const std::vector<std::unique_ptr<Robot>>& robots, const std::vector<ChainRows>& rows,
                                              const std::vector<Eigen::VectorXd>& errors, const ArmSolution& x, TreeFrame frame) {
  std::vector<std::vector<double>> out;
  for (const ChainRows& r : rows) {
    Measurements world = r.rows;
    if (frame == TreeFrame::Sensor) world = to_world(r.rows, frame_isometry(x.frames[0]));
    if (frame == TreeFrame::FixedPoints) world.position.assign(r.rows.size(), x.frames[r.point].tail<3>());
    out.push_back(position_distances(*robots[r.chain], errors[r.chain], world));
  }
  return out;
}

std::vector<double> rms_of(const std::vector<std::vector<double>>& residuals) {
  std::vector<double> out;
  for (const std::vector<double>& r : residuals) {
    double sum = 0;
    for (double d : r) sum += d * d;
    out.push_back(r.empty() ? 0 : std::sqrt(sum / static_cast<double>(r.size())));
  }
  return out;
}

std::vector<Eigen::VectorXd> chain_errors(const std::vector<TreeChain>& chains, const Layout& l, const std::vector<int>& kept,
                                          const Eigen::VectorXd& values) {
  std::vector<Eigen::VectorXd> out;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    std::vector<int> map;
    for (int u : kept) map.push_back(l.index[c][u]);
    out.push_back(expand_kept(values.data(), map, chains[c].chain.dof()));
  }
  return out;
}

// The solution into the result: each kept unknown's value and deviation, each chain's errors, the frame or
// the points with their deviations (the blocks of the one covariance after the kept unknowns), and that covariance.
void store_solution(const std::vector<TreeChain>& chains, const std::vector<int>& kept, const ArmSolution& x, TreeFrame frame,
                    std::size_t points, Layout& l, TreeCalibration& out) {
  out.iterations = x.iterations;
  out.termination = x.termination;
  out.termination_message = x.message;
  out.sigma = x.sigma;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    l.unknowns[kept[i]].value = x.geometric[i];
    l.unknowns[kept[i]].stddev = std::sqrt(x.covariance(i, i));
  }
  out.errors = chain_errors(chains, l, kept, x.geometric);
  const Eigen::Index at = static_cast<Eigen::Index>(kept.size());
  if (frame == TreeFrame::Sensor) {
    out.world_from_sensor = frame_isometry(x.frames[0]);
    for (int i = 0; i < kErrorsPerFrame; ++i) out.frame_stddev[i] = std::sqrt(x.covariance(at + i, at + i));
  }
  for (std::size_t p = 0; frame == TreeFrame::FixedPoints && p < points; ++p) {
    out.points.push_back(x.frames[p].tail<3>());
    out.point_stddev.push_back(x.covariance.diagonal().segment<3>(at + 3 * static_cast<Eigen::Index>(p)).cwiseSqrt());
  }
  const Eigen::Index size = at + extra_columns(frame, points);
  out.covariance = x.covariance.topLeftCorner(size, size);
}

}  // namespace

TreeCalibration calibrate_chains(const TreeModel& tree, const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows,
                                 TreeFrame frame, const CalibrationOptions& options) {
  if (std::string why; !options.validate(&why, CalibrationKind::Loop)) throw std::invalid_argument("tree calibration: " + why);
  if (options.parameters != ParameterLevel::Geometric || !options.fixed.empty()) {
    throw std::invalid_argument(
        "tree calibration: parameters: the chains of a tree are calibrated at the geometric level only "
        "(no level, list or fixed parameters yet)");
  }
  const std::size_t points = check_rows(chains, rows, frame);
  Layout l = layout_of(tree, chains);
  const bool sensor = frame == TreeFrame::Sensor, fixed = frame == TreeFrame::FixedPoints;
  const int extra = extra_columns(frame, points);
  TreeCalibration out;
  std::vector<std::unique_ptr<Robot>> robots;
  for (const TreeChain& c : chains) robots.push_back(numeric_robot(c.chain));
  const std::vector<FrameParameters> start = fixed ? start_points(robots, rows, points) : std::vector<FrameParameters>{};
  // Random configurations do not hold tools at points: contacts decide on themselves, held at their points.
  const Eigen::MatrixXd data = stacked_columns(chains, fixed ? held_rows(chains, rows, start) : rows, l, frame, points, false);
  const std::vector<int> kept = identifiable(fixed ? data : stacked_columns(chains, rows, l, frame, points, true), extra, start, l);
  check_excitation(data, extra, kept, l);
  std::vector<Measurements> series;
  for (const ChainRows& r : rows) {
    series.push_back(r.rows);
    if (fixed) series.back().position.assign(r.rows.size(), Eigen::Vector3d::Zero());
  }
  ArmProblem problem{series, kept, {}, sensor, fixed, {}};
  for (const ChainRows& r : rows) {
    SeriesChain sc{robots[r.chain].get(), {}, fixed ? r.point : 0};
    for (int u : kept) sc.kept.push_back(l.index[r.chain][u]);
    problem.chains.push_back(sc);
  }
  ArmSolution x;
  if (sensor) x.frames = {start_frame(robots, rows)};
  if (fixed) x.frames = start;
  std::vector<Eigen::VectorXd> zero;
  for (const TreeChain& c : chains) zero.push_back(Eigen::VectorXd::Zero(error_parameter_count(c.chain.dof())));
  out.residuals_before = residuals_of(robots, rows, zero, x, frame);
  out.rms_before = rms_of(out.residuals_before);
  const int iterations = std::max(options.max_iterations, 100);
  x = solve_arm(*robots.front(), problem, x, iterations, true);
  if (options.prior == Prior::Relevance) {
    CalibrationResult held;
    apply_relevance_prior(*robots.front(), problem, x, iterations, held);
    out.prior = held.prior;
    out.prior_parameters = held.prior_parameters;
    out.effective_parameters = held.effective_parameters;
    out.held_by_prior = held.held_by_prior;
  }
  store_solution(chains, kept, x, frame, points, l, out);
  out.residuals_after = residuals_of(robots, rows, out.errors, x, frame);
  out.rms_after = rms_of(out.residuals_after);
  out.unknowns = std::move(l.unknowns);
  return out;
}

}  // namespace kinegen
