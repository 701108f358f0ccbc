// A loop of a tree on a 12-joint path (issue 39's speed figure): the dual-arm
// torso's left board to its right board (6 joints up, 6 down), planning 60
// postures the view limits accept (600 candidates) and calibrating the loop
// from 60 simulated target poses (1 mm / 0.25 deg hidden errors per frame,
// 0.5 mm / 0.1 deg noise; estimated pose weights and the relevance prior, the
// CLI's defaults). docs/benchmarks.md has the figures.
#include <benchmark/benchmark.h>

#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/loop.hpp"
#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace {

using namespace kinegen;

struct DualArm {
  TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/dual_arm_torso.urdf");
  TreeChain loop = tree_chain(tree, "left_board", "right_board");
  LoopView view{tree, loop, ViewLimits{}, rest_posture(tree, {})};
};

void BM_PlanLoop60Of12Joints(benchmark::State& state) {
  const DualArm d;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const LoopPlan plan = plan_loop_poses(d.view, 60, ObservabilityIndex::O1, seed++);
    benchmark::DoNotOptimize(plan.configurations.data());
  }
  state.counters["joints"] = static_cast<double>(d.loop.chain.dof());
}
BENCHMARK(BM_PlanLoop60Of12Joints)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_CalibrateLoop60Of12Joints(benchmark::State& state) {
  const DualArm d;
  const LoopPlan plan = plan_loop_poses(d.view, 60, ObservabilityIndex::O1, 1);
  std::mt19937_64 rng(2);
  const Eigen::VectorXd truth = draw_errors(d.loop.chain, 1e-3, 0.25 * M_PI / 180, rng);
  SimulationOptions sim;
  sim.kind = Measurement::Pose;
  sim.noise = 0.5e-3;
  sim.rotation_noise = 0.1 * M_PI / 180;
  const Measurements poses = simulate_measurements(d.view.robot(), truth, plan.configurations, sim, rng);
  CalibrationOptions options;
  options.pose_weights = PoseWeights::Estimated;
  options.prior = Prior::Relevance;
  double rms = 0;
  for (auto _ : state) {
    const LoopCalibration c = calibrate_loop(d.view.robot(), poses, options);
    rms = c.calibrated.position_rms;
    benchmark::DoNotOptimize(c.chain.errors.data());
  }
  state.counters["joints"] = static_cast<double>(d.loop.chain.dof());
  state.counters["fit_rms_mm"] = rms * 1e3;
}
BENCHMARK(BM_CalibrateLoop60Of12Joints)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
