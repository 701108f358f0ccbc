// The C family's targets (kinegen generate --target c | cpp-standalone), run as a
// user runs them: every robot file of robots/, tests/robots and the joint-terms
// files compiled as strict C99 and checked against the numeric reference and
// `kinegen ik` (kinegen check --target c, double and float); the standalone C++
// header compiled with nothing but its own directory and held to the C code;
// hostile robot names and descriptions in every target (issue 38).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "kinegen/generator/emit.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using Result = test_support::ProcessResult;

Result run(const std::string& command) { return test_support::run_process(command + " 2>&1"); }
using test_support::kinegen;

using test_support::temp_dir;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every robot file the tests know: robots/, tests/robots (DH and URDF, prismatic
// joints, calibrated, 4 to 7 joints) and the files with joint terms.
std::vector<std::string> robot_files() {
  std::vector<std::string> files;
  for (const char* dir : {"robots", "tests/robots", "tests/generator/terms"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(KINEGEN_SOURCE_DIR) / dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".yaml" || ext == ".urdf") files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class EveryRobotFile : public ::testing::TestWithParam<std::string> {};

// The C code (double and float) of the file, compiled with -std=c99 -Wall -Wextra
// -Werror -pedantic by kinegen check: fk, the Jacobian, the frames and the
// identification matrix equal the numeric reference to 1e-12 of the reach in
// double and 2e-5 in float; _ik returns `kinegen ik`'s solution count (every
// random target in double, 98 % in float) exactly where the C++ header has a closed
// form other than the general 6R elimination.
TEST_P(EveryRobotFile, CTargetAgreesWithTheReferenceAndTheCli) {
  const std::string file = GetParam();
  // The C++ header's manifest, as this build generated it (a group's file is named as its robot).
  const std::string stem = fs::path(file).stem().string();
  const std::string group = file.find("/tests/robots/") != std::string::npos            ? "generated_test"
                            : file.find("/tests/generator/terms/") != std::string::npos ? "generated_terms"
                                                                                        : "generated";
  const fs::path manifest_file = fs::path(KINEGEN_BINARY_DIR) / group / stem / "manifest.json";
  ASSERT_TRUE(fs::exists(manifest_file)) << manifest_file;
  const auto manifest = nlohmann::json::parse(read(manifest_file));
  const std::string method = manifest["inverse_kinematics"].value("method", "");
  // A calibrated arm's C++ ik() polishes its nominal structure's candidates on the calibrated chain; the C code has no such IK yet.
  const bool calibrated = manifest["inverse_kinematics"].contains("calibrated");
  const bool c_ik = !calibrated && (method == "decoupled" || method == "pieper" || method == "three_parallel_axes");
  for (const char* scalar : {"double", "float"}) {
    const Result r = kinegen("check " + file + " --target c --scalar " + scalar + " --samples 300 --json");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    const bool single = std::string(scalar) == "float";
    const double tolerance = single ? 2e-5 : 1e-12;
    for (const auto& [name, f] : j["functions"].items()) {
      EXPECT_LE(f["max_rel_length"].get<double>(), tolerance) << file << " " << scalar << " " << name;
      EXPECT_LE(f["max_abs_unitless"].get<double>(), tolerance) << file << " " << scalar << " " << name;
    }
    EXPECT_EQ(j["functions"].size(), 4u);
    ASSERT_EQ(!j["ik"].is_null(), c_ik) << file << ": the C++ ik() method is '" << method << "'";
    if (!c_ik) continue;
    const int targets = j["ik"]["targets"].get<int>(), same = j["ik"]["same_count"].get<int>();
    EXPECT_EQ(targets, 300);
    if (single) {
      EXPECT_GE(same, 0.98 * targets) << file;
      EXPECT_LE(j["ik"]["max_rel_position"].get<double>(), 1e-4) << file;
    } else {
      EXPECT_EQ(same, targets) << file;
      EXPECT_EQ(j["ik"]["lost"].get<int>(), 0) << file;
      EXPECT_LE(j["ik"]["max_rel_position"].get<double>(), 1e-9) << file;
      for (const auto& [distance, near] : j["ik_near_singular"].items())
        EXPECT_EQ(near["lost"].get<int>(), 0) << file << " " << distance;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CTarget, EveryRobotFile, ::testing::ValuesIn(robot_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

// The standalone C++ header of every robot file compiles with g++ -std=c++17 -Wall
// -Wextra -Werror -pedantic and no include path but its own directory, includes
// only the standard library, and gives the C code's values (the same code): fk,
// the Jacobian, the frames, the identification matrix and the IK's count.
TEST(CTarget, StandaloneHeaderIsTheCCodeInCpp17Alone) {
  const fs::path dir = temp_dir("standalone");
  std::string program = "#include <cmath>\n#include <cstdio>\n#include <random>\n";
  std::string body, objects;
  int robots = 0;
  for (const std::string& file : robot_files()) {
    const Result r = kinegen("generate " + file + " --target cpp-standalone --json --out " + (dir / "out").string());
    ASSERT_EQ(r.code, 0) << r.out;
    ASSERT_EQ(kinegen("generate " + file + " --target c --out " + (dir / "out").string()).code, 0);
    const std::string name = nlohmann::json::parse(r.out.substr(r.out.find('{')))["robot"].get<std::string>();
    const fs::path header = dir / "out" / name / (name + "_standalone.hpp");
    for (std::istringstream lines(read(header)); !lines.eof();) {
      std::string line;
      std::getline(lines, line);
      if (line.rfind("#include", 0) == 0)
        EXPECT_TRUE(line == "#include <array>" || line == "#include <cmath>" || line == "#include <cstddef>") << line;
    }
    if (name == "ta40") {  // alone: its own directory only
      std::ofstream(dir / "alone.cpp") << "#include \"ta40_standalone.hpp\"\nint main() { return 0; }\n";
      const Result alone = run("c++ -std=c++17 -Wall -Wextra -Werror -pedantic -I " + header.parent_path().string() + " " +
                               (dir / "alone.cpp").string() + " -o " + (dir / "alone").string());
      EXPECT_EQ(alone.code, 0) << alone.out;
    }
    program +=
        "#include \"" + name + "/" + name + "_standalone.hpp\"\nextern \"C\" {\n#include \"" + name + "/" + name + ".h\"\n}\n";
    body += "  compare<kinegen::standalone::" + kinegen::gen::struct_name(name) + ">(\"" + name + "\", " + name + "_fk, " + name +
            "_jacobian, " + name + "_frames, " + name + "_identification_matrix_position, " + name + "_ik);\n";
    objects += " " + (dir / "out" / name / (name + ".c")).string();
    ++robots;
  }
  program += R"(
template <class S, class Fk, class Jac, class Frames, class Id, class Ik>
void compare(const char* name, Fk fk, Jac jacobian, Frames frames, Id identification, Ik ik) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double largest = 0;
  int counts = 0;
  for (int k = 0; k < 20; ++k) {
    typename S::Joints q;
    double qc[S::kDof];
    for (int i = 0; i < S::kDof; ++i) qc[i] = q[i] = u(rng) * (S::kPrismatic[i] ? 0.1 * S::kReach : 1.0);
    const auto p = S::fk(q);
    double pc[16], J[6 * S::kDof], F[S::kDof + 1][16], G[3 * S::kIdentifiablePosition];
    fk(qc, pc);
    jacobian(qc, J);
    frames(qc, F);
    identification(qc, G);
    for (int i = 0; i < 16; ++i) largest = std::fmax(largest, std::fabs(p[i] - pc[i]) / S::kReach);
    const auto Js = S::jacobian(q);
    for (int i = 0; i < 6 * S::kDof; ++i) largest = std::fmax(largest, std::fabs(Js[i] - J[i]) / S::kReach);
    const auto Fs = S::frames(q);
    for (int f = 0; f <= S::kDof; ++f)
      for (int i = 0; i < 16; ++i) largest = std::fmax(largest, std::fabs(Fs[f][i] - F[f][i]) / S::kReach);
    const auto Gs = S::identification_matrix_position(q);
    for (int i = 0; i < 3 * S::kIdentifiablePosition; ++i) largest = std::fmax(largest, std::fabs(Gs[i] - G[i]) / S::kReach);
    if constexpr (S::kDof == 6) {
      double solutions[16][6];
      counts += S::ik(p).count == ik(pc, solutions, 16);
    } else {
      counts += 1;
      (void)ik;
    }
  }
  std::printf("%s %.3e %d\n", name, largest, counts);
}

int main() {
)" + body + "  return 0;\n}\n";
  std::ofstream(dir / "compare.cpp") << program;
  const Result c = run("cd " + dir.string() + " && cc -std=c99 -O1 -c" + objects);
  ASSERT_EQ(c.code, 0) << c.out;
  const Result build = run("cd " + dir.string() + " && c++ -std=c++17 -O0 -Wall -Wextra -Werror -I " + (dir / "out").string() +
                           " compare.cpp *.o -lm -o compare");
  ASSERT_EQ(build.code, 0) << build.out.substr(0, 4000);
  const Result out = run((dir / "compare").string());
  ASSERT_EQ(out.code, 0) << out.out;
  std::istringstream lines(out.out);
  int seen = 0;
  for (std::string name; lines >> name;) {
    double largest;
    int counts;
    lines >> largest >> counts;
    EXPECT_LE(largest, 1e-12) << name;
    EXPECT_EQ(counts, 20) << name << ": ik() and _ik() disagree on the solution count";
    ++seen;
  }
  EXPECT_EQ(seen, robots);
  EXPECT_GE(robots, 20);
}

// Bad input writes nothing: an unknown target or scalar, a scalar for a target without
// one, and --require-ik for an arm whose closed form (the general 6R) the C code lacks.
TEST(CTarget, RefusalsWriteNothing) {
  const fs::path dir = temp_dir("refusals");
  const std::string ta40 = std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml";
  const std::string skew6 = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/skew6.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {"generate " + ta40 + " --target fortran", "unknown target 'fortran' (expected one of cpp, c, cpp-standalone)"},
      {"generate " + ta40 + " --target c --scalar half", "unknown type 'half' (expected double or float)"},
      {"generate " + ta40 + " --scalar float", "the target cpp has no scalar type to choose"},
      {"generate " + skew6 + " --target c --require-ik",
       "--require-ik: skew6 has no closed-form inverse kinematics in the C code"},
      {"generate " + skew6 + " --target cpp-standalone --require-ik", "the general 6R elimination"},
      {"check " + ta40 + " --target fortran", "kinegen check checks the targets cpp and c"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = kinegen(args + (args.rfind("generate", 0) == 0 ? " --out " + (dir / "out").string() : ""));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir / "out")) << args;
  }
  // Without --require-ik the same arm gets its fk and Jacobian and an _ik that says why it has no closed form.
  const Result r = kinegen("generate " + skew6 + " --target c --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("skew6_ik returns the no-closed-form code: the general 6R elimination"), std::string::npos) << r.out;
  EXPECT_NE(read(dir / "out/skew6/skew6.h").find("skew6_ik returns SKEW6_IK_NO_CLOSED_FORM: the general 6R"), std::string::npos);
  EXPECT_EQ(kinegen("generate " + ta40 + " --target c --require-ik --out " + (dir / "out2").string()).code, 0);
}

}  // namespace

namespace {

// Robots named like what generated code declares or includes (pose, eigen, scalar,
// jacobian, r; kinegen, the namespace; joints, a member of the standalone struct; kg,
// whose C functions kg_fk ... would be the C code's own helpers), a description that ends in a backslash and a source file whose
// name holds a quote and a backslash: every target compiles with -Wall -Wextra -Werror, the C++ headers all in one translation
// unit with the TA-40's (a struct named Pose or Eigen must hide nothing another robot's header uses).
TEST(CTarget, HostileNamesCompileInEveryTarget) {
  const fs::path dir = temp_dir("hostile");
  std::string ta40 = read(fs::path(KINEGEN_SOURCE_DIR) / "robots/ta40.yaml");
  const std::vector<std::string> names = {"pose", "eigen", "scalar", "jacobian", "r", "kinegen", "joints", "kg"};
  std::string cpp = "#include \"ta40/ta40.hpp\"\n", standalone, c_headers = "extern \"C\" {\n";
  for (const std::string& name : names) {
    std::string text = ta40;
    text.replace(text.find("name: ta40"), 10, "name: " + name);
    text.replace(text.find("description: "), 13, "description: ends in a backslash \\\\ and \"quotes\" \\");
    const fs::path file = dir / (name == "r" ? "we\"ird\\name.yaml" : name + ".yaml");
    std::ofstream(file) << text;
    for (const char* target : {"cpp", "c", "cpp-standalone"}) {
      const Result r = kinegen("generate '" + file.string() + "' --target " + target + " --out " + (dir / "out").string());
      ASSERT_EQ(r.code, 0) << name << " " << target << ": " << r.out;
    }
    const Result c = run("cc -std=c99 -Wall -Wextra -Werror -pedantic -c " + (dir / "out" / name / (name + ".c")).string() +
                         " -o " + (dir / (name + ".o")).string());
    EXPECT_EQ(c.code, 0) << name << ": " << c.out;
    cpp += "#include \"" + name + "/" + name + ".hpp\"\n";
    standalone += "#include \"" + name + "/" + name + "_standalone.hpp\"\n";
    c_headers += "#include \"" + name + "/" + name + ".h\"\n";
  }
  ASSERT_EQ(kinegen("generate " + std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml --out " + (dir / "out").string()).code, 0);
  std::ofstream(dir / "all.cpp") << cpp << standalone << c_headers << "}\nint main() { return 0; }\n";
  const Result all = run("c++ -std=c++17 -Wall -Wextra -Werror -fsyntax-only " KINEGEN_GENERATED_INCLUDES " -I " +
                         (dir / "out").string() + " " + (dir / "all.cpp").string());
  EXPECT_EQ(all.code, 0) << all.out.substr(0, 6000);
  // The quote and the backslash of the file's name are escaped in its string literal.
  EXPECT_NE(read(dir / "out/r/r.hpp").find(R"(kSourceFile = "we\"ird\\name.yaml")"), std::string::npos);
  EXPECT_NE(read(dir / "out/r/r.h").find(R"(#define R_SOURCE_FILE "we\"ird\\name.yaml")"), std::string::npos);
}

}  // namespace

namespace {

bool on_path(const std::string& program) { return run("command -v " + program).code == 0; }

// The harness's lines: "<label> <case> <hex> ..." with each float as the hex of its bits.
std::map<std::string, std::vector<std::vector<double>>> parse_harness(const std::string& out) {
  std::map<std::string, std::vector<std::vector<double>>> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string label;
    words >> label;
    std::vector<double> values;
    for (std::string hex; words >> hex;) {
      const std::uint32_t bits = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
      float f;
      std::memcpy(&f, &bits, sizeof f);
      values.push_back(label == "ik" || values.empty() ? static_cast<double>(bits) : static_cast<double>(f));
    }
    lines[label].push_back(values);
  }
  return lines;
}

// The float C code cross-compiled for a Cortex-M4F (arm-none-eabi-gcc -mcpu=cortex-m4
// -mfpu=fpv4-sp-d16 -mfloat-abi=hard, newlib) and run under QEMU's mps2-an386 board:
// fk and the Jacobian within 2e-5 of the reach of the numeric reference, ik with the
// CLI's solution count and each solution within 1e-4 of the reach under the reference's
// fk. Prints the robot code's .text size and the instructions of one fk, jacobian and
// ik call (QEMU's trace, one instruction per block). Skipped without the tools
// (tools/install-deps.sh installs gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm).
TEST(CTarget, CortexM4FloatRunsUnderQemu) {
  if (!on_path("arm-none-eabi-gcc") || !on_path("qemu-system-arm")) {
    GTEST_SKIP() << "arm-none-eabi-gcc or qemu-system-arm is not installed (tools/install-deps.sh installs them)";
  }
  const fs::path harness = fs::path(KINEGEN_SOURCE_DIR) / "tests/apps/cortex_m4";
  const std::string flags = "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2";
  for (const char* robot_file : {"robots/ta40.yaml", "robots/ur5.yaml"}) {
    const std::string file = std::string(KINEGEN_SOURCE_DIR) + "/" + robot_file;
    const auto robot = kinegen::load_robot(file);
    const kinegen::ChainModel& model = robot->model();
    const std::string& name = model.name;
    const fs::path dir = temp_dir("m4_" + name);
    ASSERT_EQ(kinegen("generate " + file + " --target c --scalar float --out " + dir.string()).code, 0);
    std::mt19937_64 rng(5);
    std::vector<Eigen::VectorXd> cases;
    std::string text = "#define KG_CASES 6\nstatic const float kg_cases[KG_CASES][6] = {\n";
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd q = kinegen::random_configuration(model, rng);
      text += "    {";
      for (int j = 0; j < 6; ++j) {
        q[j] = static_cast<float>(q[j]);
        char number[32];
        std::snprintf(number, sizeof number, "%.9gf", q[j]);
        text += std::string(j ? ", " : "") + number;
      }
      text += "},\n";
      cases.push_back(q);
    }
    std::ofstream(dir / "cases.h") << text << "};\n";
    const std::string object = (dir / (name + ".o")).string();
    const Result c = run("arm-none-eabi-gcc " + flags + " -std=c99 -Wall -Wextra -Werror -pedantic -c " +
                         (dir / name / (name + ".c")).string() + " -o " + object);
    ASSERT_EQ(c.code, 0) << c.out;
    const Result elf =
        run("arm-none-eabi-gcc " + flags + " -std=c99 -I " + (dir / name).string() + " -I " + dir.string() + " -I " +
            harness.string() + " -DKG_HEADER='\"" + name + ".h\"' -DKG_FK=" + name + "_fk -DKG_JACOBIAN=" + name +
            "_jacobian -DKG_IK=" + name + "_ik -DKG_DOF=6 -nostartfiles --specs=nano.specs --specs=nosys.specs -T " +
            (harness / "link.ld").string() + " " + (harness / "startup.c").string() + " " + (harness / "harness.c").string() +
            " " + object + " -lm -o " + (dir / "harness.elf").string());
    ASSERT_EQ(elf.code, 0) << elf.out;
    const std::string qemu =
        "timeout 120 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none "
        "-semihosting-config enable=on,target=native -kernel " +
        (dir / "harness.elf").string();
    const Result out = run(qemu);
    ASSERT_EQ(out.code, 0) << out.out;
    const auto lines = parse_harness(out.out);
    ASSERT_EQ(lines.at("fk").size(), cases.size()) << out.out;
    const double reach = model.reach();
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Eigen::Matrix4d T = robot->fk(cases[k]).matrix();
      for (int i = 0; i < 12; ++i) EXPECT_NEAR(lines.at("fk")[k][1 + i], T(i / 4, i % 4), 2e-5 * reach) << name << " case " << k;
      const Eigen::MatrixXd J = robot->jacobian(cases[k]);
      for (int i = 0; i < 36; ++i)
        EXPECT_NEAR(lines.at("jacobian")[k][1 + i], J(i / 6, i % 6), 2e-5 * reach) << name << " case " << k;
      const int count = static_cast<int>(static_cast<std::int32_t>(static_cast<std::uint32_t>(lines.at("ik")[k][1])));
      const kinegen::IkResult cli = kinegen::solve_ik(*robot, robot->fk(cases[k]), kinegen::IkOptions{});
      EXPECT_EQ(count, static_cast<int>(cli.solutions.size())) << name << " case " << k;
    }
    for (const auto& s : lines.at("solution")) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.data() + 1, 6);
      const std::size_t k = static_cast<std::size_t>(s[0]);
      EXPECT_LE((robot->fk(q).translation() - robot->fk(cases[k]).translation()).norm(), 1e-4 * reach) << name << " case " << k;
    }
    // Size and instruction counts.
    const Result size = run("arm-none-eabi-size " + object);
    std::istringstream size_line(size.out.substr(size.out.find('\n') + 1));
    long text_size = 0;
    size_line >> text_size;
    const Result trace = run(qemu + " -singlestep -d exec,nochain -D " + (dir / "trace.log").string());
    ASSERT_EQ(trace.code, 0) << trace.out;
    const Result mark = run("arm-none-eabi-nm " + (dir / "harness.elf").string() + " | grep ' kg_mark$'");
    const std::string mark_pc = mark.out.substr(0, 8);
    std::ifstream log(dir / "trace.log");
    std::vector<long> at;
    long index = 0;
    for (std::string line; std::getline(log, line); ++index) {
      const std::size_t slash = line.find('/');
      if (slash != std::string::npos && line.compare(slash + 1, 8, mark_pc) == 0) at.push_back(index);
    }
    ASSERT_EQ(at.size(), 4u) << "kg_mark at " << mark_pc;
    const long fk = at[1] - at[0], jacobian = at[2] - at[1], ik = at[3] - at[2];
    std::printf(
        "%s on a Cortex-M4F (float): .text %ld bytes; instructions per call (QEMU mps2-an386): fk %ld, jacobian %ld, "
        "ik %ld\n",
        name.c_str(), text_size, fk, jacobian, ik);
    RecordProperty(name + "_text_bytes", std::to_string(text_size));
    RecordProperty(name + "_fk_instructions", std::to_string(fk));
    RecordProperty(name + "_jacobian_instructions", std::to_string(jacobian));
    RecordProperty(name + "_ik_instructions", std::to_string(ik));
    EXPECT_GT(text_size, 0);
    EXPECT_GT(fk, 100);
  }
}

}  // namespace
