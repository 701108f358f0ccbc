// Every turn of every joint: the 2 pi copies of IK solutions within the limits,
// the copy nearest the current configuration, and a chooser in which no
// distance outweighs a rule (issue 26 item 1).
#include <gtest/gtest.h>

#include <set>

#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/ik/check_ik.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using kinegen::IkOptions;
using kinegen::IkResult;
using kinegen::IkSolution;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

// The case: the UR5 (limits +-360 deg) at q with q6 - 2 pi as its current configuration.
TEST(IkTurns, CurrentConfigurationIsChosenIncludingItsTurn) {
  const auto robot = kinegen::load_robot("ur5");
  const Eigen::VectorXd q = vec({0.3, -1.2, 1.4, -0.5, 1.1, 0.7});
  Eigen::VectorXd current = q;
  current[5] -= 2 * M_PI;
  IkOptions options;
  options.current = current;
  const IkResult r = kinegen::solve_ik(*robot, robot->fk(q), options);
  const int chosen = kinegen::choose_solution(robot->model(), r, options.current);
  ASSERT_GE(chosen, 0);
  EXPECT_LT((r.solutions[chosen].q - current).cwiseAbs().maxCoeff(), 1e-9) << r.solutions[chosen].q.transpose();
  for (const IkSolution& s : r.solutions) EXPECT_TRUE(s.within_limits);
}

TEST(IkTurns, EveryCopyWithinTheLimitsIsListedAndOnTheTarget) {
  const auto robot = kinegen::load_robot("ur5");
  const auto& model = robot->model();
  const Eigen::Isometry3d target = robot->fk(vec({0.3, -1.2, 1.4, -0.5, 1.1, 0.7}));
  const IkResult principal = kinegen::solve_ik(*robot, target, {});
  ASSERT_EQ(principal.solutions.size(), 8u);
  const IkResult all = kinegen::all_turns(*robot, target, principal, false);
  // Every joint spans two turns and no solution value is on a limit: 2 copies per joint.
  EXPECT_EQ(all.solutions.size(), 8u * 64u);
  std::set<std::vector<long long>> distinct;
  for (const IkSolution& s : all.solutions) {
    EXPECT_TRUE(s.within_limits);
    EXPECT_LT(s.position_residual, 1e-9 * model.reach());
    EXPECT_LT(s.rotation_residual, 1e-9);
    const Eigen::Isometry3d reached = robot->fk(s.q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-9 * model.reach());
    std::vector<long long> key;
    for (int i = 0; i < s.q.size(); ++i) key.push_back(std::llround(s.q[i] * 1e6));
    distinct.insert(key);
  }
  EXPECT_EQ(distinct.size(), all.solutions.size());
  // With a current configuration the chosen copy of every turn set is the nearest one.
  Eigen::VectorXd current = vec({0.3, -1.2, 1.4, -0.5, 1.1, 0.7});
  current[0] -= 2 * M_PI;
  const int chosen = kinegen::choose_solution(model, all, current);
  EXPECT_LT((all.solutions[chosen].q - current).norm(), 1e-9);
}

TEST(IkTurns, NarrowLimitsKeepOneCopyAndContinuousJointsAreRefused) {
  const auto robot = kinegen::load_robot("ta40");
  const auto& model = robot->model();
  Eigen::VectorXd q = (model.lower_limits() + model.upper_limits()) / 2;
  const Eigen::Isometry3d target = robot->fk(q);
  const IkResult principal = kinegen::solve_ik(*robot, target, {});
  const IkResult all = kinegen::all_turns(*robot, target, principal, false);
  std::size_t expected = 0;  // the solutions' copies inside limits narrower than a turn: at most one per joint
  for (const IkSolution& s : principal.solutions) {
    std::size_t n = 1;
    for (int i = 0; i < model.dof(); ++i) {
      const auto& j = model.joints[i];
      int copies = 0;
      for (int k = -3; k <= 3; ++k)
        copies += s.q[i] + 2 * M_PI * k >= j.lower - 1e-12 && s.q[i] + 2 * M_PI * k <= j.upper + 1e-12;
      n *= std::max(copies, 1);
    }
    expected += n;
  }
  EXPECT_EQ(all.solutions.size(), expected);
  kinegen::ChainModel endless = model;
  endless.joints[5].lower = -INFINITY;
  endless.joints[5].upper = INFINITY;
  const auto numeric = kinegen::numeric_robot(endless);
  EXPECT_THROW(kinegen::all_turns(*numeric, target, principal, false), std::invalid_argument);
  EXPECT_DOUBLE_EQ(kinegen::nearest_turn(endless.joints[5], 0.5, 100.0), 0.5);  // no limits: the value stays
}

// Prismatic travels in mm make distances of thousands: a preference must still win.
TEST(IkTurns, NoDistanceOutweighsAPreference) {
  kinegen::ChainModel model = kinegen::load_robot("stanford")->model();
  model.ik_preferences = {kinegen::IkPreference::WristNoFlip};
  IkResult r;
  IkSolution keeps, flips;
  keeps.q = vec({0, 0, 0, 0, 0.5, 0});
  flips.q = vec({0, 0, 5000, 0, -0.5, 0});
  keeps.within_limits = flips.within_limits = true;
  r.solutions = {flips, keeps};
  EXPECT_EQ(kinegen::choose_solution(model, r, flips.q), 1);
  // Out of limits still loses to in limits, whatever the preferences and distances.
  r.solutions[1].within_limits = false;
  EXPECT_EQ(kinegen::choose_solution(model, r, keeps.q), 0);
  // Both keep the wrist now: the distance decides, weighted per joint. Joint 3 weighed 0 leaves joint 5's 0.02 against 0.08.
  r.solutions[1].within_limits = true;
  r.solutions[0].q[4] = 0.4;
  const Eigen::VectorXd current = vec({0, 0, 0, 0, 0.42, 0});
  EXPECT_EQ(kinegen::choose_solution(model, r, current), 1);
  EXPECT_EQ(kinegen::choose_solution(model, r, current, vec({1, 1, 0, 1, 1, 1})), 0);
  // Only the weights' ratios count: huge finite ones do not overflow into a tie.
  EXPECT_EQ(kinegen::choose_solution(model, r, current, vec({1e308, 1e308, 0, 1e308, 1e308, 1e308})), 0);
  EXPECT_EQ(kinegen::choose_solution(model, r, current, vec({1e308, 1e308, 1e308, 1e308, 1e308, 1e308})), 1);
  EXPECT_THROW(kinegen::choose_solution(model, r, keeps.q, vec({1, 1})), std::invalid_argument);
}

}  // namespace

namespace {

// The UR5's generated robot with one solution of every target lost.
class LosesASolution final : public kinegen::Robot {
 public:
  LosesASolution() : inner_(kinegen::load_robot("ur5")) {}
  const kinegen::ChainModel& model() const override { return inner_->model(); }
  const char* backend() const override { return "generated"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return inner_->fk(q); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return inner_->jacobian(q); }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override { return inner_->frames(q); }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& e) const override {
    return inner_->fk_errors(q, e);
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override { return inner_->error_jacobian(q); }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override { return inner_->link_transforms(q); }
  std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                     double tolerance, std::string* note = nullptr) const override {
    auto all = inner_->analytic_ik(target, current, tolerance, note);
    if (all && !all->empty()) all->erase(all->begin());
    return all;
  }
  std::string_view analytic_ik_method() const override { return inner_->analytic_ik_method(); }

 private:
  std::unique_ptr<kinegen::Robot> inner_;
};

// kinegen check's IK entry (issue 26 item 5) passes for the generated solver and fails when it loses solutions.
TEST(IkCheck, GeneratedIkAgreesWithTheRuntimeSolverAndALostSolutionFails) {
  const auto ur5 = kinegen::load_robot("ur5");
  const kinegen::FunctionAgreement good = kinegen::check_ik(*ur5, 100, 3);
  EXPECT_TRUE(good.pass) << good.max_rel_length << " " << good.mismatches << " " << good.missed;
  EXPECT_TRUE(good.note.empty());
  EXPECT_LE(good.max_rel_length, 1e-9);
  const kinegen::FunctionAgreement bad = kinegen::check_ik(LosesASolution(), 100, 3);
  EXPECT_FALSE(bad.pass);
  EXPECT_GT(bad.mismatches, 90);
  const kinegen::FunctionAgreement none = kinegen::check_ik(*kinegen::load_robot("panda"), 10, 3);
  EXPECT_TRUE(none.pass);
  EXPECT_FALSE(none.note.empty());
}

}  // namespace
