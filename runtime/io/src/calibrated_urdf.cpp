// Calibrated URDFs: the identified errors folded into the joint origins of the
// source file (calibrated_file.hpp), so that drivers and URDF tools read the
// calibrated arm from the file they already use.
#include <fmt/format.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

#include "urdf_chain.hpp"
#include "calibrated_read_back.hpp"
#include "urdf_origin.hpp"
#include "urdf_text_edit.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

// The origin as the URDF reader reads it (urdf_origin.hpp).
Eigen::Isometry3d origin_of(const tinyxml2::XMLElement* joint) {
  const auto o = urdf_origin::read(joint);
  if (!o) throw std::invalid_argument("a joint origin is not three numbers");
  return o->pose();
}

tinyxml2::XMLElement* element(tinyxml2::XMLElement* robot, const char* tag, const std::string& name) {
  for (auto* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
    if (e->Attribute("name") && name == e->Attribute("name")) return e;
  }
  return nullptr;
}

std::string origin_tag(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation(), r = rpy_of(t.linear());
  return fmt::format("<origin xyz=\"{:.17g} {:.17g} {:.17g}\" rpy=\"{:.17g} {:.17g} {:.17g}\"/>", p.x(), p.y(), p.z(), r.x(),
                     r.y(), r.z());
}

// The joint's origin in the document, and the same edit for the source text.
void set_origin(tinyxml2::XMLElement* joint, const Eigen::Isometry3d& t, urdf_edit::Edits* edits = nullptr) {
  tinyxml2::XMLElement* origin = joint->FirstChildElement("origin");
  if (!origin) {
    origin = joint->GetDocument()->NewElement("origin");
    joint->InsertFirstChild(origin);
  }
  const Eigen::Vector3d p = t.translation(), r = rpy_of(t.linear());
  origin->SetAttribute("xyz", fmt::format("{:.17g} {:.17g} {:.17g}", p.x(), p.y(), p.z()).c_str());
  origin->SetAttribute("rpy", fmt::format("{:.17g} {:.17g} {:.17g}", r.x(), r.y(), r.z()).c_str());
  if (edits) edits->origins.emplace_back(joint->Attribute("name"), origin_tag(t));
}

// The chain's joints from the base link to the tip link, in order.
std::vector<urdf::JointConstSharedPtr> chain_joints(const urdf::ModelInterface& urdf, const ChainModel& model) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = urdf.getLink(model.urdf_tip); link && link->name != model.urdf_base;) {
    if (!link->parent_joint) throw std::invalid_argument(model.source_path + ": the chain no longer reaches the base");
    joints.push_back(link->parent_joint);
    link = urdf.getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

// The joint terms as a <kinegen_joint_terms> element (URDF tools ignore unknown
// elements), replacing one written before, with the geometry their lever arms
// are taken on (joint_term_geometry of the arm they were identified on: the
// origins this file had before the errors were folded in): every reader of the
// file evaluates them as the calibration did.
void set_joint_terms(tinyxml2::XMLElement* robot, const ChainModel& model, const JointTerms& terms, urdf_edit::Edits& edits) {
  if (auto* old = robot->FirstChildElement("kinegen_joint_terms")) robot->DeleteChild(old);
  edits.removed_tags.push_back("kinegen_joint_terms");
  if (terms.empty()) return;
  auto* e = robot->GetDocument()->NewElement("kinegen_joint_terms");
  std::string tag = "  <kinegen_joint_terms";
  auto set = [&](const char* name, const Eigen::VectorXd& v) {
    if (v.size() == 0) return;
    std::string text;
    for (int i = 0; i < v.size(); ++i) text += fmt::format("{}{:.17g}", i ? " " : "", v[i]);
    e->SetAttribute(name, text.c_str());
    tag += fmt::format(" {}=\"{}\"", name, text);
  };
  set("compliance", terms.compliance);
  set("sine", terms.sine);
  set("cosine", terms.cosine);
  const ChainModel lever = joint_term_geometry(model);
  Eigen::VectorXd origins(6 * (lever.dof() + 1));
  for (int k = 0; k <= lever.dof(); ++k) {
    const Eigen::Isometry3d& t = k < lever.dof() ? lever.joints[k].before : lever.tool;
    origins.segment<6>(6 * k) << t.translation(), rpy_of(t.linear());
  }
  set("lever", origins);
  robot->InsertEndChild(e);
  edits.appended += tag + "/>\n";
}

// The registration baseline as a <kinegen_registration mount_a mount_b/> element
// (calibrated_read_back.hpp: mount_attributes), replacing one written before.
void set_registration(tinyxml2::XMLElement* robot, const ChainModel& model, const Eigen::VectorXd& registration,
                      urdf_edit::Edits& edits) {
  if (auto* old = robot->FirstChildElement("kinegen_registration")) robot->DeleteChild(old);
  edits.removed_tags.push_back("kinegen_registration");
  const auto attributes = calibrated_detail::mount_attributes(registration, model.dof());
  if (attributes.empty()) return;
  auto* e = robot->GetDocument()->NewElement("kinegen_registration");
  std::string tag = "  <kinegen_registration";
  for (const auto& [name, value] : attributes) {
    e->SetAttribute(name.c_str(), value.c_str());
    tag += fmt::format(" {}=\"{}\"", name, value);
  }
  robot->InsertEndChild(e);
  edits.appended += tag + "/>\n";
}

// Whether `text` reads as `total` (the calibrated arm with its joint terms);
// throws RobotFileError when URDF tools refuse it.
bool reads_back(const std::string& text, const ChainModel& model, const ChainModel& total) {
  return calibrated_detail::same_calibrated_arm(parse_urdf_text(text, model.source_path), total);
}

// `wanted`, or wanted_2, ... when the document has an element `tag` of that name.
std::string free_name(tinyxml2::XMLElement* robot, const char* tag, const std::string& wanted) {
  std::string name = wanted;
  for (int k = 2; element(robot, tag, name); ++k) name = wanted + "_" + std::to_string(k);
  return name;
}

// E_n on a new fixed joint and link after the tip, when no fixed joint follows
// the last movable one (named so as to clash with none of the file's). Returns the link.
std::string add_tip_link(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* robot, const ChainModel& model,
                         const Eigen::Isometry3d& E, urdf_edit::Edits& edits) {
  const std::string link = free_name(robot, "link", model.urdf_tip + "_calibrated");
  const std::string joint = free_name(robot, "joint", link + "_joint");
  auto* l = doc.NewElement("link");
  l->SetAttribute("name", link.c_str());
  robot->InsertEndChild(l);
  auto* j = doc.NewElement("joint");
  j->SetAttribute("name", joint.c_str());
  j->SetAttribute("type", "fixed");
  j->InsertNewChildElement("parent")->SetAttribute("link", model.urdf_tip.c_str());
  j->InsertNewChildElement("child")->SetAttribute("link", link.c_str());
  set_origin(j, E);
  robot->InsertEndChild(j);
  using urdf_edit::xml_attribute;
  edits.appended += fmt::format(
      "  <link name=\"{0}\"/>\n  <joint name=\"{1}\" type=\"fixed\">\n    <parent link=\"{2}\"/>\n"
      "    <child link=\"{0}\"/>\n    {3}\n  </joint>\n",
      xml_attribute(link), xml_attribute(joint), xml_attribute(model.urdf_tip), origin_tag(E));
  return link;
}

// Whether the source file, as tinyxml2 prints it unchanged, reads as it did.
bool survives_round_trip(const ChainModel& model) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(model.source_text.c_str(), model.source_text.size()) != tinyxml2::XML_SUCCESS) return false;
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  try {
    return calibrated_detail::same_calibrated_arm(
        parse_urdf_text(printer.CStr(), model.source_path, model.urdf_base, model.urdf_tip), model);
  } catch (const RobotFileError&) {
    return false;
  }
}

}  // namespace

std::string calibrated_urdf_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& terms,
                                 const std::string& comment, const Eigen::VectorXd& registration) {
  const urdf::ModelInterfaceSharedPtr urdf = parse_urdf_quietly(model.source_text);
  tinyxml2::XMLDocument doc;
  if (!urdf || doc.Parse(model.source_text.c_str(), model.source_text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::invalid_argument(model.source_path + ": the URDF no longer parses");
  }
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (errors.size() != error_parameter_count(model.dof())) {
    throw std::invalid_argument(fmt::format("{} error parameters for a {}-joint robot", errors.size(), model.dof()));
  }
  urdf_edit::Edits edits;  // the same changes for the source text, which keeps the rest of the file as it is
  int k = 0;               // movable joints passed
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();  // fixed joints since the last movable one
  bool tool_done = false;
  for (const urdf::JointConstSharedPtr& j : chain_joints(*urdf, model)) {
    tinyxml2::XMLElement* joint = element(robot, "joint", j->name);
    const Eigen::Isometry3d E = error_isometry(errors.data() + kErrorsPerFrame * k);
    if (j->type == urdf::Joint::FIXED) {
      if (k == model.dof() && !tool_done) {  // E_n: into the first fixed joint after the last movable one
        set_origin(joint, E * origin_of(joint), &edits);
        tool_done = true;
      }
      fixed = fixed * origin_of(joint);
      continue;
    }
    // P^-1 E_{k} P O: the error acts before the fixed joints between, as in the chain model.
    set_origin(joint, fixed.inverse() * E * fixed * origin_of(joint), &edits);
    fixed = Eigen::Isometry3d::Identity();
    ++k;
  }
  const std::string tip =
      tool_done ? model.urdf_tip
                : add_tip_link(doc, robot, model, error_isometry(errors.data() + kErrorsPerFrame * model.dof()), edits);
  tinyxml2::XMLElement* kinegen = robot->FirstChildElement("kinegen");
  if (!kinegen) kinegen = static_cast<tinyxml2::XMLElement*>(robot->InsertFirstChild(doc.NewElement("kinegen")));
  kinegen->SetAttribute("base", model.urdf_base.c_str());
  kinegen->SetAttribute("tip", tip.c_str());
  kinegen->SetAttribute("nominal_hash", nominal_hash_of(model).c_str());  // the arm the errors were identified on
  edits.kinegen_attributes = {{"base", model.urdf_base}, {"tip", tip}, {"nominal_hash", nominal_hash_of(model)}};
  set_joint_terms(robot, model, terms, edits);
  // A registration on a calibrated URDF would be on its folded origins, not on
  // the nominal arm validate compares with: only a nominal URDF's is kept.
  set_registration(robot, model, model.nominal_hash.empty() ? registration : Eigen::VectorXd(), edits);
  const std::string note = urdf_edit::xml_comment(" Calibrated by kinegen: " + comment +
                                                  ". The identified errors are folded into the origins of the chain's joints. ");
  robot->InsertFirstChild(doc.NewComment(note.c_str()));
  edits.comment = "<!--" + note + "-->";
  ChainModel total = model;
  apply_errors(total, errors);
  total.joint_terms = terms;
  // The user's file with only these edits; else the document as tinyxml2 prints it.
  if (const auto edited = urdf_edit::apply(model.source_text, edits)) {
    try {
      if (reads_back(*edited, model, total)) return *edited;
    } catch (const RobotFileError&) {
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  const std::string text = printer.CStr();
  bool same = false;
  try {
    same = reads_back(text, model, total);
  } catch (const RobotFileError& e) {
    // tinyxml2 reads some malformed XML leniently and then writes it in a form it refuses; else the values are to blame.
    if (survives_round_trip(model))
      throw std::logic_error(fmt::format("kinegen: the calibrated URDF for '{}' does not read back ({})", model.name, e.what()));
    throw std::invalid_argument(model.source_path +
                                ": cannot write a calibrated URDF that URDF tools would read the same: the "
                                "source file's XML does not survive a round trip (" +
                                e.what() + "); check it with check_urdf");
  }
  if (!same)
    throw std::logic_error(
        fmt::format("kinegen: the calibrated URDF for '{}' does not read back as the calibrated arm", model.name));
  return text;
}

}  // namespace kinegen
