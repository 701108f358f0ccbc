#include "kinegen/calibration/tree.hpp"

#include <map>
#include <random>
#include <stdexcept>

#include "arm_problem.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/codegen/linalg.hpp"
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
        if (added) l.unknowns.push_back({error_parameter_name(comp).substr(0, 5), describe_gap(tree, chains[c], k), {}, false, "", 0, 0});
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

// The scaled error Jacobians of every rows entry at `configurations` (or, when
// empty, 40 random configurations of its chain), stacked, in the unknowns'
// columns; with a sensor frame its six columns (each chain's E_0: the base link's frame) first.
Eigen::MatrixXd stacked_columns(const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows, const Layout& l,
                                bool frame, bool random) {
  std::mt19937_64 rng(7);
  const int extra = frame ? kErrorsPerFrame : 0;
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

// The unknowns that raise the rank, in order, after the frame's columns.
std::vector<int> identifiable(const Eigen::MatrixXd& A, int extra, Layout& l) {
  std::vector<int> kept;
  std::vector<int> columns;
  for (int f = 0; f < extra; ++f) columns.push_back(f);
  auto rank_of = [&](const std::vector<int>& cols) {
    Eigen::MatrixXd S(A.rows(), cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) S.col(i) = A.col(cols[i]);
    return linalg::numeric_rank(S, 1e-9);
  };
  int rank = extra > 0 ? rank_of(columns) : 0;
  for (std::size_t u = 0; u < l.unknowns.size(); ++u) {
    columns.push_back(extra + static_cast<int>(u));
    const int grown = rank_of(columns);
    TreeUnknown& unknown = l.unknowns[u];
    if (grown > rank) {
      rank = grown;
      unknown.kept = true;
      kept.push_back(static_cast<int>(u));
      continue;
    }
    columns.pop_back();
    unknown.why = A.col(extra + static_cast<int>(u)).norm() < 1e-12 ? "the rows do not see it (no effect on what is measured)"
                  : extra > 0 && rank_of({0, 1, 2, 3, 4, 5, extra + static_cast<int>(u)}) <= 6
                      ? "the instrument's frame absorbs it"
                      : "a combination of the unknowns kept before it (over random configurations of every chain)";
  }
  return kept;
}

void check_rows(const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows) {
  if (chains.empty() || rows.empty()) throw std::invalid_argument("tree calibration: no chains or no rows");
  for (const TreeChain& c : chains) {
    if (c.a != chains.front().a) throw std::invalid_argument("tree calibration: every chain must start at the same base link");
  }
  for (const ChainRows& r : rows) {
    if (r.chain >= chains.size()) throw std::invalid_argument("tree calibration: rows of chain " + std::to_string(r.chain) + ", which is not given");
    if (const std::string p = measurements_problem(chains[r.chain].chain, r.rows); !p.empty()) throw std::invalid_argument("tree calibration: " + p);
  }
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

TreeCalibration calibrate_chains(const TreeModel& tree, const std::vector<TreeChain>& chains,
                                 const std::vector<ChainRows>& rows, TreeFrame frame, const CalibrationOptions& options) {
  if (std::string why; !options.validate(&why, CalibrationKind::Loop)) throw std::invalid_argument("tree calibration: " + why);
  check_rows(chains, rows);
  Layout l = layout_of(tree, chains);
  const bool sensor = frame == TreeFrame::Sensor;
  const int extra = sensor ? kErrorsPerFrame : 0;
  const std::vector<int> kept = identifiable(stacked_columns(chains, rows, l, sensor, true), extra, l);
  std::size_t equations = 0;
  for (const ChainRows& r : rows) equations += r.rows.size() * (r.rows.kind == Measurement::Position ? 3 : 6);
  if (equations < kept.size() + extra) {
    throw std::invalid_argument(std::to_string(equations) + " equations, fewer than the " + std::to_string(kept.size() + extra) + " unknowns");
  }
  const Eigen::MatrixXd data = stacked_columns(chains, rows, l, sensor, false);
  std::vector<int> columns;
  for (int f = 0; f < extra; ++f) columns.push_back(f);
  for (int u : kept) columns.push_back(extra + u);
  Eigen::MatrixXd S(data.rows(), columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) S.col(i) = data.col(columns[i]);
  const linalg::PivotedQr qr(S, 1e-9);
  if (qr.rank() < S.cols()) {
    const int c = qr.column_order()[qr.rank()] - extra;
    throw std::invalid_argument("these rows leave " + std::to_string(S.cols() - qr.rank()) + " unknown(s) unidentifiable, e.g. " +
                                (c < 0 ? std::string("the instrument's frame") : l.unknowns[kept[c]].name + " of " + l.unknowns[kept[c]].frame) +
                                "; use more varied configurations");
  }
  std::vector<std::unique_ptr<Robot>> robots;
  for (const TreeChain& c : chains) robots.push_back(numeric_robot(c.chain));
  std::vector<Measurements> series;
  for (const ChainRows& r : rows) series.push_back(r.rows);
  ArmProblem problem{series, kept, {}, sensor, false, {}};
  for (const ChainRows& r : rows) {
    SeriesChain sc{robots[r.chain].get(), {}, 0};
    for (int u : kept) sc.kept.push_back(l.index[r.chain][u]);
    problem.chains.push_back(sc);
  }
  ArmSolution x;
  if (sensor) x.frames = {start_frame(robots, rows)};
  TreeCalibration out;
  for (const ChainRows& r : rows) {
    const Measurements world = sensor ? to_world(r.rows, frame_isometry(x.frames[0])) : r.rows;
    out.rms_before.push_back(position_errors(*robots[r.chain], Eigen::VectorXd::Zero(error_parameter_count(robots[r.chain]->model().dof())), world).rms);
  }
  x = solve_arm(*robots.front(), problem, x, std::max(options.max_iterations, 100), true);
  if (options.prior == Prior::Relevance) {
    CalibrationResult ignored;
    apply_relevance_prior(*robots.front(), problem, x, std::max(options.max_iterations, 100), ignored);
  }
  out.iterations = x.iterations;
  out.termination = x.termination;
  out.termination_message = x.message;
  out.sigma = x.sigma;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    l.unknowns[kept[i]].value = x.geometric[i];
    l.unknowns[kept[i]].stddev = std::sqrt(x.covariance(i, i));
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    std::vector<int> map;
    for (int u : kept) map.push_back(l.index[c][u]);
    out.errors.push_back(expand_kept(x.geometric.data(), map, chains[c].chain.dof()));
  }
  if (sensor) out.world_from_sensor = frame_isometry(x.frames[0]);
  for (const ChainRows& r : rows) {
    const Measurements world = sensor ? to_world(r.rows, out.world_from_sensor) : r.rows;
    out.rms_after.push_back(position_errors(*robots[r.chain], out.errors[r.chain], world).rms);
  }
  out.unknowns = std::move(l.unknowns);
  return out;
}

}  // namespace kinegen
