// Calibrated URDFs of a loop through a tree: the loop's identified errors
// folded into the origins of the tree's joints where each belongs
// (core/tree_model.hpp: loop_origins), every other line of the file as it was,
// so that every branch reads the calibrated robot (calibrated_file.hpp).
#include <fmt/format.h>
#include <tinyxml2.h>

#include <cmath>
#include <map>
#include <sstream>

#include <random>
#include <stdexcept>

#include "calibrated_read_back.hpp"
#include "urdf_text_edit.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

std::string origin_tag(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation(), r = rpy_of(t.linear());
  return fmt::format("<origin xyz=\"{:.17g} {:.17g} {:.17g}\" rpy=\"{:.17g} {:.17g} {:.17g}\"/>", p.x(), p.y(), p.z(), r.x(),
                     r.y(), r.z());
}

// Whether `text`'s loop places link b in link a as `total` does (at its limits, zero and random joint values).
bool loop_reads_back(const std::string& text, const ChainModel& model, const ChainModel& total) {
  const ChainModel reread = tree_chain(parse_urdf_tree(text, model.source_path), model.urdf_base, model.urdf_tip).chain;
  const double tolerance = 1e-9 * std::max(1.0, total.reach());
  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> qs = {Eigen::VectorXd::Zero(total.dof()), total.lower_limits(), total.upper_limits()};
  for (int k = 0; k < 5; ++k) qs.push_back(random_configuration(total, rng));
  for (const Eigen::VectorXd& q : qs) {
    if ((numeric::fk(reread, q).matrix() - numeric::fk(total, q).matrix()).cwiseAbs().maxCoeff() > tolerance) return false;
  }
  return true;
}

}  // namespace

std::string calibrated_loop_urdf_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& terms,
                                      const std::string& comment, const Eigen::VectorXd& registration) {
  if (!terms.empty()) throw std::invalid_argument("joint terms are not written for a loop yet");
  if (errors.size() != error_parameter_count(model.dof())) {
    throw std::invalid_argument(fmt::format("{} error parameters for a {}-joint loop", errors.size(), model.dof()));
  }
  const TreeModel tree = parse_urdf_tree(model.source_text, model.source_path);
  const TreeChain loop = tree_chain(tree, model.urdf_base, model.urdf_tip);
  urdf_edit::Edits edits;
  for (const auto& [t, origin] : loop_origins(tree, loop, errors))
    edits.origins.emplace_back(tree.joints[t].name, origin_tag(origin));
  edits.comment = "<!-- Calibrated by kinegen: " + comment + ". The loop " + model.urdf_base + " -> " + model.urdf_tip +
                  "'s identified errors are folded into the origins of the joints on its way and of its two mounts. -->";
  // The loop's own element: the nominal it was identified on, and its registration.
  edits.removed_tags.push_back("kinegen_loop");
  std::string mounts;
  for (const auto& [name, value] : calibrated_detail::mount_attributes(registration, model.dof()))
    mounts += fmt::format(" {}=\"{}\"", name, value);
  edits.appended += fmt::format("  <kinegen_loop a=\"{}\" b=\"{}\" nominal_hash=\"{}\"{}/>\n", model.urdf_base, model.urdf_tip,
                                nominal_hash_of(model), mounts);
  const std::optional<std::string> edited = urdf_edit::apply(model.source_text, edits);
  ChainModel total = model;
  apply_errors(total, errors);
  if (!edited || !loop_reads_back(*edited, model, total)) {
    throw std::invalid_argument(model.source_path +
                                ": cannot write the calibrated loop into this URDF's text so that it reads "
                                "back as the calibrated loop (unusual XML layout); check it with check_urdf");
  }
  return *edited;
}

std::optional<Eigen::VectorXd> loop_registration(const ChainModel& loop) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(loop.source_text.c_str(), loop.source_text.size()) != tinyxml2::XML_SUCCESS) return std::nullopt;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const auto* e = robot ? robot->FirstChildElement("kinegen_loop") : nullptr; e; e = e->NextSiblingElement("kinegen_loop")) {
    const char *a = e->Attribute("a"), *b = e->Attribute("b");
    if (!a || !b || loop.urdf_base != a || loop.urdf_tip != b) continue;
    if (!e->Attribute("mount_a") && !e->Attribute("mount_b")) return std::nullopt;
    return calibrated_detail::mount_errors(*e, loop.dof(), loop.source_path, "kinegen_loop");
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> calibrated_detail::mount_attributes(const Eigen::VectorXd& registration, int dof) {
  if (registration.size() != error_parameter_count(dof)) return {};
  auto numbers = [&](int frame) {
    std::string text;
    for (int c = 0; c < kErrorsPerFrame; ++c)
      text += fmt::format("{}{:.17g}", c ? " " : "", registration[kErrorsPerFrame * frame + c]);
    return text;
  };
  return {{"mount_a", numbers(0)}, {"mount_b", numbers(dof)}};
}

Eigen::VectorXd calibrated_detail::mount_errors(const tinyxml2::XMLElement& e, int dof, const std::string& path,
                                                const std::string& tag) {
  Eigen::VectorXd errors = Eigen::VectorXd::Zero(error_parameter_count(dof));
  for (const auto& [name, frame] : {std::pair{"mount_a", 0}, std::pair{"mount_b", dof}}) {
    std::istringstream in(e.Attribute(name) ? e.Attribute(name) : "");
    for (int c = 0; c < kErrorsPerFrame; ++c) {
      double v = 0;
      if (!(in >> v) || !std::isfinite(v) || std::abs(v) > 1e3) {
        throw RobotFileError(path, e.GetLineNum(), 0, tag + "." + name,
                             "expected 6 error parameters (written by kinegen calibrate)");
      }
      errors[kErrorsPerFrame * frame + c] = v;
    }
  }
  return errors;
}

std::optional<Eigen::VectorXd> calibrated_detail::chain_registration(const ChainModel& model) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(model.source_text.c_str(), model.source_text.size()) != tinyxml2::XML_SUCCESS) return std::nullopt;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  const tinyxml2::XMLElement* e = robot ? robot->FirstChildElement("kinegen_registration") : nullptr;
  if (!e) return std::nullopt;
  return mount_errors(*e, model.dof(), model.source_path, "kinegen_registration");
}

ChainModel load_calibrated_loop(const std::string& path, const ChainModel& nominal, const std::string& name) {
  if (!is_urdf_path(path)) throw std::invalid_argument(name + ": a loop's calibration is a URDF of the whole tree (*.urdf)");
  return load_urdf_loop(path, nominal.urdf_base, nominal.urdf_tip);
}

namespace {

// The instrument's frame a tree was calibrated in: world_from_sensor in the base link's frame.
std::string sensor_frame_element(const std::string& base, const Eigen::Isometry3d& frame) {
  const Eigen::Vector3d p = frame.translation(), r = rpy_of(frame.linear());
  return fmt::format("  <kinegen_sensor_frame base=\"{}\" xyz=\"{:.17g} {:.17g} {:.17g}\" rpy=\"{:.17g} {:.17g} {:.17g}\"/>\n",
                     urdf_edit::xml_attribute(base), p.x(), p.y(), p.z(), r.x(), r.y(), r.z());
}

// Each point as a <`tag` name link xyz/> element.
std::string point_elements(const char* tag, const std::vector<LinkPoint>& points) {
  std::string out;
  for (const LinkPoint& p : points) {
    out += fmt::format("  <{} name=\"{}\" link=\"{}\" xyz=\"{:.17g} {:.17g} {:.17g}\"/>\n", tag, urdf_edit::xml_attribute(p.name),
                       urdf_edit::xml_attribute(p.link), p.xyz.x(), p.xyz.y(), p.xyz.z());
  }
  return out;
}

// The tree's text with new origin tags for some joints (tree joint -> tag), `points` as <kinegen_point/>
// elements (replacing those it had) and a comment line; nullopt when the text's layout is not editable.
std::optional<std::string> edited_tree(const TreeModel& tree, const std::map<int, std::string>& origins,
                                       const std::vector<LinkPoint>& points, const std::string& comment,
                                       const std::string& appended = "") {
  urdf_edit::Edits edits;
  for (const auto& [t, tag] : origins) edits.origins.emplace_back(tree.joints[t].name, tag);
  edits.comment = "<!-- " + urdf_edit::xml_comment(comment) + " -->";
  edits.removed_tags = {"kinegen_point", "kinegen_sensor_frame", "kinegen_registration_point"};
  edits.appended = point_elements("kinegen_point", points) + appended;
  return urdf_edit::apply(tree.source_text, edits);
}

}  // namespace

std::string tree_urdf_text(const TreeModel& tree, const std::vector<std::pair<int, Eigen::Isometry3d>>& origins,
                           const std::vector<LinkPoint>& points, const std::string& comment) {
  std::map<int, std::string> tags;
  for (const auto& [t, origin] : origins) tags[t] = origin_tag(origin);
  const std::optional<std::string> edited = edited_tree(tree, tags, points, comment);
  if (edited) {
    const TreeModel reread = parse_urdf_tree(*edited, tree.source_path);
    bool same = reread.joints.size() == tree.joints.size() && link_points(reread).size() == points.size();
    const TreeModel expected = with_origins(tree, origins);
    for (std::size_t t = 0; same && t < tree.joints.size(); ++t)
      same = (reread.joints[t].origin.matrix() - expected.joints[t].origin.matrix()).cwiseAbs().maxCoeff() < 1e-12;
    if (same) return *edited;
  }
  throw std::invalid_argument(tree.source_path +
                              ": cannot write the tree's new joint origins into this URDF's text (unusual XML layout)");
}

std::string calibrated_tree_urdf_text(const TreeModel& tree, const std::vector<TreeChain>& chains,
                                      const std::vector<Eigen::VectorXd>& errors, bool fold_ends,
                                      const std::vector<LinkPoint>& points, const std::string& comment,
                                      const std::optional<Eigen::Isometry3d>& sensor_frame,
                                      const std::vector<LinkPoint>& registration) {
  if (errors.size() != chains.size()) throw std::invalid_argument("one error vector per chain");
  urdf_edit::Edits edits;
  std::vector<ChainModel> totals;
  std::map<int, std::string> origins;  // tree joint -> its new origin
  for (std::size_t c = 0; c < chains.size(); ++c) {
    Eigen::VectorXd e = errors[c];
    if (!fold_ends) e.tail<kErrorsPerFrame>().setZero();
    for (const auto& [t, origin] : loop_origins(tree, chains[c], e)) {
      const std::string tag = origin_tag(origin);
      if (!origins.emplace(t, tag).second && origins[t] != tag) {
        // Shared frames have one value; a joint two chains place differently is a caller's error.
        throw std::invalid_argument("chains " + std::to_string(c) + " and another place joint " + tree.joints[t].name +
                                    " differently");
      }
    }
    totals.push_back(chains[c].chain);
    apply_errors(totals.back(), e);
  }
  const std::optional<std::string> edited =
      edited_tree(tree, origins, points,
                  "Calibrated by kinegen: " + comment + ". The identified errors of the chains from " +
                      tree.links[chains.front().a].name + " are folded into the origins of the joints on their ways.",
                  (sensor_frame ? sensor_frame_element(tree.links[chains.front().a].name, *sensor_frame) : "") +
                      point_elements("kinegen_registration_point", registration));
  for (std::size_t c = 0; edited && c < chains.size(); ++c) {
    if (!loop_reads_back(*edited, chains[c].chain, totals[c])) {
      throw std::invalid_argument(tree.source_path + ": the calibrated chain to " + chains[c].chain.urdf_tip +
                                  " does not read back");
    }
  }
  if (!edited)
    throw std::invalid_argument(tree.source_path +
                                ": cannot write the calibrated tree into this URDF's text (unusual XML layout)");
  return *edited;
}

namespace {

// The <`tag` name link xyz/> elements of a calibrated tree's URDF.
std::vector<LinkPoint> points_tagged(const TreeModel& calibrated, const char* tag) {
  std::vector<LinkPoint> out;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(calibrated.source_text.c_str(), calibrated.source_text.size()) != tinyxml2::XML_SUCCESS) return out;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const auto* e = robot ? robot->FirstChildElement(tag) : nullptr; e; e = e->NextSiblingElement(tag)) {
    const char *name = e->Attribute("name"), *link = e->Attribute("link"), *xyz = e->Attribute("xyz");
    LinkPoint p;
    std::istringstream in(xyz ? xyz : "");
    in >> p.xyz.x() >> p.xyz.y() >> p.xyz.z();
    if (!name || !link || calibrated.link(link) < 0 || !in || !p.xyz.allFinite() || p.xyz.norm() > 1e3) {
      throw RobotFileError(calibrated.source_path, e->GetLineNum(), 0, tag,
                           "expected name, a link of the tree and xyz (written by kinegen calibrate --tree-points)");
    }
    p.name = name;
    p.link = link;
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::vector<LinkPoint> link_points(const TreeModel& calibrated) { return points_tagged(calibrated, "kinegen_point"); }

std::vector<LinkPoint> registration_link_points(const TreeModel& calibrated) {
  return points_tagged(calibrated, "kinegen_registration_point");
}

std::optional<Eigen::Isometry3d> stored_sensor_frame(const TreeModel& calibrated, const std::string& base) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(calibrated.source_text.c_str(), calibrated.source_text.size()) != tinyxml2::XML_SUCCESS) return std::nullopt;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const auto* e = robot ? robot->FirstChildElement("kinegen_sensor_frame") : nullptr; e;
       e = e->NextSiblingElement("kinegen_sensor_frame")) {
    const char* at = e->Attribute("base");
    if (!at || base != at) continue;
    Eigen::Vector3d xyz, rpy;
    std::istringstream in(std::string(e->Attribute("xyz") ? e->Attribute("xyz") : "") + " " +
                          (e->Attribute("rpy") ? e->Attribute("rpy") : ""));
    in >> xyz.x() >> xyz.y() >> xyz.z() >> rpy.x() >> rpy.y() >> rpy.z();
    if (!in || !xyz.allFinite() || !rpy.allFinite() || xyz.norm() > 1e6 || rpy.cwiseAbs().maxCoeff() > 10) {
      throw RobotFileError(calibrated.source_path, e->GetLineNum(), 0, "kinegen_sensor_frame",
                           "expected xyz and rpy (written by kinegen calibrate --tree-points --frame sensor)");
    }
    return xyz_rpy(xyz, rpy);
  }
  return std::nullopt;
}

}  // namespace kinegen
