#include "kinegen/registry/registry.hpp"

#include <filesystem>
#include <kinegen/compiled_robots_main.hpp>

#include "batch_tables.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/generated_robot.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen {

namespace {

// The compiled-in robot whose source is exactly `model`'s, if any, with the
// file's joint terms applied (by its generated code when it has them, G::kJointTerms).
std::unique_ptr<Robot> generated_for(const ChainModel& model) {
  std::unique_ptr<Robot> result;
  const std::string hash = content_hash(model.source_text);
#define KINEGEN_MATCH(G)                                                                                        \
  if (!result && G::kName == model.name && G::kSourceHash == hash) {                                             \
    result = std::make_unique<GeneratedRobot<G>>(model, compiled_batch_kernels(G::kName, batch_isa_level())); \
    if (!G::kJointTerms) result = with_joint_terms(std::move(result), model.joint_terms);                      \
  }
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_MATCH)
#undef KINEGEN_MATCH
  return result;
}

}  // namespace

const BatchKernels* compiled_batch_kernels(std::string_view name, IsaLevel level) {
  if (static_cast<int>(level) > static_cast<int>(cpu_isa_level())) return nullptr;
#if KINEGEN_BATCH_DISPATCH
  if (level == IsaLevel::Avx512) return registry_detail::batch_kernels_avx512(name);
  if (level == IsaLevel::Avx2) return registry_detail::batch_kernels_avx2(name);
#else
  (void)name;
#endif
  return nullptr;
}

std::vector<std::string> compiled_robot_names() {
  std::vector<std::string> names;
#define KINEGEN_NAME(G) names.emplace_back(G::kName);
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_NAME)
#undef KINEGEN_NAME
  return names;
}

std::unique_ptr<Robot> load_robot(const std::string& name_or_file, const std::string& base, const std::string& tip, bool loop) {
  if (!base.empty() || !tip.empty() || loop) {
    ChainModel urdf = load_chain(name_or_file, base, tip, loop);  // refuses base/tip for a file that is not a URDF
    const JointTerms terms = urdf.joint_terms;
    return with_joint_terms(numeric_robot(std::move(urdf)), terms);
  }
  // A compiled-in robot by name: its model from the source its header embeds, and its generated code.
  std::unique_ptr<Robot> named;
#define KINEGEN_EMBEDDED(G)                                                                                           \
  if (!named && G::kName == name_or_file) {                                                                           \
    named = std::make_unique<GeneratedRobot<G>>(parse_robot_text(std::string(G::kSourceText), std::string(G::kSourceFile)), \
                                                compiled_batch_kernels(G::kName, batch_isa_level()));                  \
  }
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_EMBEDDED)
#undef KINEGEN_EMBEDDED
  if (named) return named;
  const bool looks_like_file = name_or_file.find('/') != std::string::npos || name_or_file.find('.') != std::string::npos;
  if (!std::filesystem::exists(name_or_file) && looks_like_file) {
    throw RobotFileError(name_or_file, 0, 0, "", "cannot open the file: no such file");
  }
  if (!std::filesystem::exists(name_or_file)) {
    std::string list;
    for (const std::string& n : compiled_robot_names()) list += (list.empty() ? "" : ", ") + n;
    throw UnknownRobot("'" + name_or_file + "' is neither a compiled-in robot (" + list + ") nor a robot file");
  }
  ChainModel model = load_chain(name_or_file);
  // A calibrated file's non-geometric terms apply to every evaluation (joint_terms.hpp).
  const JointTerms terms = model.joint_terms;
  if (std::unique_ptr<Robot> generated = generated_for(model)) return generated;
  return with_joint_terms(numeric_robot(std::move(model)), terms);
}

}  // namespace kinegen
