// The bad-input catalogue (tests/bad_input/catalogue.txt): every row runs
// `kinegen` on a hostile input and checks the exit code, a fragment of the
// message, and that a failed run leaves its output directory as it found it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/arm_camera_campaign.hpp"
#include "../support/process.hpp"

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string id, arguments, fragment, checks;
  int exit_code = 0;
  int line = 0;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<Case> read_catalogue() {
  std::ifstream in(std::string(KINEGEN_SOURCE_DIR) + "/tests/bad_input/catalogue.txt");
  std::vector<Case> cases;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t bar = line.find(" | ", start);
      fields.push_back(trim(line.substr(start, bar == std::string::npos ? std::string::npos : bar - start)));
      if (bar == std::string::npos) break;
      start = bar + 3;
    }
    if (!line.empty() && line.back() == '|') fields.back() = trim(fields.back().substr(0, fields.back().size() - 1));
    while (fields.size() < 5) fields.push_back("");
    Case c{fields[0], fields[1], fields[3], fields[4], std::stoi(fields[2]), number};
    cases.push_back(c);
  }
  return cases;
}

// Versioned: a new version when a generated input changes (the directory outlives the build).
const fs::path& generated_dir() {
  static const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_bad_input_generated_v3";
  return dir;
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Makes `name` in the generated directory once (ctest runs cases in parallel
// processes: each writes a private file and renames it into place).
template <class Make>
void once(const std::string& name, Make make) {
  const fs::path target = generated_dir() / name;
  if (fs::exists(target)) return;
  const fs::path temporary = generated_dir() / (std::to_string(::getpid()) + "." + name);
  make(temporary);
  std::error_code taken;
  fs::rename(temporary, target, taken);
  if (taken) fs::remove_all(temporary);  // a directory another process made first
}

// %armcam/: a small rendered campaign of calibrate --images (tests/support/arm_camera_campaign.hpp, 12 stereo
// poses), its camera file as written and with its mm values under `length: m`, its touches and the same with
// the labels of corners 0 and 8 swapped. Made only for the cases that name it (rendering takes seconds).
void make_arm_camera_campaign() {
  once("armcam", [](const fs::path& dir) {
    test_support::ArmCameraCampaign campaign;
    const kinegen::ChainModel& model = campaign.robot->model();
    const auto plan = kinegen::plan_camera_poses(model, campaign.design, 12, 700, 1150, 4, 400, campaign.q0, 0.35);
    fs::create_directories(dir);
    kinegen::write_configurations((dir / "poses.csv").string(), model, plan);
    campaign.render(dir, plan);
    campaign.write_touches(dir / "touches.csv");
    kinegen::vision::write_camera_file((dir / "cameras.yaml").string(), campaign.file);
    std::string text = test_support::text_of(dir / "cameras.yaml");
    text.replace(text.find("length: mm"), 10, "length: m");
    write_text(dir / "cameras_mm_as_m.yaml", text);
    std::ifstream in(dir / "touches.csv");
    std::string swapped;
    for (std::string line; std::getline(in, line);) {
      const std::string corner = line.substr(line.rfind(',') + 1);
      swapped += line.substr(0, line.rfind(',') + 1) + (corner == "0" ? "8" : corner == "8" ? "0" : corner) + "\n";
    }
    write_text(dir / "touches_swapped.csv", swapped);
  });
}

// The inputs too large to commit (catalogue.txt's %NAME), made once per run.
void generate_inputs() {
  const fs::path dir = generated_dir();
  fs::create_directories(dir);
  once("board.png", [](const fs::path& path) {
    // A 9x6-inner-corner chessboard of 50 px squares, slightly rotated, at
    // the image size of cameras_valid.yaml (960 x 640).
    cv::Mat board(640, 960, CV_8UC1, cv::Scalar(255));
    for (int r = 0; r < 7; ++r) {
      for (int c = 0; c < 10; ++c) {
        if ((r + c) % 2 == 0) cv::rectangle(board, cv::Rect(230 + 50 * c, 145 + 50 * r, 50, 50), cv::Scalar(0), cv::FILLED);
      }
    }
    cv::Mat rotated;
    cv::warpAffine(board, rotated, cv::getRotationMatrix2D({480, 320}, 7, 1), board.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                   cv::Scalar(255));
    cv::imwrite(path.string() + ".png", rotated);
    fs::rename(path.string() + ".png", path);
  });
  once("huge.png", [](const fs::path& path) {
    cv::imwrite(path.string() + ".png", cv::Mat(12000, 12000, CV_8UC1, cv::Scalar(0)));
    fs::rename(path.string() + ".png", path);
  });
  once("many_links.urdf", [](const fs::path& path) {
    std::string many = "<robot name=\"many\">\n  <kinegen base=\"l0\" tip=\"l20000\"/>\n";
    for (int i = 0; i <= 20000; ++i) many += "  <link name=\"l" + std::to_string(i) + "\"/>\n";
    for (int i = 0; i < 20000; ++i) {
      many += "  <joint name=\"j" + std::to_string(i) + "\" type=\"" + (i == 0 ? "revolute" : "fixed") + "\"><parent link=\"l" +
              std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) +
              "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
              "effort=\"1\" velocity=\"1\"/></joint>\n";
    }
    write_text(path, many + "</robot>\n");
  });
  once("chain100.urdf", [](const fs::path& path) {
    std::string chain = "<robot name=\"chain100\">\n  <kinegen base=\"l0\" tip=\"l100\"/>\n";
    for (int i = 0; i <= 100; ++i) chain += "  <link name=\"l" + std::to_string(i) + "\"/>\n";
    for (int i = 0; i < 100; ++i) {
      chain += "  <joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i) +
               "\"/><child link=\"l" + std::to_string(i + 1) + "\"/><origin xyz=\"0.1 0 0\" rpy=\"1.5707963267948966 0 0\"/>" +
               "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
               "effort=\"1\" velocity=\"1\"/></joint>\n";
    }
    write_text(path, chain + "</robot>\n");
  });
  once("long_cell.csv", [](const fs::path& path) {
    write_text(path, "q1,q2,q3,q4,q5,q6,x,y,z\n0,0,0,0,0,0," + std::string(10'000'000, '7') + "x,0,0\n");
  });
  once("big.yaml", [](const fs::path& path) {
    std::ifstream ta40(std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml");
    std::stringstream big;
    big << ta40.rdbuf();
    const std::string padding = "# " + std::string(1021, 'x') + "\n";
    for (int i = 0; i < 9 * 1024; ++i) big << padding;
    write_text(path, big.str());
  });
}

std::string expand(std::string text, const fs::path& out) {
  const std::map<std::string, std::string> tokens = {{"@", std::string(KINEGEN_SOURCE_DIR) + "/tests/bad_input/files/"},
                                                     {"%", generated_dir().string() + "/"},
                                                     {"$OUT", out.string()},
                                                     {"$SRC", KINEGEN_SOURCE_DIR}};
  for (const auto& [token, value] : tokens) {
    for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size())) {
      text.replace(at, token.size(), value);
    }
  }
  return text;
}

// Every file under `dir` with its contents.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(entry.path(), dir).string()] = entry.is_regular_file() ? test_support::text_of(entry.path()) : "<directory>";
  }
  return files;
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() { generate_inputs(); }
};

TEST_P(BadInput, IsRefusedClearly) {
  const Case& c = GetParam();
  SCOPED_TRACE("catalogue.txt:" + std::to_string(c.line) + ": " + c.id);
  if (c.arguments.find("%armcam") != std::string::npos || c.checks.find("%armcam") != std::string::npos)
    make_arm_camera_campaign();
  const fs::path out = fs::path(::testing::TempDir()) / "kinegen_bad_input" / c.id;
  fs::remove_all(out);
  fs::create_directories(out);
  std::vector<std::string> absent;
  std::stringstream checks(expand(c.checks, out));
  for (std::string check; checks >> check;) {
    if (check.rfind("absent:", 0) == 0) absent.push_back(check.substr(7));
    if (check.rfind("keep:", 0) == 0) write_text(check.substr(5), "kinegen catalogue: must survive a failed run\n");
    if (check.rfind("dir:", 0) == 0) fs::create_directories(check.substr(4));
    if (check.rfind("fifo:", 0) == 0)  // a named pipe no one writes: opening it to read would block forever
      ASSERT_EQ(::mkfifo(check.substr(5).c_str(), 0600), 0) << check;
    if (check.rfind("link:", 0) == 0) {  // link:TARGET=PATH, a symbolic link at PATH
      const std::string spec = check.substr(5);
      fs::create_symlink(spec.substr(0, spec.find('=')), spec.substr(spec.find('=') + 1));
    }
    if (check.rfind("copy:", 0) == 0) {
      const std::string spec = check.substr(5);
      fs::copy_file(spec.substr(0, spec.find('=')), spec.substr(spec.find('=') + 1), fs::copy_options::overwrite_existing);
    }
  }
  const auto before = snapshot(out);
  const auto result = test_support::run_process(std::string(KINEGEN_CLI) + " " + expand(c.arguments, out) + " 2>&1");
  EXPECT_EQ(result.code, c.exit_code) << result.out;
  EXPECT_GE(result.code, 0) << "killed by a signal";
  EXPECT_LT(result.code, 128) << result.out;
  EXPECT_NE(result.out.find(expand(c.fragment, out)), std::string::npos)
      << "expected the fragment '" << expand(c.fragment, out) << "' in:\n"
      << result.out;
  if (c.exit_code != 0) {
    EXPECT_EQ(snapshot(out), before) << "a failed run changed its output directory";
  }
  for (const auto& [name, ignored] : snapshot(out)) {
    EXPECT_EQ(fs::path(name).filename().string().rfind(".", 0), std::string::npos) << "temporary file left: " << name;
  }
  for (const auto& path : absent) EXPECT_FALSE(fs::exists(path)) << path << " exists";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(read_catalogue()), [](const auto& info) {
  std::string name = info.param.id;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
});

// Rows are added, never dropped: the catalogue held 474 cases when this floor
// was last raised (raise it with the rows you add). Every row is a whole case:
// an id once, arguments, an exit code of 0, 1 or 2, and the output fragment a
// refusal must print.
TEST(BadInputCatalogue, KeepsEveryCaseEachWhole) {
  const auto cases = read_catalogue();
  EXPECT_GE(cases.size(), 474u);
  std::map<std::string, int> ids;
  for (const auto& c : cases) {
    EXPECT_EQ(++ids[c.id], 1) << "duplicate id " << c.id;
    EXPECT_FALSE(c.id.empty() || c.arguments.empty()) << "catalogue line " << c.line;
    EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 1 || c.exit_code == 2) << c.id << ": exit code " << c.exit_code;
    if (c.exit_code != 0) EXPECT_FALSE(c.fragment.empty()) << c.id << ": a refusal names the fragment of its message";
  }
}

}  // namespace
