// What the command line prints besides its answer (issue 38, "Noise"): a
// URDF's undefined materials print nothing, a fit with many poorly observable
// parameters prints one warning line (every one under --verbose and in the
// JSON), and the columns a tracker format ignores are a note in every frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;

using test_support::kinegen;

using test_support::temp_dir;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CliNoise, AUrdfWithUndefinedMaterialsPrintsNothingButTheAnswer) {
  const fs::path dir = temp_dir("materials");
  std::ifstream good(std::string(KINEGEN_SOURCE_DIR) + "/tests/bad_input/files/good.urdf");
  std::stringstream text;
  text << good.rdbuf();
  std::string urdf = text.str();
  for (const char* link : {"base", "l1", "tip"}) {  // each link drawn in a material the file never defines
    const std::string bare = std::string("<link name=\"") + link + "\"/>";
    urdf.replace(urdf.find(bare), bare.size(),
                 std::string("<link name=\"") + link +
                     "\"><visual><geometry><box size=\"0.1 0.1 0.1\"/>"
                     "</geometry><material name=\"undefined_" +
                     link + "\"/></visual></link>");
  }
  std::ofstream(dir / "arm.urdf") << urdf;
  const auto quiet = kinegen("fk " + (dir / "arm.urdf").string() + " --q 0.1,0.2", " 2>&1 >/dev/null");
  EXPECT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.out, "") << "urdfdom's console output reached the terminal";
}

// A campaign whose configurations stay near one pose: full rank, but most parameters correlated.
fs::path narrow_campaign(const fs::path& dir) {
  std::mt19937_64 rng(38);
  std::uniform_real_distribution<double> u(-0.12, 0.12);
  std::ofstream q(dir / "q.csv");
  q << "q1,q2,q3,q4,q5,q6\n";
  const double centre[6] = {0.3, 0.6, -0.4, 0.5, 0.7, -0.2};
  for (int k = 0; k < 80; ++k) {
    for (int i = 0; i < 6; ++i) q << (i ? "," : "") << centre[i] + u(rng);
    q << "\n";
  }
  q.close();
  const auto s =
      kinegen("simulate ta40 --noise 0.01 --configurations " + (dir / "q.csv").string() + " --out " + (dir / "m.csv").string());
  EXPECT_EQ(s.code, 0) << s.out;
  return dir / "m.csv";
}

TEST(CliNoise, PoorlyObservableParametersAreOneLineAndListedUnderVerboseAndInJson) {
  const fs::path dir = temp_dir("observable");
  const std::string m = narrow_campaign(dir).string();
  const auto plain = kinegen("calibrate ta40 --measurements " + m, " 2>&1 >/dev/null");
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(count(plain.out, "poorly observable"), 1u) << plain.out;
  EXPECT_NE(plain.out.find("parameters are poorly observable from these poses (variance inflated by correlation up to "),
            std::string::npos)
      << plain.out;
  const auto json_run = kinegen("calibrate ta40 --json --measurements " + m, " 2>/dev/null");
  ASSERT_EQ(json_run.code, 0);
  const auto j = nlohmann::json::parse(json_run.out);
  const std::size_t listed = j["poorly_observable"].size();
  ASSERT_GE(listed, 4u) << "the campaign should leave several parameters poorly observable";
  EXPECT_NE(plain.out.find("warning: " + std::to_string(listed) + " of "), std::string::npos) << plain.out;
  EXPECT_GT(j["poorly_observable"][0]["variance_inflation"].get<double>(), 100);
  const auto verbose = kinegen("calibrate ta40 --verbose --measurements " + m, " 2>&1 >/dev/null");
  EXPECT_EQ(count(verbose.out, "poorly observable: variance inflated"), listed) << verbose.out;
}

TEST(CliNoise, IgnoredColumnsAreANoteInEveryFrame) {
  const fs::path dir = temp_dir("columns");
  const auto s = kinegen("simulate ta40 --noise 0.01 --poses 60 --out " + (dir / "m.csv").string());
  ASSERT_EQ(s.code, 0) << s.out;
  std::ifstream in(dir / "m.csv");
  std::ofstream out(dir / "tracker.csv");
  std::string line;
  for (int k = 0; std::getline(in, line); ++k) out << line << (k ? ",21.5\n" : ",temperature\n");
  out.close();
  std::ofstream(dir / "format.yaml") << "delimiter: \",\"\ndecimal: \".\"\njoints: [q1, q2, q3, q4, q5, q6]\n"
                                        "position: [x, y, z]\nposition_unit: mm\n";
  const std::string args =
      "calibrate ta40 --measurements " + (dir / "tracker.csv").string() + " --format " + (dir / "format.yaml").string();
  for (const std::string frame : {"world", "sensor"}) {
    const auto r = kinegen(args + " --frame " + frame, " 2>&1 >/dev/null");
    ASSERT_EQ(r.code, 0) << frame << ": " << r.out;
    EXPECT_NE(r.out.find("note: " + (dir / "tracker.csv").string() + ": columns ignored: temperature"), std::string::npos)
        << frame << ": " << r.out;
    EXPECT_EQ(r.out.find("warning: " + (dir / "tracker.csv").string()), std::string::npos) << frame << ": " << r.out;
    const auto j = nlohmann::json::parse(kinegen(args + " --frame " + frame + " --json", " 2>/dev/null").out);
    ASSERT_EQ(j["notes"].size(), 1u) << frame;
    EXPECT_NE(j["notes"][0].get<std::string>().find("columns ignored: temperature"), std::string::npos);
  }
}

}  // namespace
