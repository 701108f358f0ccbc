// Calibration without an instrument, from the command line: a real Panda of
// MUKCa (panda_7, development data) fit on its "front" placement and
// validated on "right"; the source's calibrated URDF validated the same way;
// planned contacts; the model's account of what fixed points identify.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calibration_schema.hpp"
#include "process.hpp"
#include "real_data.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kMukca = fs::path(KINEGEN_SOURCE_DIR) / "../shared/data/realdata/mukca_sockets";

using test_support::kinegen;

using test_support::temp_dir;

// A placement's hole_0.csv and hole_1.csv as one contacts file, points <tag>0 and <tag>1.
void write_contacts(const fs::path& placement, const std::string& tag, const fs::path& out) {
  std::ofstream o(out);
  o << "q1,q2,q3,q4,q5,q6,q7,point\n";
  for (int h = 0; h < 2; ++h) {
    std::ifstream in(placement / ("hole_" + std::to_string(h) + ".csv"));
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) o << line << "," << tag << h << "\n";
    }
  }
}

TEST(CliPoints, RealPandaCalibratesAtTwoSocketsAndValidatesOnAnotherPlacement) {
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(kMukca), kMukca.string());
  const fs::path dir = temp_dir("panda_7");
  write_contacts(kMukca / "data/panda_7/front", "s", dir / "front.csv");
  write_contacts(kMukca / "data/panda_7/right", "r", dir / "right.csv");
  const std::string urdf = (kMukca / "urdf/panda.urdf").string() + " --base panda_link0 --tip ball_link";
  const auto fit = kinegen("calibrate " + urdf + " --points " + (dir / "front.csv").string() + " --distance s0,s1,0.05 --out " +
                           (dir / "cal.urdf").string() + " --report " + (dir / "report").string() + " --json");
  ASSERT_EQ(fit.code, 0) << fit.out;
  const auto j = nlohmann::json::parse(fit.out);
  EXPECT_EQ(j["mode"], "fixed-points");
  test_support::expect_calibration_schema(fit.out, "calibrate --points");
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_EQ(j["points"].size(), 2u);
  EXPECT_LT(j["residuals"]["rms_after"].get<double>(), 0.1 * j["residuals"]["rms_before"].get<double>());
  EXPECT_LT(std::abs(j["fixed_points"]["after"]["distances"][0]["error"].get<double>()), 1e-4);
  bool base_explained = false;
  for (const auto& p : j["eliminated"]) base_explained |= p["name"] == "eps_x0" && p["rule"] == "fixed-points";
  EXPECT_TRUE(base_explained) << j["eliminated"].dump(1);
  EXPECT_TRUE(fs::exists(dir / "report/report.html"));
  // The relevance prior is the default for contacts: it says how many
  // parameters the contacts determine and which it held at nominal.
  EXPECT_EQ(j["prior"]["kind"], "relevance");
  EXPECT_LT(j["prior"]["effective_parameters"].get<double>(), j["identifiable"].get<double>());
  EXPECT_FALSE(j["prior"]["held_at_nominal"].empty());
  EXPECT_NE(test_support::text_of(dir / "report/report.html").find("relevance prior: the data determine"), std::string::npos);

  const std::string held = " --points " + (dir / "right.csv").string() + " --distance r0,r1,0.05 --json";
  const auto ours = kinegen("validate " + urdf + " --calibration " + (dir / "cal.urdf").string() + held);
  ASSERT_EQ(ours.code, 0) << ours.out;
  const auto v = nlohmann::json::parse(ours.out);
  for (const char* p : {"r0", "r1"}) {
    EXPECT_GT(v["calibrated"]["points"][p]["count"].get<int>(), 25);
    EXPECT_LT(v["calibrated"]["points"][p]["spread_rms"].get<double>(),
              0.1 * v["nominal"]["points"][p]["spread_rms"].get<double>());
  }
  EXPECT_EQ(v["calibrated"]["distances"][0]["between"], nlohmann::json::array({"r0", "r1"}));
  EXPECT_EQ(v["calibrated"]["distances"][0]["expected"], 0.05);
  // The source's own calibrated URDF, read along the same chain. It does not
  // say which nominal arm it was identified on: a warning on stderr.
  const std::string err = (dir / "theirs.err").string();
  const auto theirs =
      test_support::run_process(std::string(KINEGEN_CLI) + " validate " + urdf + " --calibration " +
                                (kMukca / "calibrated_urdf/panda_7/panda_calibrated.urdf").string() + held + " 2> " + err);
  ASSERT_EQ(theirs.code, 0) << theirs.out;
  EXPECT_NE(test_support::text_of(err).find("does not say which nominal arm"), std::string::npos);
  const auto t = nlohmann::json::parse(theirs.out);
  std::printf("panda_7 right: spread %.4f mm (source's URDF %.4f), distance error %.4f mm (source's %.4f)\n",
              1e3 * v["calibrated"]["spread_rms"].get<double>(), 1e3 * t["calibrated"]["spread_rms"].get<double>(),
              1e3 * v["calibrated"]["distances"][0]["error"].get<double>(),
              1e3 * t["calibrated"]["distances"][0]["error"].get<double>());
}

// The cases on a real Panda (panda_3, development data): a distance in
// mm for a robot file in metres, one that would fold the arm to a point, one
// pair given twice with two values, and the Panda's contacts on an iiwa's
// URDF. Each exits 2, says what was expected and what was given, and writes nothing.
TEST(CliPoints, RealPandaRefusesWhatItsContactsContradict) {
  KINEGEN_REQUIRE_REAL_DATA(fs::exists(kMukca), kMukca.string());
  const fs::path dir = temp_dir("refused");
  write_contacts(kMukca / "data/panda_3/frontcenter", "s", dir / "front.csv");
  const std::string panda = (kMukca / "urdf/panda.urdf").string() + " --base panda_link0 --tip ball_link";
  const std::string iiwa = (kMukca / "urdf/iiwa14_epfl.urdf").string() + " --base base_link --tip ball_link";
  const std::string out = " --points " + (dir / "front.csv").string() + " --out " + (dir / "cal.urdf").string();
  const std::pair<std::string, std::string> cases[] = {
      {panda + out + " --distance s0,s1,50",
       "--distance s0,s1,50: the nominal arm puts s0 and s1 0.05099 m apart, with an error of about its spread there (0.00362 "
       "m): "
       "expected a distance within 5 times that, 0.03288 to 0.0691 m (1000 times: mm for a robot file in m?)"},
      {panda + out + " --distance s0,s1,1e-9", "--distance s0,s1,1e-09: the nominal arm puts s0 and s1 0.05099 m apart"},
      {panda + out + " --distance s0,s1,0.05 --distance s1,s0,0.06",
       "--distance s1,s0,0.06: the pair s0-s1 already has a distance (s0,s1,0.05): expected each pair once"},
      {iiwa + out + " --distance s0,s1,0.05",
       "the robot file does not fit these contacts: its nominal arm spreads them by 0.2485 m"},
      {iiwa + out, "the robot file does not fit these contacts"}};
  for (const auto& [args, expected] : cases) {
    const auto r = kinegen("calibrate " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir / "cal.urdf")) << args;
  }
  // The same contacts with the tool's 50 mm are a calibration.
  EXPECT_EQ(kinegen("calibrate " + panda + out + " --distance s0,s1,0.05").code, 0);
}

TEST(CliPoints, PlannedContactsAreAContactsFileForCalibrate) {
  const fs::path dir = temp_dir("plan");
  const auto r =
      kinegen("plan-poses ta40 --point a,1200,300,200 --point b,1200,350,200 --count 12 --out " + (dir / "plan.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(dir / "plan.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "q1,q2,q3,q4,q5,q6,point");
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += !line.empty();
  EXPECT_EQ(rows, 24);
  // Every planned configuration holds the nominal tool at its point.
  const auto v = kinegen("validate ta40 --calibration ta40 --points " + (dir / "plan.csv").string() + " --distance a,b,50 --json");
  ASSERT_EQ(v.code, 0) << v.out;
  const auto j = nlohmann::json::parse(v.out);
  EXPECT_LT(j["nominal"]["spread_rms"].get<double>(), 1e-6);
  EXPECT_NEAR(j["nominal"]["distances"][0]["error"].get<double>(), 0, 1e-6);
}

TEST(CliPoints, ModelSaysWhatFixedPointsCannotIdentifyAndWhy) {
  const auto r = kinegen("model ta40 --measure points --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["measurement"], "points");
  EXPECT_EQ(j["identifiable"], 19);
  EXPECT_EQ(j["lost_without_distance"].size(), 1u);
  for (const auto& p : j["parameters"]) {
    if (p["frame"] == 0) {
      EXPECT_FALSE(p["kept"].get<bool>()) << p.dump();
    }
  }
  const auto text = kinegen("model ta40 --measure points");
  EXPECT_NE(text.out.find("the unknown points absorb it"), std::string::npos) << text.out;
}

}  // namespace
