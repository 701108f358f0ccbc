// Real data, no instrument: MUKCa's Franka Pandas (../shared/data/realdata/
// mukca_sockets, development robots only). A ball on the flange pushed into
// two sockets 50 mm apart at unknown places; fit on one placement of the
// tool, judged on the robot's other placements against the source's own
// calibrated URDF, evaluated here the same way. The source fit on "front"
// where its config.yaml says (panda_6, panda_7); so do we, on every robot,
// with the relevance prior (calibrate --points' default).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/registry/registry.hpp"
#include "real_data.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;

const fs::path kData = fs::path(KINEGEN_SOURCE_DIR) / "../shared/data/realdata/mukca_sockets";

// hole_0.csv and hole_1.csv of a placement (no header, radians) as sockets "<tag>0", "<tag>1".
void add_placement(const fs::path& dir, const std::string& tag, int dof, PointContacts& out) {
  for (int h = 0; h < 2; ++h) {
    std::ifstream in(dir / ("hole_" + std::to_string(h) + ".csv"));
    ASSERT_TRUE(in) << dir;
    out.names.push_back(tag + std::to_string(h));
    for (std::string line; std::getline(in, line);) {
      if (line.find_first_not_of(" \r") == std::string::npos) continue;
      std::stringstream cells(line);
      Eigen::VectorXd q(dof);
      for (int i = 0; i < dof; ++i) {
        std::string cell;
        std::getline(cells, cell, ',');
        q[i] = std::stod(cell);
      }
      out.q.push_back(q);
      out.point.push_back(static_cast<int>(out.names.size()) - 1);
      out.line.push_back(0);
    }
  }
}

struct Figures {
  double spread = 0, distance = 0;  // RMS over the held-out placements (mm)
};

Figures figures(const Robot& robot, const Eigen::VectorXd& eps, const PointContacts& held, const std::vector<KnownDistance>& d) {
  const PointEvaluation e = evaluate_points(robot, eps, held, d);
  Figures f;
  f.spread = 1e3 * e.spread_rms;
  for (const DistanceError& x : e.distances) f.distance += x.error * x.error;
  f.distance = 1e3 * std::sqrt(f.distance / e.distances.size());
  return f;
}

// One robot: fit on its front placement with `prior`, judged on the others.
struct Comparison {
  Figures before, source, ours;
  PointCalibration fit;
};

Comparison compare(const std::string& name, Prior prior) {
  const auto nominal = load_robot((kData / "urdf/panda.urdf").string(), "panda_link0", "ball_link");
  const auto theirs =
      load_robot((kData / "calibrated_urdf" / name / "panda_calibrated.urdf").string(), "panda_link0", "ball_link");
  std::vector<fs::path> placements;
  for (const auto& e : fs::directory_iterator(kData / "data" / name)) placements.push_back(e.path());
  std::sort(placements.begin(), placements.end());
  // Fit on the front (centre) placement, as the source did where its
  // calibrated_urdf/<robot>/config.yaml says (panda_6, panda_7: "front");
  // hold out the others.
  const auto front = std::find_if(placements.begin(), placements.end(), [](const fs::path& p) {
    const std::string n = p.filename().string();
    return n == "front" || n == "front_center" || n == "frontcenter";
  });
  if (placements.size() < 2 || front == placements.end()) throw std::runtime_error(name + ": no front placement and another");
  std::iter_swap(placements.begin(), front);
  PointContacts fit, held;
  add_placement(placements[0], "fit", 7, fit);
  std::vector<KnownDistance> held_distances;
  for (std::size_t p = 1; p < placements.size(); ++p) {
    const std::string tag = placements[p].filename().string() + "_";
    add_placement(placements[p], tag, 7, held);
    held_distances.push_back({tag + "0", tag + "1", 0.05});
  }
  CalibrationOptions options;
  options.prior = prior;
  Comparison c{{}, {}, {}, calibrate_with_fixed_points(*nominal, fit, {{"fit0", "fit1", 0.05}}, options)};
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.fit.arm.errors.size());
  c.before = figures(*nominal, zero, held, held_distances);
  c.source = figures(*theirs, zero, held, held_distances);
  c.ours = figures(*nominal, c.fit.arm.errors, held, held_distances);
  std::printf("%s, prior %s: fit on %s (%zu rows, spread %.3f -> %.3f mm); %zu held-out placements, %zu rows\n", name.c_str(),
              to_string(prior), placements[0].filename().c_str(), fit.size(), 1e3 * c.fit.arm.rms_before,
              1e3 * c.fit.arm.rms_after, placements.size() - 1, held.size());
  std::printf("  held-out spread RMS (mm): nominal %.3f, source's calibrated URDF %.3f, kinegen %.3f\n", c.before.spread,
              c.source.spread, c.ours.spread);
  std::printf("  held-out distance error RMS (mm): nominal %.3f, source's calibrated URDF %.3f, kinegen %.3f\n",
              c.before.distance, c.source.distance, c.ours.distance);
  return c;
}

const char* const kDevelopment[] = {"panda_2", "panda_3", "panda_4", "panda_6", "panda_7"};

class MukcaSockets : public ::testing::TestWithParam<const char*> {};

TEST_P(MukcaSockets, MatchesTheSourcesCalibratedUrdfOnHeldOutPlacements) {
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(kData), kData.string());
  const Comparison c = compare(GetParam(), Prior::Relevance);  // the CLI's default for contacts
  EXPECT_TRUE(c.fit.arm.converged());
  // Measured: 9 of the 10 figures below the source's, panda_3's spread 1 %
  // above (docs/fixed-points.md). Each within 2 % of it, and a tenth of the nominal arm's.
  EXPECT_LT(c.ours.spread, 1.02 * c.source.spread);
  EXPECT_LT(c.ours.distance, 1.02 * c.source.distance);
  EXPECT_LT(c.ours.spread, 0.1 * c.before.spread);
  // The prior holds what the contacts barely determine (panda_3: the joint
  // frames' z offsets and eps_x6; least squares gives eps_p6 a stddev of 0.07 rad).
  EXPECT_FALSE(c.fit.arm.held_by_prior.empty());
  EXPECT_LT(c.fit.arm.effective_parameters, c.fit.arm.prior_parameters);
}

// Over the five robots: below the source on average, and below least squares
// (the prior is what brings the figures under the source's).
TEST(MukcaSocketsOverall, TheRelevancePriorBeatsTheSourceAndLeastSquares) {
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(kData), kData.string());
  double relevance = 0, least_squares = 0;
  int below = 0;
  for (const char* name : kDevelopment) {
    const Comparison r = compare(name, Prior::Relevance), l = compare(name, Prior::None);
    relevance += r.ours.spread / r.source.spread + r.ours.distance / r.source.distance;
    least_squares += l.ours.spread / l.source.spread + l.ours.distance / l.source.distance;
    below += (r.ours.spread < r.source.spread) + (r.ours.distance < r.source.distance);
  }
  relevance /= 10, least_squares /= 10;
  std::printf("mean ratio to the source's figures: relevance prior %.3f, least squares %.3f; %d of 10 below\n", relevance,
              least_squares, below);
  EXPECT_LT(relevance, 0.9);
  EXPECT_LT(relevance, least_squares - 0.05);
  EXPECT_GE(below, 9);
}

INSTANTIATE_TEST_SUITE_P(Development, MukcaSockets, ::testing::ValuesIn(kDevelopment));

}  // namespace
