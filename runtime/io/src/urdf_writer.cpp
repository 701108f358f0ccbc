// urdf_text: a URDF of any chain (kinegen urdf, export --format urdf). Every
// name is escaped (urdf_text_edit.hpp), the comment holds no "--", kinegen's
// own fixed joints never take a name of the chain's, and the text is read
// back before it is returned: what kinegen writes, URDF tools read as the arm.
#include <fmt/format.h>

#include <random>
#include <set>
#include <stdexcept>

#include "urdf_text_edit.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

std::string origin_tag(const Eigen::Isometry3d& t, double to_metres) {
  const Eigen::Vector3d p = t.translation() * to_metres, rpy = rpy_of(t.linear());
  return fmt::format("<origin xyz=\"{:.17g} {:.17g} {:.17g}\" rpy=\"{:.17g} {:.17g} {:.17g}\"/>", p.x(), p.y(), p.z(), rpy.x(),
                     rpy.y(), rpy.z());
}

// `wanted`, or wanted_2, wanted_3, ... when a joint of the chain has that name.
std::string free_name(const std::string& wanted, const std::set<std::string>& taken) {
  std::string name = wanted;
  for (int k = 2; taken.count(name); ++k) name = wanted + "_" + std::to_string(k);
  return name;
}

// URDF joints have no offset: a revolute offset becomes a rotation in the origin
// about the axis (same motion, q measured the same way), a prismatic one a shift along it.
Eigen::Isometry3d with_offset(const Eigen::Isometry3d& before, const Joint& j) {
  if (j.offset == 0) return before;
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  if (j.type == JointType::Revolute) {
    shift.linear() = Eigen::AngleAxisd(j.offset, j.axis).toRotationMatrix();
  } else {
    shift.translation() = j.offset * j.axis;
  }
  return before * shift;
}

std::string kinegen_element(const ChainModel& model) {
  std::string prefer;
  for (IkPreference p : model.ik_preferences) prefer += (prefer.empty() ? "" : " ") + std::string(to_string(p));
  std::string attributes = prefer.empty() ? "" : " prefer=\"" + prefer + "\"";
  if (model.ik_free_joint >= 0)
    attributes += " free_joint=\"" + urdf_edit::xml_attribute(model.joints[model.ik_free_joint].name) + "\"";
  return "  <kinegen base=\"world\" tip=\"tool\"" + attributes + "/>\n";
}

// Throws std::logic_error when `text` does not read back as `model` (names, types, limits, FK).
void check_reads_back(const std::string& text, const ChainModel& model) {
  ChainModel back;
  try {
    back = parse_urdf_text(text, model.name + ".urdf");
  } catch (const RobotFileError& e) {
    throw std::logic_error(std::string("kinegen wrote a URDF that does not read back: ") + e.what());
  }
  const double to_metres = metres_per_unit(model.length_unit);
  bool same = back.dof() == model.dof();  // (the name is read as an identifier: identifier_of)
  for (int i = 0; same && i < model.dof(); ++i) {
    const Joint &a = model.joints[i], &b = back.joints[i];
    const double scale = a.type == JointType::Prismatic ? to_metres : 1.0;
    same = a.name == b.name && a.type == b.type && std::abs(a.lower * scale - b.lower) <= 1e-12 * (1 + std::abs(b.lower)) &&
           std::abs(a.upper * scale - b.upper) <= 1e-12 * (1 + std::abs(b.upper));
  }
  std::mt19937_64 rng(38);
  const double tolerance = 1e-9 * std::max(1.0, model.reach() * to_metres);
  for (int k = 0; same && k < 16; ++k) {
    const Eigen::VectorXd q = k == 0 ? Eigen::VectorXd::Zero(model.dof()) : random_configuration(model, rng);
    Eigen::VectorXd q_back = q;
    for (int i = 0; i < model.dof(); ++i) {
      if (model.joints[i].type == JointType::Prismatic) q_back[i] *= to_metres;
    }
    Eigen::Matrix4d expected = numeric::fk(model, q).matrix();
    expected.topRightCorner<3, 1>() *= to_metres;
    same = (numeric::fk(back, q_back).matrix() - expected).cwiseAbs().maxCoeff() <= tolerance;
  }
  if (!same) throw std::logic_error("kinegen wrote a URDF of '" + model.name + "' that does not read back as the arm");
}

}  // namespace

std::string urdf_text(const ChainModel& model) {
  std::set<std::string> taken;
  for (const Joint& j : model.joints) {
    if (!taken.insert(j.name).second) {
      throw std::invalid_argument(fmt::format("{}: two joints are named '{}': a URDF needs a name per joint", model.name, j.name));
    }
  }
  const double to_metres = metres_per_unit(model.length_unit);
  const std::string base_joint = free_name("base_mount", taken), tool_joint = free_name("tool_mount", taken);
  std::string out = "<?xml version=\"1.0\"?>\n<!--" +
                    urdf_edit::xml_comment(fmt::format(" Written by kinegen from {} ({}). Lengths in metres. ", model.source_path,
                                                       model.description)) +
                    "-->\n<robot name=\"" + urdf_edit::xml_attribute(model.name) + "\">\n" + kinegen_element(model) +
                    "  <link name=\"world\"/>\n";
  for (int i = 0; i <= model.dof(); ++i) out += fmt::format("  <link name=\"link{}\"/>\n", i);
  out += "  <link name=\"tool\"/>\n";
  out += fmt::format("  <joint name=\"{}\" type=\"fixed\"><parent link=\"world\"/><child link=\"link0\"/>{}</joint>\n",
                     base_joint, origin_tag(model.base, to_metres));
  Eigen::Isometry3d carry = Eigen::Isometry3d::Identity();  // the previous joint's `after`
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    const bool prismatic = j.type == JointType::Prismatic;
    const double scale = prismatic ? to_metres : 1.0;
    out += fmt::format(
        "  <joint name=\"{}\" type=\"{}\"><parent link=\"link{}\"/><child link=\"link{}\"/>{}"
        "<axis xyz=\"{:.17g} {:.17g} {:.17g}\"/><limit lower=\"{:.17g}\" upper=\"{:.17g}\" effort=\"0\" "
        "velocity=\"0\"/></joint>\n",
        urdf_edit::xml_attribute(j.name), prismatic ? "prismatic" : "revolute", i, i + 1,
        origin_tag(with_offset(carry * j.before, j), to_metres), j.axis.x(), j.axis.y(), j.axis.z(), j.lower * scale,
        j.upper * scale);
    carry = j.after;
  }
  out += fmt::format("  <joint name=\"{}\" type=\"fixed\"><parent link=\"link{}\"/><child link=\"tool\"/>{}</joint>\n",
                     tool_joint, model.dof(), origin_tag(carry * model.tool, to_metres));
  out += "</robot>\n";
  check_reads_back(out, model);
  return out;
}

}  // namespace kinegen
