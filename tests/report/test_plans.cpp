// plan-poses' workflows (report/plans.hpp) and simulate --loop's postures
// (report/simulation.hpp: draw_loop_postures): the files they write read back
// as the plan, and what they print says what was planned.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/report/plans.hpp"
#include "kinegen/report/simulation.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;
namespace fs = std::filesystem;

TEST(Plans, AChainAndFixedPoints) {
  const fs::path dir = test_support::temp_dir("chain");
  const auto robot = load_robot("ur5");
  const report::RunOutput chain =
      report::plan_chain_poses(robot->model(), Measurement::Position, 12, ObservabilityIndex::O1, 3, (dir / "plan.csv").string());
  EXPECT_EQ(read_configurations((dir / "plan.csv").string(), robot->model()).size(), 12u);
  EXPECT_EQ(chain.json["poses"], 12);
  EXPECT_EQ(chain.json["criterion"], "O1");
  EXPECT_GT(chain.json["planned"]["O1"].get<double>(), 0);
  EXPECT_NE(chain.text.find("ur5: 12 poses maximizing O1 for position measurements"), std::string::npos) << chain.text;

  const std::vector<NamedPoint> points = {{"a", {0.4, 0.1, 0.3}}, {"b", {0.3, -0.2, 0.4}}};
  const report::RunOutput fixed = report::plan_fixed_point_poses(robot->model(), points, 8, 1, (dir / "contacts.csv").string());
  const PointContacts read = read_point_contacts((dir / "contacts.csv").string(), robot->model());
  EXPECT_EQ(read.size(), 16u);
  EXPECT_EQ(read.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(fixed.json["per_point"], 8);
  EXPECT_EQ(fixed.json["units"]["length"], "m");
  // A count the planner refuses names its argument; nothing is written.
  EXPECT_THROW(
      report::plan_chain_poses(robot->model(), Measurement::Position, 0, ObservabilityIndex::O1, 3, (dir / "none.csv").string()),
      std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "none.csv"));
}

TEST(Plans, ALoopsPosturesAreSeen) {
  const fs::path dir = test_support::temp_dir("loop");
  const TreeModel tree = load_urdf_tree(std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf");
  const TreeChain loop = tree_chain(tree, "camera_optical_frame", "right_board");
  ViewLimits limits;
  limits.normal = Eigen::Vector3d(0, 0, -1);
  const LoopView view(tree, loop, limits, rest_posture(tree, {}));
  const report::RunOutput plan =
      report::plan_loop_postures(view, tree, loop, 6, ObservabilityIndex::O1, 2, (dir / "p.csv").string());
  EXPECT_EQ(plan.json["poses"], 6);
  EXPECT_EQ(plan.json["loop"]["a"], "camera_optical_frame");
  EXPECT_NE(plan.text.find("candidates: "), std::string::npos);

  std::mt19937_64 rng(4);
  // The planned file as configurations: every one seen, none refused.
  const report::DrawnPostures given = report::draw_loop_postures(view, tree, loop, (dir / "p.csv").string(), 0, false, rng);
  ASSERT_EQ(given.q.size(), 6u);
  EXPECT_EQ(given.view["outside_view_limits"], 0);
  EXPECT_TRUE(given.warnings.empty());
  for (const auto& q : given.q) EXPECT_EQ(view.check(q), ViewRefusal::None);
  const report::DrawnPostures drawn = report::draw_loop_postures(view, tree, loop, "", 5, false, rng);
  ASSERT_EQ(drawn.q.size(), 5u);
  for (const auto& q : drawn.q) EXPECT_EQ(view.check(q), ViewRefusal::None);
  EXPECT_EQ(drawn.text.rfind("view limits: ", 0), 0u);
  const report::DrawnPostures anywhere = report::draw_loop_postures(view, tree, loop, "", 5, true, rng);
  EXPECT_EQ(anywhere.q.size(), 5u);
  EXPECT_TRUE(anywhere.view.is_null());
}

}  // namespace
