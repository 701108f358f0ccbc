// The ABB IRB 2400-10 against opw_kinematics (issue 40, docs/benchmarks.md,
// "IRB 2400 against opw_kinematics"): kinegen's generated ik() of
// tests/io/files/abb_irb2400.urdf and opw_kinematics::inverse with its
// published parameter set (makeIrb2400_10) in one binary, one translation
// unit, so both sides have the same compiler flags. opw_kinematics is not
// part of kinegen: tools/bench-opw.sh builds this file against the include
// path it is given (-DKINEGEN_OPW_INCLUDE).
//
// Both solve the FK poses of the same 1024 random configurations within the
// limits. kinegen returns every solution checked by FK (its residuals) and
// flagged against the limits; opw_kinematics returns 8 candidates with NaN for
// the missing ones and checks none. Rows: opw alone (valid candidates
// counted), opw with each valid candidate checked by its own forward(), and
// kinegen. Before timing, the two are compared target by target: every valid
// opw candidate that reaches the target must be among kinegen's solutions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <opw_kinematics/opw_kinematics.h>
#include <opw_kinematics/opw_parameters_examples.h>
#include <opw_kinematics/opw_utilities.h>

#include "abb_irb2400/abb_irb2400.hpp"
#include "bench_robots.hpp"

namespace {

using G = kinegen::generated::AbbIrb2400;
using kinegen::bench::kPool;
using kinegen::bench::pool;
using OpwPose = opw_kinematics::Transform<double>;

const opw_kinematics::Parameters<double>& opw_parameters() {
  static const auto p = opw_kinematics::makeIrb2400_10<double>();
  return p;
}

struct Targets {
  std::vector<kinegen::Pose<double>> kinegen;
  std::vector<OpwPose> opw;
};

const Targets& targets() {
  static const Targets t = [] {
    Targets out;
    for (const auto& q : pool<G>()) {
      const kinegen::Pose<double> pose = G::fk(q);
      OpwPose iso = OpwPose::Identity();
      iso.linear() = pose.rotation;
      iso.translation() = pose.translation;
      out.kinegen.push_back(pose);
      out.opw.push_back(iso);
    }
    return out;
  }();
  return t;
}

double pose_error(const OpwPose& a, const OpwPose& b) {
  return std::max((a.translation() - b.translation()).norm() / G::kReach,
                  Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle());
}

// The two side by side on every target: opw's forward equals kinegen's FK,
// and every opw candidate on its target (1e-9 of the reach and rad) is one of
// kinegen's solutions (joint values modulo 2 pi). Returns whether they agree.
bool agree() {
  const Targets& t = targets();
  std::size_t opw_solutions = 0, kinegen_solutions = 0, missing = 0, forward = 0;
  for (int k = 0; k < kPool; ++k) {
    std::array<double, 6> q;
    for (int j = 0; j < 6; ++j) q[j] = pool<G>()[k][j];
    forward += pose_error(opw_kinematics::forward(opw_parameters(), q), t.opw[k]) > 1e-12;
    const auto found = G::ik(t.kinegen[k]);
    kinegen_solutions += found.count;
    for (const auto& s : opw_kinematics::inverse(opw_parameters(), t.opw[k])) {
      if (!opw_kinematics::isValid(s) || pose_error(opw_kinematics::forward(opw_parameters(), s), t.opw[k]) > 1e-9) continue;
      ++opw_solutions;
      bool among = false;
      for (const auto& mine : found) {
        double largest = 0;
        for (int j = 0; j < 6; ++j) largest = std::max(largest, std::abs(std::remainder(mine.q[j] - s[j], 2 * M_PI)));
        among = among || largest < 1e-6;
      }
      missing += !among;
    }
  }
  std::printf(
      "irb2400, %d targets: opw_kinematics %.3f valid solutions per target, kinegen %.3f; forward differs on %zu, "
      "opw solutions kinegen lacks: %zu\n",
      kPool, static_cast<double>(opw_solutions) / kPool, static_cast<double>(kinegen_solutions) / kPool, forward, missing);
  return forward == 0 && missing == 0;
}

void kinegen_ik(benchmark::State& state) {
  const Targets& t = targets();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const auto r = G::ik(t.kinegen[k++ & (kPool - 1)]);
    solutions += r.count;
    benchmark::DoNotOptimize(r);
  }
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
}

// opw_kinematics::inverse; `checked`: each valid candidate checked by forward().
void opw_ik(benchmark::State& state, bool checked) {
  const Targets& t = targets();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const OpwPose& target = t.opw[k++ & (kPool - 1)];
    const auto r = opw_kinematics::inverse(opw_parameters(), target);
    for (const auto& s : r) {
      if (!opw_kinematics::isValid(s)) continue;
      if (checked && pose_error(opw_kinematics::forward(opw_parameters(), s), target) > 1e-9) continue;
      ++solutions;
    }
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(solutions);
  }
  state.counters["solutions_per_call"] = static_cast<double>(solutions) / state.iterations();
}

// CPU time per call of a finished benchmark run, by name: the median of its
// repetitions where there are several (--benchmark_repetitions, as
// tools/bench-opw.sh runs it on a shared machine).
struct Collect : benchmark::ConsoleReporter {
  std::map<std::string, double> cpu_ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && !medians.count(r.run_name.function_name)) {
        cpu_ns[r.run_name.function_name] = r.GetAdjustedCPUTime();
      } else if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        cpu_ns[r.run_name.function_name] = r.GetAdjustedCPUTime();
        medians.insert(r.run_name.function_name);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::set<std::string> medians;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (!agree()) {
    std::fprintf(stderr, "kinegen and opw_kinematics disagree on the IRB 2400: no timing\n");
    return 1;
  }
  benchmark::RegisterBenchmark("irb2400/opw_kinematics", opw_ik, false);
  benchmark::RegisterBenchmark("irb2400/opw_kinematics_fk_checked", opw_ik, true);
  benchmark::RegisterBenchmark("irb2400/kinegen", kinegen_ik);
  Collect reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto at = [&](const char* name) { return reporter.cpu_ns.count(name) ? reporter.cpu_ns[name] : NAN; };
  const double kg = at("irb2400/kinegen"), opw = at("irb2400/opw_kinematics"), checked = at("irb2400/opw_kinematics_fk_checked");
  std::printf(
      "\nirb2400 (CPU time, same run): kinegen %.1f ns, opw_kinematics %.1f ns (%.2fx kinegen's), "
      "opw_kinematics with its candidates checked by forward() %.1f ns (%.2fx)\n",
      kg, opw, opw / kg, checked, checked / kg);
  benchmark::Shutdown();
  return 0;
}
