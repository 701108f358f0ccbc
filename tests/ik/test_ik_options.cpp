// IkOptions::validate (ik.hpp): the options' rules before any work, each
// message naming the field, what was expected and what was given.
#include <gtest/gtest.h>

#include <string>

#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

std::string why_not(const IkOptions& options, const ChainModel& model) {
  std::string why;
  EXPECT_FALSE(options.validate(model, &why));
  return why;
}

TEST(IkOptionsValidate, AcceptsTheDefaultsAndRefusesEachBadField) {
  const auto ur5 = load_robot("ur5"), panda = load_robot("panda");
  std::string why;
  EXPECT_TRUE(IkOptions{}.validate(ur5->model(), &why)) << why;
  IkOptions o;
  o.weights = Eigen::VectorXd::Ones(6);
  o.weights[5] = -1;
  EXPECT_EQ(why_not(o, ur5->model()), "weights: every weight must be 0 or more, got -1 for joint 6");
  o.weights = Eigen::VectorXd::Ones(2);
  EXPECT_EQ(why_not(o, ur5->model()), "weights: expected 6 values (one per joint of ur5), got 2");
  o = {};
  o.current = Eigen::VectorXd::Zero(6);
  (*o.current)[2] = NAN;
  EXPECT_EQ(why_not(o, ur5->model()), "current: expected finite values, got nan for joint 3");
  o = {};
  o.free_value = 0.3;
  EXPECT_EQ(why_not(o, ur5->model()), "free_value: expected a 7-joint arm (a free joint to hold), got ur5 with 6 joints");
  EXPECT_TRUE(o.validate(panda->model(), &why)) << why;
  o.free_joint = 7;
  EXPECT_EQ(why_not(o, panda->model()),
            "free_joint: expected -1 (the robot file's or the chosen one) or a joint index 0 to 6, got 7");
  o = {};
  o.seeds = 0;
  EXPECT_EQ(why_not(o, ur5->model()), "seeds: expected 1 or more, got 0");
  o = {};
  o.tolerance = 0;
  EXPECT_EQ(why_not(o, ur5->model()), "tolerance: expected a number above 0, got 0");
}

}  // namespace
