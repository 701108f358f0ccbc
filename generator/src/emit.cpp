#include "kinegen/generator/emit.hpp"

#include "kinegen/core/file_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "kinegen/generator/printer.hpp"
#include "kinegen/generator/derive.hpp"
#include "kinegen/generator/derive_ik.hpp"
#include "kinegen/generator/emit_js.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "emit_helpers.hpp"
#include "emit_ik_data.hpp"

namespace kinegen::gen {

const std::string& template_text(const std::string& name);  // templates.cpp

namespace mustache = kainjow::mustache;

std::string struct_name(const std::string& robot_name) {
  std::string out;
  bool upper = true;
  for (char ch : robot_name) {
    if (ch == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    upper = false;
  }
  // A struct cannot have a member of its own name: the member types of the generated
  // structs (C++ and standalone) get an underscore, which no other robot's name gives.
  for (const char* member : {"JointVector", "Jacobian", "ErrorVector", "IkSolutions", "Joints", "Pose", "IkResult"}) {
    if (out == member) return out + "_Arm";
  }
  return out;
}

bool set_closed_form_ik_data(mustache::data& data, nlohmann::ordered_json& manifest_ik, const ChainModel& model,
                             std::string* why_not);  // emit_closed_form.cpp

namespace {

struct FunctionCode {
  mustache::data data{mustache::data::type::object};
  OpCount ops;
  int sincos = 0;
};

// skip_zeros: the function clears its output first, so exact zeros are not assigned.
FunctionCode function_code(const Program& program, int dof, bool skip_zeros) {
  FunctionCode code;
  const std::set<std::string> used = used_symbols(program);
  mustache::data aliases{mustache::data::type::list};
  for (int i = 0; i < dof; ++i) {
    const std::string j = std::to_string(i + 1);
    std::string alias;
    if (used.count("s" + j)) alias += fmt::format("&s{} = sn[{}]", j, i);
    if (used.count("c" + j)) alias += fmt::format("{}&c{} = cs[{}]", alias.empty() ? "" : ", ", j, i);
    if (alias.empty()) continue;
    aliases.push_back("const Scalar " + alias + ";");
    ++code.sincos;
  }
  code.data.set("has_trig", code.sincos ? mustache::data::type::bool_true : mustache::data::type::bool_false);
  code.data.set("trig_aliases", aliases);

  code.data.set("temporaries", lines_data(temporary_statements(program, cpp_dialect(), 4)));
  code.data.set("output_lines", lines_data(output_statements(program, cpp_dialect(), 4, skip_zeros)));
  code.ops = count_ops(program);
  return code;
}

// Numbers from the numeric rank analysis (SVD, least squares) differ in their
// last digits between builds (vector width, optimization): the manifest keeps 9
// significant digits so that it is the same wherever it is generated.
double rounded(double v) {
  if (v == 0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, 8 - static_cast<int>(std::floor(std::log10(std::abs(v)))));
  return std::round(v * scale) / scale;
}

// No analytic ik(): the reason (the closed forms' when one would apply), in
// the header's comment, in a C++ string literal and in the manifest.
void set_ik_refusal(mustache::data& data, nlohmann::ordered_json& manifest_ik, const ChainModel& model, const DerivedIk& ik,
                    std::string refusal) {
  if (model.dof() != 6) refusal = ik.refusal;
  if (model.dof() == 7) refusal += " (the run-time FreeJointIk holds one joint and solves the other six in closed form)";
  data.set("ik", mustache::data::type::bool_false);
  data.set("ik_refusal", refusal);
  data.set("ik_refusal_literal", c_literal(refusal));
  manifest_ik = {{"analytic", false}, {"reason", refusal}};
}

const char* joint3_equation_name(Joint3Equation equation) {
  return equation == Joint3Equation::Harmonic ? "harmonic" : equation == Joint3Equation::HalfAngle ? "half_angle" : "travel";
}

// The header comment's description of the spherical-wrist solver, wrapped at 100 columns.
mustache::data ik_description(const DerivedIk& ik) {
  std::string equation;
  switch (ik.equation) {
    case Joint3Equation::Harmonic:
      equation = ik.decoupled ? "|h(x)| = |g|, ka cos(x) + kb sin(x) + kc = 0 (two closed-form solutions)"
                              : "ka cos(x) + kb sin(x) + kc = 0, solved in closed form (two solutions)";
      break;
    case Joint3Equation::HalfAngle: equation = fmt::format("a polynomial of degree {} in tan(x / 2)", ik.degree); break;
    case Joint3Equation::Travel: equation = fmt::format("a polynomial of degree {} in the travel x", ik.degree); break;
  }
  const std::string method =
      ik.decoupled ? "joint 1 first (the wrist centre's offset along joint 2's axis is constant), then joints 2 and 3 "
                     "as a planar arm (the seed's method, section 4.5)"
                   : "Pieper's reduction: joint 3 from the equation joints 1 and 2 leave invariant";
  const std::string shoulder =
      ik.decoupled   ? "joint 1 from |w_xy| cos(phi - beta - theta1) = d (two solutions), joint 2 from g and h"
      : ik.full_rank ? "joint 2 from a 2 x 2 linear system, joint 1 from the wrist centre's horizontal angle"
                     : "joint 2 from a line-circle intersection (two branches), joint 1 from the wrist centre's horizontal angle";
  return wrapped_lines("Method: " + method + ". Joint 3's variable x (angle or travel, offset included) solves " + equation +
                       "; " + shoulder + "; joints 4, 5 and 6 from the wrist rotation.");
}

// The solver's straight-line blocks in `dialect`, in the order the template uses
// them, with their op counts; `indent` is added to the C++ header's indentation.
void set_ik_blocks(mustache::data& d, nlohmann::ordered_json& block_ops, const DerivedIk& ik, const Dialect& dialect, int indent) {
  mustache::data blocks{mustache::data::type::list};
  struct Block {
    const char* name;
    const Program* program;
    int indent;
  };
  std::vector<Block> list = {Block{"target", &ik.target, 4}};
  if (ik.decoupled) {
    list.insert(list.end(), {Block{"shoulder", &ik.shoulder, 6}, Block{"plane", &ik.plane, 6},
                             Block{"equation", &ik.equation_block, 6}, Block{"arm", &ik.arm, 8}});
  } else {
    list.insert(list.end(),
                {Block{"equation", &ik.equation_block, 4}, Block{"arm", &ik.arm, 6}, Block{"shoulder", &ik.shoulder, 8}});
  }
  list.insert(list.end(),
              {Block{"wrist_axis", &ik.wrist_axis, 8}, Block{"wrist5", &ik.wrist5, 10}, Block{"wrist6", &ik.wrist6, 10}});
  for (const Block& b : list) {
    d.set(std::string("ik_") + b.name, block_text(*b.program, dialect, b.indent + indent));
    const OpCount ops = count_ops(*b.program);
    mustache::data row;
    row.set("label", fmt::format("{:<11}", b.name));
    row.set("mul", std::to_string(ops.mul));
    row.set("add", std::to_string(ops.add));
    blocks.push_back(row);
    block_ops[b.name] = {{"mul", ops.mul}, {"add", ops.add}};
  }
  d.set("blocks", blocks);
}

}  // namespace

// The spherical-wrist solver's template data (flags, constants, blocks) in
// `dialect`, its constants written by `number` (the C++ header and the C
// family share the data; their templates differ).
mustache::data wrist_ik_data(const DerivedIk& ik, const ChainModel& model, const Dialect& dialect,
                             const std::function<std::string(double)>& number, int indent, nlohmann::ordered_json& block_ops) {
  mustache::data d;
  const char* kind = joint3_equation_name(ik.equation);
  auto flag = [](bool b) { return b ? mustache::data::type::bool_true : mustache::data::type::bool_false; };
  for (const char* k : {"harmonic", "half_angle", "travel"}) d.set(std::string("ik_") + k, flag(std::string(k) == kind));
  d.set("ik_revolute3", flag(ik.equation != Joint3Equation::Travel));
  d.set("ik_full_rank", flag(ik.full_rank));
  d.set("ik_decoupled", flag(ik.decoupled));
  d.set("ik_pieper", flag(!ik.decoupled));
  d.set("shoulder_offset", number(ik.shoulder_offset));
  // The wrist centre reaches joint 1's axis only when the shoulder offset is zero.
  d.set("shoulder_on_axis", std::abs(ik.shoulder_offset) < 1e-9 * model.reach());
  d.set("wrist_point", fmt::format("{}, {}, {}", number(ik.wrist_in_6.x()), number(ik.wrist_in_6.y()), number(ik.wrist_in_6.z())));
  d.set("along_x", number(ik.along.x()));
  d.set("along_y", number(ik.along.y()));
  d.set("travel_scale", number(ik.travel_scale));
  set_ik_blocks(d, block_ops, ik, dialect, indent);
  return d;
}

namespace {

// The analytic IK section of the template, or the reason there is none.
// Returns the section's template: ik (spherical wrist), ik_closed_form.
std::string set_ik_data(mustache::data& data, nlohmann::ordered_json& manifest_ik, const ChainModel& model) {
  const NominalStructure nominal = nominal_structure(model);  // a calibrated arm: its nominal chain's structure
  const DerivedIk ik = derive_ik(nominal.model);
  data.set("ik_includes", "");
  if (!ik.available) {
    std::string refusal;
    if (set_closed_form_ik_data(data, manifest_ik, model, &refusal)) return "ik_closed_form";
    set_ik_refusal(data, manifest_ik, model, ik, refusal);
    return "ik";
  }
  nlohmann::ordered_json block_ops = nlohmann::ordered_json::object();
  mustache::data d = wrist_ik_data(ik, nominal.model, cpp_dialect(), format_double, 0, block_ops);
  d.set("description_lines", ik_description(ik));
  d.set("joint_offsets", join_doubles(std::vector<double>(ik.offset, ik.offset + 6)));
  const char* kind = joint3_equation_name(ik.equation);
  set_ik_chain_data(d, model);
  manifest_ik = {{"analytic", true},
                 {"method", ik.decoupled ? "decoupled" : "pieper"},
                 {"joint3_equation", kind},
                 {"degree", ik.degree},
                 {"shoulder", ik.decoupled   ? "offset"
                              : ik.full_rank ? "linear"
                                             : "line_circle"},
                 {"wrist_centre_in_frame6", {ik.wrist_in_6.x(), ik.wrist_in_6.y(), ik.wrist_in_6.z()}},
                 {"blocks", block_ops}};
  std::string includes;
  set_calibrated_ik_data(d, manifest_ik, includes, nominal, 8);
  data.set("ik_includes", includes);
  data.set("ik", d);
  return "ik";
}

// What `kinegen generate` says of the IK: the method and form of ik(), or why there is none.
std::string ik_summary(const nlohmann::ordered_json& ik) {
  if (ik["analytic"].get<bool>() && ik.contains("joint3_equation")) {
    return fmt::format("analytic IK: ik(), {} method, joint 3 from a {} equation of degree {}", ik["method"].get<std::string>(),
                       ik["joint3_equation"].get<std::string>(), ik["degree"].get<int>());
  }
  if (ik["analytic"].get<bool>()) {
    return fmt::format("analytic IK: ik(), {} method ({}), up to {} solutions\n  not a simpler form: {}",
                       ik["method"].get<std::string>(), ik["structure"].get<std::string>(), ik["max_solutions"].get<int>(),
                       ik["simpler_forms"].get<std::string>());
  }
  return fmt::format("no analytic IK: {}; numeric IK (kinegen ik, numeric_ik) applies", ik["reason"].get<std::string>());
}

// The joint table of the header comment, joint types and limits.
void set_joint_data(mustache::data& data, const ChainModel& model, const DerivedKinematics& derived) {
  std::vector<std::string> types;
  std::vector<double> lower, upper;
  for (const Joint& joint : model.joints) {
    types.push_back(joint.type == JointType::Revolute ? "::kinegen::JointType::Revolute" : "::kinegen::JointType::Prismatic");
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  data.set("joint_types", wrap_list(types));
  data.set("lower_limits", join_doubles(lower));
  data.set("upper_limits", join_doubles(upper));
  data.set("angle_offsets", join_doubles(derived.angle_offset));
}

// Every straight-line function into the template data, with its operation
// counts (the header comment's table and the manifest's "functions").
nlohmann::ordered_json set_function_data(mustache::data& data, const ChainModel& model, const DerivedKinematics& derived) {
  nlohmann::ordered_json functions = nlohmann::ordered_json::object();
  mustache::data function_list{mustache::data::type::list};
  auto add_function = [&](const char* name, const Program& program, bool skip_zeros = false) {
    FunctionCode code = function_code(program, model.dof(), skip_zeros);
    data.set(name, code.data);
    mustache::data summary;
    summary.set("label", fmt::format("{:<31}", name));
    summary.set("sincos", std::to_string(code.sincos));
    summary.set("mul", std::to_string(code.ops.mul));
    summary.set("add", std::to_string(code.ops.add));
    function_list.push_back(summary);
    functions[name] = {{"sincos", code.sincos}, {"mul", code.ops.mul}, {"add", code.ops.add}};
  };
  add_function("fk", derived.fk);
  add_function("jacobian", derived.jacobian);
  add_function("frames", derived.frames);
  add_function("link_transforms", derived.links);
  add_function("base_transform", derived.base);
  add_function("tool_transform", derived.tool);
  add_function("error_jacobian_pose", derived.error_jacobian_pose, true);
  // The position rows are the pose function's first three: the angular rows
  // cost no operation, so one derivation serves both (the template delegates).
  mustache::data rows_of;
  rows_of.set("label", fmt::format("{:<31}", "error_jacobian_position"));
  rows_of.set("sincos", "0");
  rows_of.set("mul", "0");
  rows_of.set("add", "0");
  rows_of.set("note", " (rows 0-2 of error_jacobian_pose)");
  function_list.push_back(rows_of);
  functions["error_jacobian_position"] = {{"sincos", 0}, {"mul", 0}, {"add", 0}, {"rows_of", "error_jacobian_pose"}};
  add_function("identification_matrix_position", derived.identification_matrix_position, true);
  add_function("identification_matrix_pose", derived.identification_matrix_pose, true);
  if (!model.joint_terms.empty()) {
    const DerivedJointTerms terms = derive_joint_terms(model);
    add_function("joint_term_offsets", terms.offsets, true);
    add_function("joint_term_derivative", terms.derivative, true);
  }

  data.set("functions", function_list);
  return functions;
}

// The kept and eliminated error parameters of both measurements (tables in the
// header, the manifest's "identification").
nlohmann::ordered_json set_identification_data(mustache::data& data, const IdentifiabilityReport& position,
                                               const IdentifiabilityReport& pose) {
  nlohmann::ordered_json identification = nlohmann::ordered_json::object();
  for (const IdentifiabilityReport* report : {&position, &pose}) {
    const std::string kind = report == &position ? "position" : "pose";
    std::vector<std::string> indices, names;
    for (int k : report->kept) {
      indices.push_back(std::to_string(k));
      names.push_back("\"" + error_parameter_name(k) + "\"");
    }
    mustache::data eliminated{mustache::data::type::list};
    nlohmann::ordered_json eliminated_json = nlohmann::ordered_json::array();
    for (const ErrorParameter& p : report->parameters) {
      if (p.kept) continue;
      eliminated.push_back(fmt::format("{{\"{}\", \"{}\", \"{}\"}},", p.name, p.rule, p.absorption));
      nlohmann::ordered_json absorbed = nlohmann::ordered_json::array();
      for (const auto& [j, c] : p.absorbed_by) {
        absorbed.push_back({{"parameter", error_parameter_name(j)}, {"coefficient", rounded(c)}});
      }
      eliminated_json.push_back({{"name", p.name}, {"rule", p.rule}, {"explanation", p.explanation}, {"absorbed_by", absorbed}});
    }
    data.set("kept_" + kind + "_count", std::to_string(report->kept.size()));
    data.set("kept_" + kind + "_indices", wrap_list(indices));
    data.set("kept_" + kind + "_names", wrap_list(names));
    data.set("eliminated_" + kind + "_count", std::to_string(eliminated.list_value().size()));
    data.set("eliminated_" + kind, eliminated);
    std::vector<double> singular;
    for (int k = 0; k < report->singular_values.size(); ++k) singular.push_back(rounded(report->singular_values[k]));
    identification[kind] = {{"identifiable", report->kept.size()},
                            {"kept", std::vector<std::string>()},
                            {"eliminated", eliminated_json},
                            {"full_rank", report->full_rank},
                            {"configurations", report->configurations},
                            {"condition_number", rounded(report->condition_number)},
                            {"singular_values", singular}};
    for (int k : report->kept) identification[kind]["kept"].push_back(error_parameter_name(k));
  }
  return identification;
}

nlohmann::ordered_json manifest_of(const ChainModel& model, const std::string& source_file) {
  nlohmann::ordered_json manifest;
  manifest["generator"] = {{"name", "kinegen"}, {"version", kGeneratorVersion}};
  manifest["source"] = {{"file", source_file}, {"fnv1a64", content_hash(model.source_text)}};
  manifest["robot"] = {{"name", model.name},
                       {"description", model.description},
                       {"struct", "kinegen::generated::" + struct_name(model.name)},
                       {"dof", model.dof()},
                       {"convention", model.convention ? to_string(*model.convention) : "chain"},
                       {"units", {{"length", to_string(model.length_unit)}, {"angle", "rad"}}}};
  if (!model.urdf_tip.empty())
    manifest["robot"]["chain"] = {{"base", model.urdf_base}, {"tip", model.urdf_tip}, {"loop", model.urdf_loop}};
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const Joint& joint : model.joints) {
    joints.push_back({{"name", joint.name}, {"type", to_string(joint.type)}, {"limits", {joint.lower, joint.upper}}});
  }
  manifest["robot"]["joints"] = joints;
  manifest["header"] = model.name + ".hpp";
  manifest["javascript"] = model.name + ".mjs";
  return manifest;
}

// A calibrated file's joint terms: the terms struct's coefficients, the public
// struct's name and the manifest's entry. The geometric and the terms structs
// are <Name>_Geometric and <Name>_JointTerms: struct_name gives an underscore
// only in <Member>_Arm, so no other robot's struct can have these names.
nlohmann::ordered_json set_joint_terms_data(mustache::data& data, const ChainModel& model) {
  const std::string name = struct_name(model.name);
  data.set("struct_name", model.joint_terms.empty() ? name : name + "_Geometric");
  if (model.joint_terms.empty()) {
    data.set("joint_terms", mustache::data::type::bool_false);
    return nullptr;
  }
  mustache::data terms;
  terms.set("public_struct", name);
  terms.set("terms_struct", name + "_JointTerms");
  const Eigen::VectorXd c = joint_term_coefficients(model.joint_terms, model.dof());
  const int n = model.dof();
  std::vector<std::string> kinds;
  nlohmann::ordered_json manifest = {{"geometric_struct", "kinegen::generated::" + name + "_Geometric"}};
  for (int k = 0; k < 3; ++k) {
    static constexpr const char* kNames[3] = {"compliance", "sine", "cosine"};
    const Eigen::VectorXd v = c.segment(k * n, n);
    terms.set(kNames[k], join_doubles(std::vector<double>(v.data(), v.data() + n)));
    manifest[kNames[k]] = std::vector<double>(v.data(), v.data() + n);
    if (v.any()) kinds.push_back(kNames[k]);
  }
  terms.set("kinds", kinds.empty() ? std::string("all zero") : fmt::format("{}", fmt::join(kinds, ", ")));
  data.set("joint_terms", terms);
  return manifest;
}

}  // namespace

// The default target: the Eigen header, the JavaScript frames and the manifest.
GeneratedFiles generate_cpp(const ChainModel& model, const TargetOptions& options) {
  const std::string& source_file = options.source_file;
  if (model.source_text.find(")kinegen_source\"") != std::string::npos) {
    throw std::invalid_argument(source_file + ": the file contains the text ')kinegen_source\"', which cannot be embedded");
  }
  const IdentifiabilityReport position = analyze_identifiability(model, Measurement::Position);
  const IdentifiabilityReport pose = analyze_identifiability(model, Measurement::Pose);
  const DerivedKinematics derived = derive(model, position, pose);

  mustache::data data;
  set_header_comment_data(data, model, source_file);
  const nlohmann::ordered_json manifest_terms = set_joint_terms_data(data, model);
  data.set("source_text", model.source_text);
  data.set("length_unit_enum", model.length_unit == LengthUnit::Millimetre ? "Millimetre" : "Metre");
  set_joint_data(data, model, derived);
  data.set("reach", format_double(model.reach()));
  nlohmann::ordered_json manifest_ik;
  const std::string ik_template = set_ik_data(data, manifest_ik, model);
  const nlohmann::ordered_json functions = set_function_data(data, model, derived);
  data.set("error_count", std::to_string(error_parameter_count(model.dof())));
  const nlohmann::ordered_json identification = set_identification_data(data, position, pose);
  data.set("ik_wrist", mustache::partial([] { return template_text("ik_wrist"); }));
  data.set("ik_section", without_blank_lines(render(ik_template, data)));
  data.set("body", mustache::partial([] { return template_text("body"); }));
  data.set("outputs", mustache::partial([] { return template_text("outputs"); }));

  if (options.require_ik && !manifest_ik["analytic"].get<bool>()) {
    throw std::invalid_argument(source_file + ": --require-ik: " + model.name +
                                " has no closed-form inverse kinematics: " + manifest_ik["reason"].get<std::string>());
  }
  nlohmann::ordered_json manifest = manifest_of(model, source_file);
  manifest["functions"] = functions;
  manifest["identification"] = identification;
  manifest["inverse_kinematics"] = manifest_ik;
  if (!manifest_terms.is_null()) manifest["joint_terms"] = manifest_terms;
  GeneratedFiles files;
  files.name = model.name;
  const std::string dir = model.name + "/";
  files.files = {{dir + model.name + ".hpp", render("robot.hpp", data)},
                 {dir + model.name + ".mjs", generate_js(model, source_file, JsForm::Module)},
                 {dir + "manifest.json", manifest.dump(2) + "\n"}};
  files.summary = ik_summary(manifest_ik);
  return files;
}

}  // namespace kinegen::gen
