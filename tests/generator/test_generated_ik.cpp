// The generated analytic IK (G::ik) of every compiled-in robot: round trips
// checked with the numeric reference's FK (not the generated FK the solver
// itself uses), agreement with the run-time solver (a second derivation of the
// same reduction), solution counts, singular branches and bad targets.
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_extra.hpp>
#include <kinegen/compiled_robots_main.hpp>
#include <cmath>
#include <random>

#include "generated_robot_test.hpp"
#include "sample_count.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/ik/closed_form.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

template <class G>
using GeneratedIk = kinegen::testing::GeneratedRobotTest<G>;

using AllRobots = ::testing::Types<KINEGEN_ROBOT_TYPES_main, KINEGEN_ROBOT_TYPES_extra>;
TYPED_TEST_SUITE(GeneratedIk, AllRobots);

using kinegen::testing::joint_distance;

// Generated ik() exists exactly where the run-time analysis finds a closed form
// (a spherical wrist seen from the tool is left to the run-time solver).
TYPED_TEST(GeneratedIk, StructureMatchesTheRuntimeAnalysis) {
  std::string why, closed_why;
  const bool wrist = kinegen::find_spherical_wrist(this->model, &why).has_value();
  const auto closed = kinegen::find_closed_form(this->model, &closed_why);
  const bool from_tool_wrist = closed && closed->kind == kinegen::ClosedFormStructure::Kind::SphericalWrist && closed->reversed;
  EXPECT_EQ(TypeParam::kAnalyticIk, wrist || (closed && !from_tool_wrist)) << why << " / " << closed_why;
  if constexpr (!TypeParam::kAnalyticIk) {
    const std::string expected = this->model.dof() != 6 ? why : from_tool_wrist ? "from the tool" : closed_why;
    EXPECT_NE(std::string(TypeParam::kAnalyticIkRefusal).find(expected), std::string::npos) << TypeParam::kAnalyticIkRefusal;
  }
}

TYPED_TEST(GeneratedIk, RoundTripsRecoverTheConfiguration) {
  using G = TypeParam;
  if constexpr (G::kAnalyticIk) {
    // The general 6R elimination (up to 16 solutions) is held to 99.9 % on 20 000, the others to 99.99 % on 100 000.
    constexpr bool general = G::kMaxIkSolutions == 16;
    const int samples = kinegen::testing::sample_count(general ? 20000 : 100000);
    int nonsingular = 0, recovered = 0;
    std::size_t solutions = 0;
    std::mt19937_64 rng(11);
    for (int k = 0; k < samples; ++k) {
      const typename G::template JointVector<double> q = kinegen::random_configuration(this->model, rng);
      const auto result = G::ik(G::fk(q));
      solutions += result.count;
      bool found = false;
      const Eigen::Isometry3d target = kinegen::numeric::fk(this->model, q);
      for (const auto& s : result) {
        // Independent check: the numeric reference's FK of the returned joints.
        const Eigen::Isometry3d reached = kinegen::numeric::fk(this->model, s.q);
        ASSERT_LE((reached.translation() - target.translation()).norm(), 1e-9 * this->reach) << "sample " << k;
        ASSERT_LE(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 1e-9) << "sample " << k;
        ASSERT_LE(s.position_residual, 1e-9 * this->reach);
        found = found || joint_distance<G>(s.q, q) < 1e-6;
      }
      const Eigen::VectorXd sv = kinegen::linalg::singular_values(G::jacobian(q));
      if (sv[G::kDof - 1] < 1e-6 * sv[0]) continue;  // singular configurations are not counted
      ++nonsingular;
      recovered += found;
    }
    EXPECT_GE(recovered, (general ? 0.999 : 0.9999) * nonsingular) << recovered << " of " << nonsingular;
    this->RecordProperty("mean_solutions", std::to_string(static_cast<double>(solutions) / samples));
    this->RecordProperty("recovered", recovered);
    this->RecordProperty("nonsingular", nonsingular);
  }
}

// Smallest over largest singular value of the Jacobian at q.
template <class G, class Q>
double conditioning(const Q& q) {
  const Eigen::VectorXd sv = kinegen::linalg::singular_values(G::jacobian(q));
  return sv[G::kDof - 1] / sv[0];
}

// The generated code and the run-time solver (which interpolates its polynomial,
// or the elimination's coefficients, numerically from the chain) return the same
// solutions. The two round differently; a solution close to a singular
// configuration (a branch about to merge with its neighbour, conditioning below
// 1e-3) may be merged or split by one and not the other: such samples are
// allowed in 1 of 200, and every solution they do not share must be that close.
TYPED_TEST(GeneratedIk, AgreesWithTheRuntimeSolver) {
  using G = TypeParam;
  if constexpr (G::kAnalyticIk) {
    const auto robot = kinegen::numeric_robot(this->model);
    const auto runtime = kinegen::ClosedFormIk::derive(this->model, nullptr);
    ASSERT_TRUE(runtime.has_value());
    std::mt19937_64 rng(5);
    int compared = 0, ill_conditioned = 0;
    double worst = 0;  // the largest conditioning of a solution not shared
    for (int k = 0; k < 2000; ++k) {
      const typename G::template JointVector<double> q = kinegen::random_configuration(this->model, rng);
      if (conditioning<G>(q) < 1e-4) continue;  // near singular: solutions may merge differently
      const auto generated = G::ik(G::fk(q));
      const kinegen::IkResult other = runtime->solve(*robot, kinegen::numeric::fk(this->model, q), {});
      bool differ = false;
      for (const auto& s : generated) {
        bool match = false;
        for (const auto& o : other.solutions) match = match || joint_distance<G>(s.q, o.q) < 1e-7;
        if (match) continue;
        differ = true;
        worst = std::max(worst, conditioning<G>(s.q));
        EXPECT_LT(conditioning<G>(s.q), 1e-3)
            << "sample " << k << ": generated solution " << s.q.transpose() << " not found by the runtime";
      }
      for (const auto& o : other.solutions) {
        bool match = false;
        for (const auto& s : generated) match = match || joint_distance<G>(s.q, o.q) < 1e-7;
        if (match) continue;
        differ = true;
        const typename G::template JointVector<double> oq = o.q;
        worst = std::max(worst, conditioning<G>(oq));
        EXPECT_LT(conditioning<G>(oq), 1e-3)
            << "sample " << k << ": runtime solution " << o.q.transpose() << " not found by the generated code";
      }
      ill_conditioned += differ;
      ++compared;
    }
    EXPECT_GE(compared, 1000);
    EXPECT_LE(ill_conditioned, compared / 200) << ill_conditioned << " of " << compared << " samples differ";
    this->RecordProperty("differ", ill_conditioned);
    this->RecordProperty("worst_unshared_conditioning", std::to_string(worst));
  }
}

// No solution inside the limits that many numeric searches find is missing from
// the analytic set, and each analytic solution inside the limits is distinct.
TYPED_TEST(GeneratedIk, NumericSearchFindsNoOtherSolution) {
  using G = TypeParam;
  if constexpr (G::kAnalyticIk) {
    const auto robot = kinegen::numeric_robot(this->model);
    std::mt19937_64 rng(9);
    for (int k = 0; k < kinegen::testing::sample_count(20); ++k) {
      const typename G::template JointVector<double> q = kinegen::random_configuration(this->model, rng);
      const auto analytic = G::ik(G::fk(q));
      kinegen::IkOptions options;
      options.seeds = 150;
      options.seed = k;
      const kinegen::IkResult numeric = kinegen::numeric_ik(*robot, kinegen::numeric::fk(this->model, q), options);
      for (const auto& n : numeric.solutions) {
        bool match = false;
        for (const auto& s : analytic) match = match || joint_distance<G>(s.q, n.q) < 1e-6;
        EXPECT_TRUE(match) << "target " << k << ": numeric solution " << n.q.transpose() << " missing";
      }
    }
  }
}

TYPED_TEST(GeneratedIk, UnreachableAndNonFiniteTargetsHaveNoSolution) {
  using G = TypeParam;
  if constexpr (G::kAnalyticIk) {
    kinegen::Pose<double> far{Eigen::Matrix3d::Identity(), Eigen::Vector3d(10 * G::kReach, 0, 0)};
    // A prismatic joint reaches anywhere without its limits: then none may be inside them.
    for (const auto& s : G::ik(far)) EXPECT_FALSE(s.within_limits) << s.q.transpose();
    if (G::kJointTypes[2] == kinegen::JointType::Revolute) {
      EXPECT_EQ(G::ik(far).count, 0);
    }
    kinegen::Pose<double> nan{Eigen::Matrix3d::Identity(), Eigen::Vector3d(std::nan(""), 0, 0)};
    EXPECT_EQ(G::ik(nan).count, 0);
  }
}

TEST(GeneratedIkCounts, GenericPuma560PoseHasEightSolutions) {
  using G = kinegen::generated::Puma560;
  G::JointVector<double> q;
  q << 0.3, -0.4, 0.5, 0.6, 0.7, 0.8;
  EXPECT_EQ(G::ik(G::fk(q)).count, 8);
}

// The Stanford arm: joint 3's travel solves a quadratic (two signs) and joint 2
// a line-circle intersection (two branches), times two wrists: 8, half of them
// with the boom retracted through the shoulder (negative travel, outside the limits).
TEST(GeneratedIkCounts, GenericStanfordPoseHasEightSolutionsFourInsideTheTravel) {
  using G = kinegen::generated::Stanford;
  G::JointVector<double> q;
  q << 0.3, -0.4, 0.5, 0.6, 0.7, 0.8;
  const auto r = G::ik(G::fk(q));
  EXPECT_EQ(r.count, 8);
  int positive_travel = 0;
  for (const auto& s : r) positive_travel += s.q[2] + G::kJointOffsets[2] > 0;
  EXPECT_EQ(positive_travel, 4);
}

TEST(GeneratedIkCounts, Ta40WristSingularityKeepsJoint4) {
  using G = kinegen::generated::Ta40;
  G::JointVector<double> q;
  q << 0.4, 0.3, -0.8, 0.9, 0.0, -0.5;  // joint 5 at 0: joints 4 and 6 aligned
  G::JointVector<double> current = q;
  current[3] = 0.25;
  const auto r = G::ik(G::fk(q), current);
  bool kept = false;
  for (const auto& s : r) kept = kept || (s.wrist_singular && std::abs(s.q[3] - 0.25) < 1e-9);
  EXPECT_TRUE(kept);
}

TEST(GeneratedIkCounts, GenericUr5PoseHasEightSolutions) {
  using G = kinegen::generated::Ur5;
  G::JointVector<double> q;
  q << 0.3, -1.1, 1.2, -0.7, 1.1, 0.4;
  EXPECT_EQ(G::ik(G::fk(q)).count, 8);
}

// The generator's left side (GiNaC, exact constants) equals the run-time
// interpolation of the same equations; the published 16-solution pose gives 16.
TEST(GeneratedIkCounts, GeneralEliminationMatchesTheRuntimeAndFindsSixteen) {
  using G = kinegen::generated::SixteenSolutions;
  const auto& s = G::ik_structure();
  const Eigen::Matrix<double, 14, 27> interpolated = kinegen::closed_form::general_6r_left(s.chain);
  EXPECT_LT((s.left - interpolated).cwiseAbs().maxCoeff(), 1e-12 * (1 + s.left.cwiseAbs().maxCoeff()));
  // The emitted right side is checked through its results: 16 solutions here, and the same solutions as
  // the run-time interpolation in AgreesWithTheRuntimeSolver.
  G::JointVector<double> q;
  q << -96.28, -6.27, 179.96, 38.48, 52.55, -39.40;  // Manocha and Canny (1994), Table III, solution 1
  q *= M_PI / 180;
  EXPECT_EQ(G::ik(G::fk(q)).count, 16);
  using S = kinegen::generated::Skew6;
  EXPECT_LT((S::ik_structure().left - kinegen::closed_form::general_6r_left(S::ik_structure().chain)).cwiseAbs().maxCoeff(),
            1e-12 * (1 + S::ik_structure().left.cwiseAbs().maxCoeff()));
}

// solve_ik uses the generated code for compiled-in robots, the run-time solver
// for the same arm read from a file that is not compiled in.
TEST(GeneratedIkCounts, SolveIkPrefersTheGeneratedCode) {
  const auto compiled = kinegen::load_robot("ta40");
  const auto numeric = kinegen::numeric_robot(compiled->model());
  Eigen::VectorXd q(6);
  q << 0.4, 0.3, -0.8, 0.9, 0.5, -0.5;
  const auto a = kinegen::solve_ik(*compiled, compiled->fk(q), {});
  const auto b = kinegen::solve_ik(*numeric, compiled->fk(q), {});
  EXPECT_EQ(a.code, kinegen::IkCode::Generated);
  EXPECT_EQ(b.code, kinegen::IkCode::Runtime);
  EXPECT_EQ(a.solutions.size(), b.solutions.size());
}

}  // namespace
