// kinegen ik's answer as JSON and text (ik/ik_output.hpp): what the CLI prints.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/ik_output.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

TEST(IkOutput, JsonAndTextSayEverySolutionAndTheChosenOne) {
  const auto robot = load_robot("ur5");
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.3, -1.1, 1.2, -0.4, 0.9, 0.2).finished();
  const IkResult result = solve_ik(*robot, robot->fk(q), {});
  ASSERT_TRUE(result.reachable);
  const int chosen = choose_solution(robot->model(), result, q, {});
  const auto j = nlohmann::json::parse(ik_result_json(robot->model(), result, chosen, "", false));
  EXPECT_EQ(j["robot"], "ur5");
  EXPECT_EQ(j["units"]["angle"], "rad");
  EXPECT_EQ(j["solutions"].size(), result.solutions.size());
  EXPECT_EQ(j["chosen"], chosen);
  EXPECT_EQ(j["unreachable"], "");
  const std::vector<double> chosen_q = j["solutions"][chosen]["q"];
  const Eigen::VectorXd qc = Eigen::Map<const Eigen::VectorXd>(chosen_q.data(), 6);
  EXPECT_LT((robot->fk(qc).translation() - robot->fk(q).translation()).norm(), 1e-9);  // the chosen solution reaches the target
  const std::string text = ik_result_text(robot->model(), result, chosen, "cal.yaml");
  EXPECT_NE(text.find(std::to_string(result.solutions.size()) + " solution(s)"), std::string::npos) << text;
  EXPECT_NE(text.find("refined on the calibrated arm cal.yaml"), std::string::npos) << text;
  EXPECT_NE(text.find("chosen: " + std::to_string(chosen + 1) + " (*)"), std::string::npos) << text;
}

TEST(IkOutput, AnUnreachableTargetSaysHowFar) {
  const auto robot = load_robot("ur5");
  IkResult result;
  result.distance_outside = 0.25;
  EXPECT_EQ(ik_result_text(robot->model(), result, -1, ""), "ur5: unreachable: the target lies 0.25 m outside the workspace\n");
  EXPECT_EQ(nlohmann::json::parse(ik_result_json(robot->model(), result, -1, "", false))["unreachable"], "position");
  result.distance_outside = 0;
  EXPECT_EQ(nlohmann::json::parse(ik_result_json(robot->model(), result, -1, "", false))["unreachable"], "orientation");
}

}  // namespace
