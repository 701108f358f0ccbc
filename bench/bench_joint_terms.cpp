// What a calibrated file's joint terms cost in generated code (codegen/joint_terms.hpp):
// the UR5 with terms (tests/generator/terms/ur5_terms.yaml) against the geometric UR5
// (robots/ur5.yaml, the same chain) and against the run-time terms over the numeric
// reference (with_joint_terms, what a file that is not compiled in gets), in one run.
#include <benchmark/benchmark.h>

#include <kinegen/compiled_robots_bench.hpp>
#include <kinegen/compiled_robots_main.hpp>
#include <memory>
#include <random>
#include <vector>

#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace {

using Terms = kinegen::generated::Ur5Terms;
using Geometric = kinegen::generated::Ur5;
constexpr std::size_t kPool = 1024;

const std::vector<Eigen::Matrix<double, 6, 1>>& configurations() {
  static const std::vector<Eigen::Matrix<double, 6, 1>> pool = [] {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-3, 3);
    std::vector<Eigen::Matrix<double, 6, 1>> qs(kPool);
    for (auto& q : qs) q = Eigen::Matrix<double, 6, 1>::NullaryExpr([&] { return angle(rng); });
    return qs;
  }();
  return pool;
}

template <class G, int Function>
void generated(benchmark::State& state) {
  const auto& qs = configurations();
  std::vector<kinegen::Pose<double>> targets;
  for (const auto& q : qs) targets.push_back(G::template fk<double>(q));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kPool - 1);
    if constexpr (Function == 0) benchmark::DoNotOptimize(G::template fk<double>(qs[i]));
    if constexpr (Function == 1) benchmark::DoNotOptimize(G::template jacobian<double>(qs[i]));
    if constexpr (Function == 2) benchmark::DoNotOptimize(G::ik(targets[i]));
  }
  state.SetItemsProcessed(state.iterations());
}

template <int Function>
void runtime(benchmark::State& state) {
  const kinegen::ChainModel model = kinegen::parse_robot_text(std::string(Terms::kSourceText), std::string(Terms::kSourceFile));
  const std::unique_ptr<kinegen::Robot> robot = kinegen::with_joint_terms(kinegen::numeric_robot(model), model.joint_terms);
  std::vector<Eigen::VectorXd> qs(configurations().begin(), configurations().end());
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = qs[k++ & (kPool - 1)];
    if constexpr (Function == 0) benchmark::DoNotOptimize(robot->fk(q));
    if constexpr (Function == 1) benchmark::DoNotOptimize(robot->jacobian(q));
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

void register_joint_term_benchmarks() {
  benchmark::RegisterBenchmark("joint_terms/fk/ur5/generated", generated<Geometric, 0>);
  benchmark::RegisterBenchmark("joint_terms/fk/ur5_terms/generated", generated<Terms, 0>);
  benchmark::RegisterBenchmark("joint_terms/fk/ur5_terms/runtime", runtime<0>);
  benchmark::RegisterBenchmark("joint_terms/jacobian/ur5/generated", generated<Geometric, 1>);
  benchmark::RegisterBenchmark("joint_terms/jacobian/ur5_terms/generated", generated<Terms, 1>);
  benchmark::RegisterBenchmark("joint_terms/jacobian/ur5_terms/runtime", runtime<1>);
  benchmark::RegisterBenchmark("joint_terms/ik/ur5/generated", generated<Geometric, 2>);
  benchmark::RegisterBenchmark("joint_terms/ik/ur5_terms/generated", generated<Terms, 2>);
}
