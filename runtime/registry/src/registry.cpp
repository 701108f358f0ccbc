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
// A loop's code matches only the loop between the same two links.
std::unique_ptr<Robot> generated_for(const ChainModel& model) {
  std::unique_ptr<Robot> result;
  const std::string hash = content_hash(model.source_text);
  const auto same_chain = [&](bool loop, std::string_view base, std::string_view tip) {
    return loop == model.urdf_loop && (!loop || (base == model.urdf_base && tip == model.urdf_tip));
  };
#define KINEGEN_MATCH(G)                                                                                                \
  if (!result && G::kName == model.name && G::kSourceHash == hash && same_chain(G::kLoop, G::kBaseLink, G::kTipLink)) { \
    result = std::make_unique<GeneratedRobot<G>>(model, compiled_batch_kernels(G::kName, batch_isa_level()));           \
    if (!G::kJointTerms) result = with_joint_terms(std::move(result), model.joint_terms);                               \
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

std::unique_ptr<Robot> robot_for(ChainModel model) {
  if (std::unique_ptr<Robot> generated = generated_for(model)) return generated;
  const JointTerms terms = model.joint_terms;
  return with_joint_terms(numeric_robot(std::move(model)), terms);
}

std::unique_ptr<Robot> load_robot(const std::string& name_or_file, const std::string& base, const std::string& tip, bool loop) {
  if (loop) return robot_for(load_chain(name_or_file, base, tip, true));  // a compiled-in loop's code, or the numeric reference
  if (!base.empty() || !tip.empty()) {
    ChainModel urdf = load_chain(name_or_file, base, tip);  // refuses base/tip for a file that is not a URDF
    const JointTerms terms = urdf.joint_terms;
    return with_joint_terms(numeric_robot(std::move(urdf)), terms);
  }
  // A compiled-in robot by name: its model from the source its header embeds, and its generated code.
  std::unique_ptr<Robot> named;
#define KINEGEN_EMBEDDED(G)                                                                                                 \
  if (!named && G::kName == name_or_file) {                                                                                 \
    named = std::make_unique<GeneratedRobot<G>>(generated_model<G>(), compiled_batch_kernels(G::kName, batch_isa_level())); \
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
  // A calibrated file's non-geometric terms apply to every evaluation (joint_terms.hpp).
  return robot_for(load_chain(name_or_file));
}

}  // namespace kinegen
