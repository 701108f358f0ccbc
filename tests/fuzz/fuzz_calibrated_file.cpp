// The calibrated-file round trip: a robot file that parses (YAML, or URDF when
// the input starts with '<'), written back with errors derived from the input
// and parsed again, gives the same arm: FK of the re-read file equals FK of
// the model with those errors applied, to 1e-9 of the reach.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = !text.empty() && text[0] == '<' ? "fuzz.urdf" : "fuzz.yaml";
  kinegen::ChainModel model;
  try {
    model = kinegen::parse_robot_text(text, path);
  } catch (const kinegen::RobotFileError&) {
    return 0;
  }
  std::mt19937_64 rng(std::hash<std::string_view>{}(text));
  std::normal_distribution<double> small(0, 1e-3);
  Eigen::VectorXd delta(kinegen::error_parameter_count(model.dof()));
  for (int i = 0; i < delta.size(); ++i) delta[i] = small(rng) * (kinegen::is_rotation_parameter(i) ? 1.0 : model.reach());
  std::string written;
  try {
    written = kinegen::calibrated_robot_text(model, delta, "fuzz round trip");
  } catch (const std::invalid_argument&) {
    return 0;  // refused with a message (a URDF whose XML does not survive tinyxml2's round trip): no file written
  }
  kinegen::ChainModel reread;
  try {
    reread = kinegen::parse_robot_text(written, path);
  } catch (const kinegen::RobotFileError& e) {
    kinegen::fuzz::finding(std::string("a written calibrated file does not parse: ") + e.what());
  }
  kinegen::ChainModel expected = model;
  kinegen::apply_errors(expected, delta);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd q = model.lower_limits();
    for (int i = 0; i < q.size(); ++i) q[i] += unit(rng) * (model.upper_limits()[i] - model.lower_limits()[i]);
    const Eigen::Matrix4d a = kinegen::numeric::fk(expected, q).matrix(), b = kinegen::numeric::fk(reread, q).matrix();
    const double scale = std::max(1.0, expected.reach());
    if (!((a - b).cwiseAbs().maxCoeff() <= 1e-9 * scale)) {
      if (std::getenv("KINEGEN_FUZZ_DEBUG")) {
        const auto fa = kinegen::numeric::frames(expected, q), fb = kinegen::numeric::frames(reread, q);
        for (std::size_t f = 0; f < fa.size(); ++f) {
          std::fprintf(stderr, "frame %zu: %g\n", f, (fa[f].matrix() - fb[f].matrix()).cwiseAbs().maxCoeff());
        }
        for (int i = 0; i < delta.size(); ++i) std::fprintf(stderr, "delta[%d] = %g\n", i, delta[i]);
      }
      kinegen::fuzz::finding("the re-read calibrated file's FK differs by " + std::to_string((a - b).cwiseAbs().maxCoeff()) +
                             "; the written file:\n" + written);
    }
  }
  return 0;
}
