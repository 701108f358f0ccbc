// Robot files, YAML and URDF (an input starting with '<' is read as URDF):
// parsed, or refused with a RobotFileError; a parsed chain has finite FK.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool urdf = !text.empty() && text[0] == '<';
  try {
    const kinegen::ChainModel model = kinegen::parse_robot_text(text, urdf ? "fuzz.urdf" : "fuzz.yaml");
    const Eigen::Isometry3d t = kinegen::numeric::fk(model, model.lower_limits());
    if (!t.matrix().allFinite()) kinegen::fuzz::finding("a parsed robot has non-finite FK at its lower limits");
  } catch (const kinegen::RobotFileError&) {
  }
  return 0;
}
