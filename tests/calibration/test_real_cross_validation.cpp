// Cross-validation by session on the real UR10 (IPA dataset, development
// series B, C and D: three tracker set-ups, positions in the tracker's frame):
// each series held out in turn, every level fitted on the other two with
// their own frames, the held-out series registered in closed form.
// KINEGEN_REAL_DATA names the data's folder where ../shared/data/realdata is not beside the source tree.
#include <gtest/gtest.h>

#include <cstdio>

#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/io/tracker_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "real_data.hpp"

namespace {

using namespace kinegen;

TEST(RealCrossValidation, Ur10SeriesHeldOutInTurnRecommendTheFullModel) {
  const auto dir = test_support::real_data_dir() / "ipa_ur10_landgraf";
  KINEGEN_REQUIRE_REAL_DATA(std::filesystem::exists(dir / "Series_D"), dir.string());
  const auto robot = load_robot(std::string(KINEGEN_SOURCE_DIR) + "/examples/python/ur10.yaml");
  const TrackerFormat format =
      read_tracker_format(std::string(KINEGEN_SOURCE_DIR) + "/examples/tracker/ipa_ur10_position.yaml", robot->model());
  std::vector<Measurements> sessions;
  const std::vector<std::string> names = {"Series_B/measurements_joint_configurations.csv",
                                          "Series_C/measurements_random_poses.csv", "Series_D/measurements_iso_cubes.csv"};
  for (const std::string& name : names)
    sessions.push_back(read_tracker_measurements((dir / name).string(), robot->model(), format, nullptr));
  const SessionCrossValidation cv = cross_validate_sessions(*robot, sessions, names, {}, SessionFrame::Sensor);
  for (std::size_t s = 0; s < names.size(); ++s) {
    std::printf("%-48s nominal %.4f", names[s].c_str(), cv.nominal[s].error.rms);
    for (const LevelScores& l : cv.levels) std::printf("  %s %.4f", l.level.c_str(), l.sessions[s].error.rms);
    std::printf(" mm\n");
  }
  ASSERT_EQ(cv.levels.size(), 3u);
  const LevelScores& geometric = cv.levels[2];
  EXPECT_TRUE(geometric.holds);
  EXPECT_EQ(cv.recommended, "geometric");
  for (std::size_t s = 0; s < names.size(); ++s)
    EXPECT_LT(geometric.sessions[s].error.rms, 0.95 * cv.nominal[s].error.rms) << names[s];
  EXPECT_LT(geometric.mean_rms, 0.8);  // mm (0.742); within a session (Series A, even/odd rows) the geometric model leaves 0.44
}

}  // namespace
