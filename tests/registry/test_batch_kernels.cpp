// The batch kernels at every instruction level this CPU has (the registry's
// AVX2 and AVX-512 builds, and the baseline instantiation) against the scalar
// generated code, configuration by configuration; and the level chosen at run time.
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_main.hpp>
#include <random>
#include <vector>

#include "kinegen/kinematics/generated_robot.hpp"
#include "kinegen/codegen/isa.hpp"
#include "kinegen/codegen/trig.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using kinegen::IsaLevel;

std::vector<IsaLevel> levels_of_this_cpu() {
  std::vector<IsaLevel> out;
  for (IsaLevel l : {IsaLevel::Baseline, IsaLevel::Avx2, IsaLevel::Avx512}) {
    if (static_cast<int>(l) <= static_cast<int>(kinegen::cpu_isa_level())) out.push_back(l);
  }
  return out;
}

// 37 configurations: whole blocks of 2, 4 and 8 and a remainder for each.
template <class G>
void check_levels() {
  const auto nominal = kinegen::load_robot(std::string(G::kName));
  const kinegen::ChainModel& model = nominal->model();
  constexpr int n = G::kDof, e = G::kErrorParameters;
  constexpr std::size_t count = 37;
  std::mt19937_64 rng(7);
  std::vector<double> q(count * n);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::VectorXd qk = kinegen::random_configuration(model, rng);
    for (int i = 0; i < n; ++i) q[k * n + i] = qk[i];
  }
  const double reach = model.reach();
  for (IsaLevel level : levels_of_this_cpu()) {
    const kinegen::BatchKernels* kernels = kinegen::compiled_batch_kernels(G::kName, level);
    if (level != IsaLevel::Baseline) {
      ASSERT_NE(kernels, nullptr) << G::kName << ": no " << kinegen::to_string(level) << " kernels";
      EXPECT_EQ(kernels->width, level == IsaLevel::Avx512 ? 8 : 4);
    }
    const kinegen::GeneratedRobot<G> robot(model, kernels);
    std::vector<double> T(count * 16), J(count * 6 * n), E(count * 6 * e);
    robot.fk_many(q.data(), count, T.data());
    robot.jacobian_many(q.data(), count, J.data());
    robot.error_jacobian_many(q.data(), count, E.data());
    for (std::size_t k = 0; k < count; ++k) {
      const typename G::template JointVector<double> qk =
          Eigen::Map<const typename G::template JointVector<double>>(q.data() + k * n);
      const Eigen::Matrix4d T1 = kinegen::to_isometry(G::fk(qk)).matrix();
      const Eigen::Matrix<double, 6, n> J1 = G::jacobian(qk);
      const Eigen::Matrix<double, 6, e> E1 = G::error_jacobian_pose(qk);
      double worst = 0;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(T[16 * k + 4 * r + c] - T1(r, c)) / (c == 3 ? reach : 1));
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < n; ++c) worst = std::max(worst, std::abs(J[6 * n * k + n * r + c] - J1(r, c)) / reach);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < e; ++c) worst = std::max(worst, std::abs(E[6 * e * k + e * r + c] - E1(r, c)) / reach);
      ASSERT_LT(worst, 1e-12) << G::kName << " at " << kinegen::to_string(level) << ", configuration " << k;
    }
  }
}

TEST(BatchKernels, EveryLevelOfThisCpuAgreesWithTheScalarCode) {
#define KINEGEN_CHECK(G) check_levels<G>();
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_CHECK)
#undef KINEGEN_CHECK
}

TEST(BatchKernels, LoadedRobotsUseTheLevelChosenForThisCpu) {
  EXPECT_LE(static_cast<int>(kinegen::batch_isa_level()), static_cast<int>(kinegen::cpu_isa_level()));
  for (const std::string& name : kinegen::compiled_robot_names()) {
    EXPECT_EQ(kinegen::load_robot(name)->batch_level(), kinegen::batch_isa_level()) << name;
  }
  // No kernels for a level above the CPU's: they would fault.
  if (kinegen::cpu_isa_level() != IsaLevel::Avx512) {
    EXPECT_EQ(kinegen::compiled_batch_kernels("ta40", IsaLevel::Avx512), nullptr);
  }
}

// The joint sines and cosines of baseline code, at the width chosen for this CPU:
// every count from 1 to 17 (whole vectors and remainders), against libm.
TEST(BatchKernels, DispatchedJointTrigonometryMatchesLibm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-7, 7);
  for (int count = 1; count <= 17; ++count) {
    std::vector<double> q(count), offset(count), s(count + 1, 42.0), c(count + 1, 42.0);
    for (int i = 0; i < count; ++i) q[i] = angle(rng), offset[i] = angle(rng) / 7;
    kinegen::detail::sincos_dispatched(q.data(), offset.data(), count, s.data(), c.data());
    for (int i = 0; i < count; ++i) {
      EXPECT_NEAR(s[i], std::sin(q[i] + offset[i]), 4e-16) << count << " angles, #" << i;
      EXPECT_NEAR(c[i], std::cos(q[i] + offset[i]), 4e-16) << count << " angles, #" << i;
    }
    EXPECT_EQ(s[count], 42.0) << "wrote past " << count << " angles";
    EXPECT_EQ(c[count], 42.0) << "wrote past " << count << " angles";
  }
}

// The analytic IK's atan2 of baseline code, at the width chosen for this CPU, in every quadrant.
TEST(BatchKernels, DispatchedAtan2MatchesLibm) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  for (int count = 1; count <= 17; ++count) {
    std::vector<double> y(count), x(count), out(count + 1, 42.0);
    for (int i = 0; i < count; ++i) y[i] = coordinate(rng), x[i] = i % 5 == 0 ? 0.0 : coordinate(rng);
    kinegen::detail::atan2_dispatched(y.data(), x.data(), count, out.data());
    for (int i = 0; i < count; ++i) EXPECT_NEAR(out[i], std::atan2(y[i], x[i]), 1e-15) << count << " values, #" << i;
    EXPECT_EQ(out[count], 42.0) << "wrote past " << count << " values";
  }
}

TEST(BatchKernels, LevelNamesGoBothWays) {
  for (IsaLevel l : {IsaLevel::Baseline, IsaLevel::Avx2, IsaLevel::Avx512}) {
    EXPECT_EQ(kinegen::isa_level_from_string(kinegen::to_string(l)), l);
  }
  EXPECT_FALSE(kinegen::isa_level_from_string("sse9").has_value());
}

}  // namespace
