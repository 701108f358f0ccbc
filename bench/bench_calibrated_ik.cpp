// Calibrated arms against their nominal arms and against the exact method, in
// one run (docs/benchmarks.md, "Calibrated arms"): the TA-40 and the UR5 of
// simulated 80-pose campaigns (tests/robots/*_campaign.yaml, compiled in), and
// the real UR10 calibrated from its tracker data (IPA Series A, at run time:
// KINEGEN_REAL_DATA or ../shared/data/realdata, the run-time solver ClosedFormIk). "calibrated" is
// the nominal structure's closed form polished on the calibrated chain
// (codegen/calibrated_ik.hpp), "exact" the general 6R elimination on the
// calibrated chain, "nominal" the nominal arm's own closed form; all solve
// targets of random configurations of their own arm.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bench_robots.hpp"
#include "real_data_dir.hpp"
#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/codegen/calibrated_ik.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/io/tracker_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "ta40/ta40.hpp"
#include "ta40_campaign/ta40_campaign.hpp"
#include "ur5/ur5.hpp"
#include "ur5_campaign/ur5_campaign.hpp"

namespace {

using kinegen::bench::kPool;
using kinegen::bench::pool;

template <class G>
std::vector<kinegen::Pose<double>> pose_targets() {
  std::vector<kinegen::Pose<double>> targets;
  for (const auto& q : pool<G>()) targets.push_back(G::fk(q));
  return targets;
}

// Generated ik(): `exact` counts the targets a calibrated arm sent to its exact method.
template <class G>
void generated(benchmark::State& state) {
  const auto targets = pose_targets<G>();
  std::size_t k = 0, solutions = 0, exact = 0;
  for (auto _ : state) {
    const auto r = G::ik(targets[k++ & (kPool - 1)]);
    solutions += r.count;
    exact += r.exact_reason != nullptr;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
  state.counters["exact_fraction"] = static_cast<double>(exact) / state.iterations();
}

// The exact method of a compiled-in calibrated arm on its own (what generated ik() falls back to).
template <class G>
void generated_exact(benchmark::State& state) {
  const auto targets = pose_targets<G>();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const auto r = kinegen::ik_detail::exact_ik<G>(G::kIkChain, targets[k++ & (kPool - 1)], "benchmark");
    solutions += r.count;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
}

// The real UR10 (examples/python/ur10.yaml) and its calibration on the even
// rows of IPA Series A in the tracker's frame, as tests/support/ur10_series_a.hpp does.
struct Ur10 {
  kinegen::ChainModel nominal, calibrated;
};
const std::optional<Ur10>& ur10() {
  static const std::optional<Ur10> arms = []() -> std::optional<Ur10> {
    namespace fs = std::filesystem;
    const std::string source = KINEGEN_SOURCE_DIR;
    const fs::path data = test_support::real_data_dir() / "ipa_ur10_landgraf/Series_A/measurements_grid.csv";
    if (!fs::exists(data)) return std::nullopt;
    Ur10 u{kinegen::load_robot_file(source + "/examples/python/ur10.yaml"), {}};
    const auto robot = kinegen::numeric_robot(u.nominal);
    const auto format = kinegen::read_tracker_format(source + "/examples/tracker/ipa_ur10_position.yaml", u.nominal);
    const kinegen::Measurements all = kinegen::read_tracker_measurements(data.string(), u.nominal, format, nullptr);
    kinegen::Measurements fit;
    fit.kind = all.kind;
    for (std::size_t k = 0; k < all.size(); k += 2) fit.q.push_back(all.q[k]), fit.position.push_back(all.position[k]);
    u.calibrated = u.nominal;
    kinegen::apply_errors(u.calibrated, kinegen::calibrate_with_sensor_frames(*robot, {fit}, {}).arm.errors);
    return u;
  }();
  return arms;
}

// The run-time closed form on the UR10: 0 nominal, 1 calibrated (fast path), 2 the exact method.
void ur10_runtime(benchmark::State& state, int which) {
  if (!ur10()) {
    state.SkipWithError("no real data: set KINEGEN_REAL_DATA (or ../shared/data/realdata beside the source tree)");
    return;
  }
  const kinegen::ChainModel& model = which == 0 ? ur10()->nominal : ur10()->calibrated;
  const auto robot = kinegen::numeric_robot(model);
  const auto ik = which == 2 ? kinegen::ClosedFormIk::derive_exact(model, nullptr) : kinegen::ClosedFormIk::derive(model, nullptr);
  std::mt19937_64 rng(42);
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < kPool; ++k) targets.push_back(kinegen::numeric::fk(model, kinegen::random_configuration(model, rng)));
  std::size_t k = 0, solutions = 0, exact = 0;
  for (auto _ : state) {
    const kinegen::IkResult r = ik->solve(*robot, targets[k++ & (kPool - 1)], {});
    solutions += r.solutions.size();
    exact += !r.note.empty();
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
  state.counters["exact_fraction"] = static_cast<double>(exact) / state.iterations();
}

}  // namespace

void register_calibrated_ik_benchmarks() {
  using namespace kinegen::generated;
  benchmark::RegisterBenchmark("calibrated/ta40/nominal", generated<Ta40>);
  benchmark::RegisterBenchmark("calibrated/ta40/calibrated", generated<Ta40Campaign>);
  benchmark::RegisterBenchmark("calibrated/ta40/exact", generated_exact<Ta40Campaign>);
  benchmark::RegisterBenchmark("calibrated/ur5/nominal", generated<Ur5>);
  benchmark::RegisterBenchmark("calibrated/ur5/calibrated", generated<Ur5Campaign>);
  benchmark::RegisterBenchmark("calibrated/ur5/exact", generated_exact<Ur5Campaign>);
  benchmark::RegisterBenchmark("calibrated/ur10/nominal", ur10_runtime, 0);
  benchmark::RegisterBenchmark("calibrated/ur10/calibrated", ur10_runtime, 1);
  benchmark::RegisterBenchmark("calibrated/ur10/exact", ur10_runtime, 2);
}

// The table after the ratio tables of bench_kinematics.cpp (same run).
void print_calibrated_ik_tables(const std::function<double(const std::string&)>& at,
                                const std::function<double(const std::string&, const std::string&)>& counter) {
  std::printf("\ncalibrated arms: all solutions, us per target (same run; ur10: the run-time solver, real calibration):\n");
  std::printf("%-6s %10s %12s %9s %10s %9s %12s %22s\n", "robot", "nominal", "calibrated", "ratio", "exact", "ratio", "by exact",
              "solutions nom/cal/ex");
  for (const char* robot : {"ta40", "ur5", "ur10"}) {
    const std::string r = std::string("calibrated/") + robot + "/";
    const double n = at(r + "nominal"), c = at(r + "calibrated"), e = at(r + "exact");
    std::printf("%-6s %10.3f %12.3f %8.2fx %10.2f %8.1fx %11.2f%% %7.2f / %5.2f / %5.2f\n", robot, n / 1e3, c / 1e3, c / n,
                e / 1e3, e / n, 100 * counter(r + "calibrated", "exact_fraction"), counter(r + "nominal", "solutions_per_call"),
                counter(r + "calibrated", "solutions_per_call"), counter(r + "exact", "solutions_per_call"));
  }
}
