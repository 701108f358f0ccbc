// Several measurement files read together (io/measurement_series.hpp): the
// same file twice (by name or through a link) refused, series joined into one
// campaign only when they measure the same, the messages naming the files as
// the caller does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "kinegen/io/measurement_series.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;
namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MeasurementSeries, TheSameFileTwiceIsRefused) {
  const fs::path dir = test_support::temp_dir("same");
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string();
  { std::ofstream(a) << "q\n"; }
  fs::create_symlink(a, b);
  EXPECT_EQ(message_of([&] { check_distinct_files({a, (dir / "c.csv").string()}); }), "");
  const std::string by_link = message_of([&] { check_distinct_files({a, b}, "--measurements"); });
  EXPECT_EQ(by_link.rfind("--measurements '" + a + "' and '" + b + "' are the same file", 0), 0u) << by_link;
  EXPECT_NE(message_of([&] { check_distinct_files({a, a}); }).find("measurements '"), std::string::npos);
}

TEST(MeasurementSeries, JoinedOnlyWhenTheyMeasureTheSame) {
  Measurements p, q;
  p.q = {Eigen::VectorXd::Zero(2)};
  p.position = {Eigen::Vector3d(1, 2, 3)};
  q = p;
  const Measurements all = joined_series({p, q});
  EXPECT_EQ(all.size(), 2u);
  EXPECT_EQ(all.position[1], Eigen::Vector3d(1, 2, 3));
  q.kind = Measurement::Pose;
  q.rotation = {Eigen::Vector3d::Zero()};
  EXPECT_EQ(message_of([&] {
              joined_series({p, q}, "series");
            }),
            "series: every file must measure the same (positions or poses)");
  q = p;
  q.position_sigma = {Eigen::Vector3d::Ones()};
  EXPECT_NE(message_of([&] {
              joined_series({p, q});
            }).find("either every file gives standard deviations or none does"),
            std::string::npos);
  EXPECT_EQ(joined_names({"a.csv", "b.csv"}), "a.csv, b.csv");
}

}  // namespace
