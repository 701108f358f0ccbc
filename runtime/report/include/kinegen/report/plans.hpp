// plan-poses as a workflow: the planned configurations written (checked
// writable before the plan), and what the plan achieves, as JSON and text:
// for a chain against as many random configurations, at fixed points (the
// contacts file calibrate --points reads), or for a loop of a tree where its
// camera sees the target. Bad input: std::invalid_argument ("count: ...",
// "points: ..."), OutputError.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/report/run_output.hpp"

namespace kinegen::report {

// `count` configurations maximizing `criterion` for `kind` measurements, written as a configuration CSV to `out`.
RunOutput plan_chain_poses(const ChainModel& model, Measurement kind, int count, ObservabilityIndex criterion, std::uint64_t seed,
                           const std::string& out);

// `count` configurations at each of `points` (D-optimal with the points unknown), written as a contacts file to `out`.
RunOutput plan_fixed_point_poses(const ChainModel& model, const std::vector<NamedPoint>& points, int count, std::uint64_t seed,
                                 const std::string& out);

// `count` postures of `view`'s loop where its camera sees the target, written as tree postures to `out`.
RunOutput plan_loop_postures(const LoopView& view, const TreeModel& tree, const TreeChain& loop, int count,
                             ObservabilityIndex criterion, std::uint64_t seed, const std::string& out);

}  // namespace kinegen::report
