// CheckReport as JSON and back (kinematics/check.hpp): how `kinegen check FILE`'s
// checker program hands its report over; every field, a note's quotes and
// backslashes as they were (the hand-printed JSON turned them into ').
#include <gtest/gtest.h>

#include <stdexcept>

#include "kinegen/kinematics/check.hpp"

namespace {

using namespace kinegen;

TEST(CheckReportJson, EveryFieldReadsBack) {
  CheckReport r;
  r.robot = "arm \"7\"";
  r.samples = 12;
  r.seed = 18446744073709551615ull;
  r.reach = 1234.5678901234567;
  r.tolerance = 1e-12;
  r.pass = true;
  FunctionAgreement f;
  f.function = "ik";
  f.max_abs_length = 1.25e-9;
  f.max_rel_length = 3.5e-13;
  f.max_abs_unitless = 0.1 + 0.2;
  f.mismatches = 3;
  f.missed = 1;
  f.exact_mismatches = 2;
  f.exact_solved = 5;
  f.note = "no \"closed form\" \\ here";
  f.pass = false;
  r.functions = {f, FunctionAgreement{"fk"}};
  const CheckReport back = check_report_from_json(check_report_json(r));
  EXPECT_EQ(back.robot, r.robot);
  EXPECT_EQ(back.samples, 12);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.reach, r.reach);
  EXPECT_EQ(back.tolerance, r.tolerance);
  EXPECT_TRUE(back.pass);
  ASSERT_EQ(back.functions.size(), 2u);
  const FunctionAgreement& b = back.functions[0];
  EXPECT_EQ(b.function, "ik");
  EXPECT_EQ(b.max_abs_length, f.max_abs_length);
  EXPECT_EQ(b.max_rel_length, f.max_rel_length);
  EXPECT_EQ(b.max_abs_unitless, f.max_abs_unitless);
  EXPECT_EQ(b.mismatches, 3);
  EXPECT_EQ(b.missed, 1);
  EXPECT_EQ(b.exact_mismatches, 2);
  EXPECT_EQ(b.exact_solved, 5);
  EXPECT_EQ(b.note, f.note);
  EXPECT_FALSE(b.pass);
  EXPECT_EQ(back.functions[1].function, "fk");
  EXPECT_EQ(back.functions[1].exact_mismatches, -1);
}

TEST(CheckReportJson, RefusesWhatIsNotAReport) {
  EXPECT_THROW(check_report_from_json("the checker crashed"), std::invalid_argument);
  EXPECT_THROW(check_report_from_json("{\"robot\": 3}"), std::invalid_argument);
}

}  // namespace
