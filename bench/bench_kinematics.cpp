// Generated kinematics against the numeric reference and orocos-KDL, measured
// in one run so that the ratios printed at the end compare like with like.
//   build/bench/kinegen_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <functional>
#include <map>
#include <random>

#include "bench_robots.hpp"
#include "kdl_chain.hpp"
#include "kdl_lma.hpp"
#include <kinegen/compiled_robots_bench.hpp>

#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/generated_robot.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"
#include "panda/panda.hpp"
#include "puma560/puma560.hpp"
#include "stanford/stanford.hpp"
#include "ur5/ur5.hpp"
#include "ta40/ta40.hpp"

void register_joint_term_benchmarks();     // bench_joint_terms.cpp
void register_calibrated_ik_benchmarks();  // bench_calibrated_ik.cpp
void print_calibrated_ik_tables(const std::function<double(const std::string&)>& at,
                                const std::function<double(const std::string&, const std::string&)>& counter);

namespace {

using kinegen::bench::kPool;
using kinegen::bench::model_of;
using kinegen::bench::pool;
using kinegen::bench::robot_of;

template <class G>
void generated_fk(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::size_t k = 0;
  for (auto _ : state) {
    auto pose = G::fk(qs[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
void generated_jacobian(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::size_t k = 0;
  for (auto _ : state) {
    auto J = G::jacobian(qs[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(J);
  }
  state.SetItemsProcessed(state.iterations());
}

// The batch path as programs get it (Robot::fk_many / jacobian_many) with the
// kernels of one instruction level (the registry's AVX2 or AVX-512 build, or the
// baseline instantiation), over the 1024 configurations in one call.
template <class G, bool kJacobian>
void generated_batch(benchmark::State& state, kinegen::IsaLevel level) {
  const kinegen::GeneratedRobot<G> robot(model_of<G>(), kinegen::compiled_batch_kernels(G::kName, level));
  const auto& qs = pool<G>();
  std::vector<double> q(kPool * G::kDof);
  for (int k = 0; k < kPool; ++k) Eigen::Map<Eigen::VectorXd>(q.data() + k * G::kDof, G::kDof) = qs[k];
  std::vector<double> out(kPool * (kJacobian ? 6 * G::kDof : 16));
  for (auto _ : state) {
    kJacobian ? robot.jacobian_many(q.data(), kPool, out.data()) : robot.fk_many(q.data(), kPool, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPool);
}

// The levels this CPU has, lowest first.
std::vector<kinegen::IsaLevel> cpu_levels() {
  std::vector<kinegen::IsaLevel> out;
  for (auto l : {kinegen::IsaLevel::Baseline, kinegen::IsaLevel::Avx2, kinegen::IsaLevel::Avx512})
    if (static_cast<int>(l) <= static_cast<int>(kinegen::cpu_isa_level())) out.push_back(l);
  return out;
}

template <class G>
void numeric_fk(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::vector<Eigen::VectorXd> dyn(qs.begin(), qs.end());
  std::size_t k = 0;
  for (auto _ : state) {
    auto pose = kinegen::numeric::fk(model_of<G>(), dyn[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(pose);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
void numeric_jacobian(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::vector<Eigen::VectorXd> dyn(qs.begin(), qs.end());
  std::size_t k = 0;
  for (auto _ : state) {
    auto J = kinegen::numeric::jacobian(model_of<G>(), dyn[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(J);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
std::vector<KDL::JntArray> kdl_pool() {
  std::vector<KDL::JntArray> out;
  for (const auto& q : pool<G>()) {
    KDL::JntArray j(G::kDof);
    j.data = q;
    out.push_back(j);
  }
  return out;
}

template <class G>
void kdl_fk(benchmark::State& state) {
  const KDL::Chain chain = kinegen::testing::kdl_reference_chain(model_of<G>());
  KDL::ChainFkSolverPos_recursive solver(chain);
  const auto qs = kdl_pool<G>();
  KDL::Frame frame;
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToCart(qs[k++ & (kPool - 1)], frame);
    benchmark::DoNotOptimize(frame);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
void kdl_jacobian(benchmark::State& state) {
  const KDL::Chain chain = kinegen::testing::kdl_reference_chain(model_of<G>());
  KDL::ChainJntToJacSolver solver(chain);
  const auto qs = kdl_pool<G>();
  KDL::Jacobian J(G::kDof);
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToJac(qs[k++ & (kPool - 1)], J);
    benchmark::DoNotOptimize(J.data.data());
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
void generated_identification_position(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::size_t k = 0;
  for (auto _ : state) {
    auto M = G::identification_matrix_position(qs[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(M);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class G>
void generated_error_jacobian_pose(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::size_t k = 0;
  for (auto _ : state) {
    auto J = G::error_jacobian_pose(qs[k++ & (kPool - 1)]);
    benchmark::DoNotOptimize(J);
  }
  state.SetItemsProcessed(state.iterations());
}

// What one does without generated error Jacobians: central differences of the
// numeric reference's fk_errors, 2 * 6(n+1) evaluations.
template <class G>
void numeric_error_jacobian_central_differences(benchmark::State& state) {
  const auto& qs = pool<G>();
  std::vector<Eigen::VectorXd> dyn(qs.begin(), qs.end());
  const int m = G::kErrorParameters;
  Eigen::MatrixXd J(6, m);
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = dyn[k++ & (kPool - 1)];
    const Eigen::Matrix3d R = kinegen::numeric::fk(model_of<G>(), q).linear();
    for (int p = 0; p < m; ++p) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
      e[p] = 1e-6;
      const Eigen::Isometry3d a = kinegen::numeric::fk_errors(model_of<G>(), q, e);
      e[p] = -1e-6;
      const Eigen::Isometry3d b = kinegen::numeric::fk_errors(model_of<G>(), q, e);
      J.col(p).head<3>() = (a.translation() - b.translation()) / 2e-6;
      const Eigen::Matrix3d W = (a.linear() - b.linear()) / 2e-6 * R.transpose();
      J.col(p).tail<3>() << W(2, 1), W(0, 2), W(1, 0);
    }
    benchmark::DoNotOptimize(J.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// Inverse kinematics on targets reached by random configurations.
template <class G>
std::vector<Eigen::Isometry3d> ik_targets() {
  std::vector<Eigen::Isometry3d> targets;
  for (const auto& q : pool<G>()) {
    targets.push_back(kinegen::to_isometry(G::fk(q)));
  }
  return targets;
}

// The robot's generated ik(): every solution, with FK residuals and flags.
template <class G>
void generated_ik(benchmark::State& state) {
  std::vector<kinegen::Pose<double>> targets;
  for (const auto& q : pool<G>()) targets.push_back(G::fk(q));
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const auto r = G::ik(targets[k++ & (kPool - 1)]);
    solutions += r.count;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
}

// The run-time closed form (ClosedFormIk, what solve_ik uses for robots that
// are not compiled in), its FK checks and Newton steps through the generated code.
template <class G>
void runtime_ik(benchmark::State& state) {
  const auto robot = robot_of<G>();
  const auto ik = kinegen::ClosedFormIk::derive(robot->model(), nullptr);
  const auto targets = ik_targets<G>();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    auto r = ik->solve(*robot, targets[k++ & (kPool - 1)], {});
    solutions += r.solutions.size();
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
}

// One start per target (a fixed random configuration), the same for both solvers.
template <class G>
void numeric_ik_dls(benchmark::State& state) {
  const auto robot = robot_of<G>();
  const auto targets = ik_targets<G>();
  const auto& starts = pool<G>();
  std::size_t k = 0, solved = 0;
  for (auto _ : state) {
    kinegen::IkOptions options;
    options.seeds = 1;
    options.current = Eigen::VectorXd(starts[(k * 7 + 3) & (kPool - 1)]);
    auto r = kinegen::numeric_ik(*robot, targets[k++ & (kPool - 1)], options);
    solved += r.reachable;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["success"] = static_cast<double>(solved) / state.iterations();
}

// KDL's Levenberg-Marquardt solver on the same targets from the same starts;
// success = the pose reached within 1e-9 of the reach and 1e-7 rad (checked
// with our FK; KDL weighs rotation by 0.01, so its rotation converges less
// tightly; our numeric IK reports success at 1e-10 in both).
template <class G>
void kdl_lma_ik(benchmark::State& state) {
  const auto robot = robot_of<G>();
  const bool millimetres = model_of<G>().length_unit == kinegen::LengthUnit::Millimetre;
  kinegen::bench::KdlLma kdl(kinegen::testing::kdl_reference_chain(model_of<G>()), millimetres ? 1e-3 : 1.0);
  const auto targets = ik_targets<G>();
  const auto& starts = pool<G>();
  const double reach = robot->model().reach();
  std::size_t k = 0, solved = 0, solved_in_limits = 0;
  double q_out[G::kDof];
  for (auto _ : state) {
    const Eigen::VectorXd start = starts[(k * 7 + 3) & (kPool - 1)];
    const Eigen::Isometry3d& target = targets[k++ & (kPool - 1)];
    double t[12];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) t[4 * i + j] = target.linear()(i, j);
      t[4 * i + 3] = target.translation()(i);
    }
    const int code = kdl.solve(start.data(), t, q_out);
    benchmark::DoNotOptimize(q_out);
    if (code >= 0) {
      state.PauseTiming();
      const Eigen::Isometry3d reached = robot->fk(Eigen::Map<const Eigen::VectorXd>(q_out, G::kDof));
      const bool reached_target = (reached.translation() - target.translation()).norm() < 1e-9 * reach &&
                                  Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle() < 1e-7;
      solved += reached_target;
      // KDL's LMA ignores joint limits; ours keeps to them. Inside = some whole turn fits the limits.
      bool inside = true;
      for (int i = 0; i < G::kDof; ++i) {
        bool fits = false;
        for (double turn : {0.0, -2 * M_PI, 2 * M_PI, -4 * M_PI, 4 * M_PI}) {
          if (G::kJointTypes[i] != kinegen::JointType::Revolute && turn != 0) continue;
          fits = fits || (q_out[i] + turn >= G::kLowerLimits[i] && q_out[i] + turn <= G::kUpperLimits[i]);
        }
        inside = inside && fits;
      }
      solved_in_limits += reached_target && inside;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["success"] = static_cast<double>(solved) / state.iterations();
  state.counters["success_in_limits"] = static_cast<double>(solved_in_limits) / state.iterations();
}

// The joint trigonometry alone: six libm calls against one SIMD evaluation.
void sincos_libm_x6(benchmark::State& state) {
  const auto& qs = pool<kinegen::generated::Ta40>();
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ & (kPool - 1)];
    double s[6], c[6];
    for (int i = 0; i < 6; ++i) ::sincos(q[i], &s[i], &c[i]);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}

void sincos_simd_x6(benchmark::State& state) {
  const auto& qs = pool<kinegen::generated::Ta40>();
  std::size_t k = 0;
  for (auto _ : state) {
    double s[6], c[6];
    kinegen::sincos_joints(qs[k++ & (kPool - 1)], kinegen::generated::Ta40::kAngleOffsets, s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}

template <class G>
void register_robot(const char* name) {
  benchmark::RegisterBenchmark(fmt::format("fk/{}/generated", name).c_str(), generated_fk<G>);
  for (const kinegen::IsaLevel level : cpu_levels()) {
    const char* l = kinegen::to_string(level);
    benchmark::RegisterBenchmark(fmt::format("fk/{}/batch_{}", name, l).c_str(),
                                 [level](benchmark::State& s) { generated_batch<G, false>(s, level); });
    benchmark::RegisterBenchmark(fmt::format("jacobian/{}/batch_{}", name, l).c_str(),
                                 [level](benchmark::State& s) { generated_batch<G, true>(s, level); });
  }
  benchmark::RegisterBenchmark(fmt::format("fk/{}/numeric", name).c_str(), numeric_fk<G>);
  benchmark::RegisterBenchmark(fmt::format("fk/{}/kdl", name).c_str(), kdl_fk<G>);
  benchmark::RegisterBenchmark(fmt::format("jacobian/{}/generated", name).c_str(), generated_jacobian<G>);
  benchmark::RegisterBenchmark(fmt::format("jacobian/{}/numeric", name).c_str(), numeric_jacobian<G>);
  benchmark::RegisterBenchmark(fmt::format("jacobian/{}/kdl", name).c_str(), kdl_jacobian<G>);
  benchmark::RegisterBenchmark(fmt::format("identification_position/{}/generated", name).c_str(),
                               generated_identification_position<G>);
  benchmark::RegisterBenchmark(fmt::format("error_jacobian_pose/{}/generated", name).c_str(), generated_error_jacobian_pose<G>);
  benchmark::RegisterBenchmark(fmt::format("error_jacobian_pose/{}/central_differences", name).c_str(),
                               numeric_error_jacobian_central_differences<G>);
}

// Collects per-item times and prints the ratio table after the usual output.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const auto items = run.counters.find("items_per_second");
      const double ns = items != run.counters.end() ? 1e9 / items->second.value : run.GetAdjustedRealTime();  // default unit is ns
      ns_per_item_[run.benchmark_name()] = ns;
      for (const auto& [name, c] : run.counters) counters_[run.benchmark_name()][name] = c.value;
      if (const auto success = run.counters.find("success"); success != run.counters.end()) {
        success_[run.benchmark_name()] = success->second.value;
      }
      if (const auto inside = run.counters.find("success_in_limits"); inside != run.counters.end()) {
        success_in_limits_[run.benchmark_name()] = inside->second.value;
      }
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    auto at = [&](const std::string& key) {
      const auto it = ns_per_item_.find(key);
      return it == ns_per_item_.end() ? NAN : it->second;
    };
    const std::string in_use = kinegen::to_string(kinegen::batch_isa_level());
    std::printf("\nns per configuration, and speed-up of generated code (same run; batch: the %s kernels in use):\n",
                in_use.c_str());
    std::printf("%-10s %-9s %10s %10s %10s %10s %12s %12s %12s\n", "function", "robot", "generated", "batch", "numeric", "kdl",
                "vs numeric", "vs kdl", "batch/scalar");
    for (const char* function : {"fk", "jacobian"}) {
      for (const char* robot : {"ta40", "puma560", "panda"}) {
        const std::string base = std::string(function) + "/" + robot + "/";
        const double g = at(base + "generated"), b = at(base + "batch_" + in_use), n = at(base + "numeric"), k = at(base + "kdl");
        std::printf("%-10s %-9s %10.1f %10.1f %10.1f %10.1f %11.1fx %11.1fx %11.2fx\n", function, robot, g, b, n, k, n / g, k / g,
                    g / b);
      }
    }
    std::printf("\nbatch / scalar throughput at each level this CPU has (same run):\n%-10s %-9s", "function", "robot");
    for (const auto level : cpu_levels()) std::printf(" %10s", kinegen::to_string(level));
    for (const char* function : {"fk", "jacobian"}) {
      for (const char* robot : {"ta40", "puma560", "panda"}) {
        const std::string base = std::string(function) + "/" + robot + "/";
        std::printf("\n%-10s %-9s", function, robot);
        for (const auto l : cpu_levels())
          std::printf(" %9.2fx", at(base + "generated") / at(base + "batch_" + kinegen::to_string(l)));
      }
    }
    std::printf("\n");
    std::printf("\nerror model, ns per configuration (central differences: of the numeric reference's fk_errors):\n");
    std::printf("%-9s %14s %14s %14s %16s %14s\n", "robot", "ident. pos.", "err. jac. pose", "central diff.", "cd / ident. pos.",
                "ident. / fk");
    for (const char* robot : {"ta40", "puma560", "panda"}) {
      const std::string r = robot;
      const double g = at("identification_position/" + r + "/generated"), e = at("error_jacobian_pose/" + r + "/generated"),
                   cd = at("error_jacobian_pose/" + r + "/central_differences"), fk = at("fk/" + r + "/generated");
      std::printf("%-9s %14.1f %14.1f %14.1f %15.0fx %13.2fx\n", robot, g, e, cd, cd / g, g / fk);
    }
    std::printf("\nanalytic inverse kinematics, all solutions, us per target (same run):\n");
    std::printf("%-9s %-20s %12s %12s %12s %14s %14s\n", "robot", "method", "generated", "runtime", "speed-up", "generated / fk",
                "vs ta40 gen.");
    const double ta40 = at("ik/ta40/generated");
    for (const auto& [robot, method] : std::vector<std::pair<const char*, const char*>>{{"ta40", "spherical wrist"},
                                                                                        {"puma560", "spherical wrist"},
                                                                                        {"stanford", "spherical wrist"},
                                                                                        {"ur5", "three parallel axes"},
                                                                                        {"skew6", "general 6R"}}) {
      const std::string r = std::string("ik/") + robot;
      const double g = at(r + "/generated"), a = at(r + "/runtime");
      std::printf("%-9s %-20s %12.3f %12.2f %11.1fx %13.1fx %13.2fx\n", robot, method, g / 1e3, a / 1e3, a / g,
                  g / at(std::string("fk/") + robot + "/generated"), g / ta40);
    }
    std::printf("%-9s %12s %10s %12s %10s %14s   (one random start per target, same starts)\n", "robot", "numeric us", "success",
                "KDL LMA us", "success", "within limits");
    for (const char* robot : {"ta40", "puma560", "panda", "ur5", "skew6"}) {
      const std::string r = std::string("ik/") + robot;
      std::printf("%-9s %12.2f %9.1f%% %12.2f %9.1f%% %13.1f%%\n", robot, at(r + "/numeric") / 1e3, 100 * success_[r + "/numeric"],
                  at(r + "/kdl_lma") / 1e3, 100 * success_[r + "/kdl_lma"], 100 * success_in_limits_[r + "/kdl_lma"]);
    }
    std::printf("sincos x6: libm %.1f ns, SIMD %.1f ns\n", at("sincos/libm_x6"), at("sincos/simd_x6"));
    const auto counter = [&](const std::string& run, const std::string& name) { return counters_[run][name]; };
    print_calibrated_ik_tables(at, counter);
  }

 private:
  std::map<std::string, double> ns_per_item_;
  std::map<std::string, double> success_;
  std::map<std::string, double> success_in_limits_;
  std::map<std::string, std::map<std::string, double>> counters_;
};

}  // namespace

int main(int argc, char** argv) {
  register_joint_term_benchmarks();
  register_calibrated_ik_benchmarks();
  register_robot<kinegen::generated::Ta40>("ta40");
  register_robot<kinegen::generated::Puma560>("puma560");
  register_robot<kinegen::generated::Panda>("panda");
  benchmark::RegisterBenchmark("fk/stanford/generated", generated_fk<kinegen::generated::Stanford>);
  benchmark::RegisterBenchmark("ik/ta40/generated", generated_ik<kinegen::generated::Ta40>);
  benchmark::RegisterBenchmark("ik/puma560/generated", generated_ik<kinegen::generated::Puma560>);
  benchmark::RegisterBenchmark("ik/stanford/generated", generated_ik<kinegen::generated::Stanford>);
  benchmark::RegisterBenchmark("ik/ta40/runtime", runtime_ik<kinegen::generated::Ta40>);
  benchmark::RegisterBenchmark("ik/puma560/runtime", runtime_ik<kinegen::generated::Puma560>);
  benchmark::RegisterBenchmark("ik/stanford/runtime", runtime_ik<kinegen::generated::Stanford>);
  benchmark::RegisterBenchmark("ik/ta40/numeric", numeric_ik_dls<kinegen::generated::Ta40>);
  benchmark::RegisterBenchmark("ik/puma560/numeric", numeric_ik_dls<kinegen::generated::Puma560>);
  benchmark::RegisterBenchmark("ik/panda/numeric", numeric_ik_dls<kinegen::generated::Panda>);
  benchmark::RegisterBenchmark("fk/ur5/generated", generated_fk<kinegen::generated::Ur5>);
  benchmark::RegisterBenchmark("fk/skew6/generated", generated_fk<kinegen::generated::Skew6>);
  benchmark::RegisterBenchmark("ik/ur5/generated", generated_ik<kinegen::generated::Ur5>);
  benchmark::RegisterBenchmark("ik/ur5/runtime", runtime_ik<kinegen::generated::Ur5>);
  benchmark::RegisterBenchmark("ik/ur5/numeric", numeric_ik_dls<kinegen::generated::Ur5>);
  benchmark::RegisterBenchmark("ik/ur5/kdl_lma", kdl_lma_ik<kinegen::generated::Ur5>);
  benchmark::RegisterBenchmark("ik/skew6/generated", generated_ik<kinegen::generated::Skew6>);
  benchmark::RegisterBenchmark("ik/skew6/runtime", runtime_ik<kinegen::generated::Skew6>);
  benchmark::RegisterBenchmark("ik/skew6/numeric", numeric_ik_dls<kinegen::generated::Skew6>);
  benchmark::RegisterBenchmark("ik/skew6/kdl_lma", kdl_lma_ik<kinegen::generated::Skew6>);
  benchmark::RegisterBenchmark("ik/ta40/kdl_lma", kdl_lma_ik<kinegen::generated::Ta40>);
  benchmark::RegisterBenchmark("ik/puma560/kdl_lma", kdl_lma_ik<kinegen::generated::Puma560>);
  benchmark::RegisterBenchmark("ik/panda/kdl_lma", kdl_lma_ik<kinegen::generated::Panda>);
  benchmark::RegisterBenchmark("sincos/libm_x6", sincos_libm_x6);
  benchmark::RegisterBenchmark("sincos/simd_x6", sincos_simd_x6);
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
