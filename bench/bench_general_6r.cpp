// The general 6R elimination's roots in joint 3, both ways, on the same targets
// in one run (docs/benchmarks.md, "Closed forms beyond the spherical wrist"):
// the determinant's trigonometric polynomial (General6RRoots::automatic, with
// the eigenproblem where a root cannot be isolated) against the 24 x 24
// eigenproblem alone (what the solver uses). Candidates only (codegen/general_6r_roots.hpp:
// general_6r_candidates_by, the right side interpolated at run time), no FK check
// or polish: the part of ik/skew6 the choice changes.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include "bench_robots.hpp"
#include "kinegen/codegen/general_6r_roots.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"

namespace {

using kinegen::closed_form::General6RRoots;

void candidates(benchmark::State& state, General6RRoots method) {
  const kinegen::ChainModel model = kinegen::load_robot_file(KINEGEN_SOURCE_DIR "/tests/robots/skew6.yaml");
  const auto general = kinegen::find_general_6r(*kinegen::axis_chain(model, nullptr), nullptr);
  std::mt19937_64 rng(42);
  std::vector<Eigen::Isometry3d> targets;
  std::vector<Eigen::Matrix<double, 14, 9>> rights;
  for (int k = 0; k < kinegen::bench::kPool; ++k) {
    targets.push_back(general->chain.pose(general->chain.angles(kinegen::random_configuration(model, rng))));
    rights.push_back(kinegen::closed_form::general_6r_right(general->chain, targets.back()));
  }
  kinegen::closed_form::Candidate out[kinegen::closed_form::kGeneral6RMaxCandidates];
  std::size_t k = 0, found = 0, eigen = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kinegen::bench::kPool - 1);
    General6RRoots used = method;
    found += kinegen::closed_form::general_6r_candidates_by(*general, rights[i], targets[i], out, nullptr, method, &used);
    eigen += used == General6RRoots::eigenproblem;
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["candidates_per_call"] = static_cast<double>(found) / state.iterations();
  state.counters["eigenproblem_fraction"] = static_cast<double>(eigen) / state.iterations();
}

}  // namespace

void register_general_6r_benchmarks() {
  benchmark::RegisterBenchmark("general6r/skew6/determinant", candidates, General6RRoots::automatic);
  benchmark::RegisterBenchmark("general6r/skew6/eigenproblem", candidates, General6RRoots::eigenproblem);
}

// After the analytic IK table of bench_kinematics.cpp (same run).
void print_general_6r_table(const std::function<double(const std::string&)>& at,
                            const std::function<double(const std::string&, const std::string&)>& counter) {
  const double d = at("general6r/skew6/determinant"), e = at("general6r/skew6/eigenproblem");
  std::printf(
      "\ngeneral 6R candidates (skew6, no FK check or polish), us per target: determinant %.2f (eigenproblem on %.2f%% of "
      "targets), eigenproblem %.2f, determinant / eigenproblem %.2fx; candidates per target %.2f / %.2f\n",
      d / 1e3, 100 * counter("general6r/skew6/determinant", "eigenproblem_fraction"), e / 1e3, d / e,
      counter("general6r/skew6/determinant", "candidates_per_call"),
      counter("general6r/skew6/eigenproblem", "candidates_per_call"));
}
