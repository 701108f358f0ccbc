// The C family's targets (emit.hpp): c, <name>.h and <name>.c in C99, and
// cpp-standalone, <name>_standalone.hpp for a C++17 compiler alone. Both are
// printed by CDialect (c_dialect.hpp) from the derivation the C++ header is
// printed from, through templates/c_robot.*.mustache and
// cpp_standalone.hpp.mustache, which share the cfamily_*.mustache code.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "c_dialect.hpp"
#include "emit_helpers.hpp"
#include "kinegen/generator/derive.hpp"
#include "kinegen/generator/derive_ik.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"
#include "kinegen/kinematics/joint_terms.hpp"

namespace kinegen::gen {

const std::string& template_text(const std::string& name);  // templates.cpp

namespace mustache = kainjow::mustache;

namespace {

mustache::data flag(bool b) { return b ? mustache::data::type::bool_true : mustache::data::type::bool_false; }

// A constant of the C code: a literal of the scalar type, INFINITY for an unlimited joint.
std::string literal(const CDialect& d, double v) {
  if (std::isinf(v)) return v > 0 ? "INFINITY" : "-INFINITY";
  return d.constant(v + 0.0);  // + 0.0: no "-0.0"
}

std::string literals(const CDialect& d, const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ", ") + literal(d, v);
  return out;
}

// What the functions call, so that the C code defines only those (an unused static function is a warning).
struct Calls {
  bool sin = false, cos = false;
};

// One straight-line function: the sines and cosines it reads, its temporaries and outputs.
mustache::data function_data(const Program& program, const std::vector<double>& angle_offset, const CDialect& d, bool skip_zeros,
                             mustache::data& counts, const char* name, Calls& calls) {
  mustache::data f;
  const std::set<std::string> used = used_symbols(program);
  std::vector<std::string> trig;
  for (std::size_t i = 0; i < angle_offset.size(); ++i) {
    const std::string j = std::to_string(i + 1);
    const std::string angle =
        angle_offset[i] == 0 ? fmt::format("q[{}]", i) : fmt::format("q[{}] + {}", i, literal(d, angle_offset[i]));
    std::string line;
    if (used.count("s" + j)) line += fmt::format("s{} = kg_sin({})", j, angle), calls.sin = true;
    if (used.count("c" + j)) line += fmt::format("{}c{} = kg_cos({})", line.empty() ? "" : ", ", j, angle), calls.cos = true;
    if (!line.empty()) trig.push_back("const kg_real " + line + ";");
  }
  f.set("trig", lines_data(trig));
  f.set("temporaries", lines_data(temporary_statements(program, d, 2)));
  f.set("output_lines", lines_data(output_statements(program, d, 2, skip_zeros)));
  const OpCount ops = count_ops(program);
  mustache::data row;
  row.set("label", fmt::format("{:<31}", name));
  row.set("summary", fmt::format("{} sincos, {} mul, {} add", trig.size(), ops.mul, ops.add));
  counts.push_back(row);
  return f;
}

// The tolerances of the IK support for the scalar type: the C++ header's for double; for
// float the same tests at float's rounding (its epsilon is 5e8 times double's).
void set_tolerances(mustache::data& data, const CDialect& d) {
  const bool f = d.scalar() == ScalarType::Float;
  const std::pair<const char*, double> values[] = {
      {"harmonic_slack", f ? 1e-5 : 1e-9},
      {"singular", f ? 1e-5 : 1e-9},
      {"rest_slack", f ? 1e-5 : 1e-9},
      {"leading_zero", f ? 1e-5 : 1e-9},
      {"small_angle", f ? 1e-3 : 1e-6},
      {"limit_slack", f ? 1e-6 : 1e-12},
      {"ik_polish", f ? 2e-6 : 1e-10},
      {"ik_accept", f ? 2e-5 : 1e-9},
      {"distinct", f ? 1e-4 : 1e-6},
      {"pivot_threshold", f ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon()},
      {"quadratic_slack", f ? 1e-5 : 1e-9},
      {"cubic_single", f ? 1e-5 : 1e-12},
      {"cubic_double", f ? 1e-3 : 1e-6},
      {"biquadratic", f ? 1e-10 : 1e-24},
      {"effective_degree", f ? 1e-5 : 1e-11},
      {"newton_stop", f ? 1e-7 : 1e-15},
      {"root_accept", f ? 1e-3 : 1e-7},
      {"terms_converged", f ? 2e-7 : 1e-15},
      {"terms_accept", f ? 2e-6 : 1e-13},
      {"pi", M_PI}};
  for (const auto& [name, value] : values) data.set(name, d.number(value));
}

// The link frames' bottom rows, which the straight-line code does not write.
mustache::data frame_indices(int frames) {
  mustache::data list{mustache::data::type::list};
  for (int k = 0; k < frames; ++k) list.push_back(std::to_string(k));
  return list;
}

// The chain of the closed forms without a spherical wrist, [R | t] row by row.
std::string transform_values(const CDialect& d, const Eigen::Isometry3d& t) {
  std::vector<double> v;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v.push_back(t.linear()(r, c));
    v.push_back(t.translation()[r]);
  }
  return literals(d, v);
}

// Three parallel axes: the structure's constants. `current` is the chain's angles phi at q = current.
void set_parallel_data(mustache::data& ik, const ClosedFormStructure& s, const CDialect& d, const Eigen::VectorXd& current) {
  const closed_form::ParallelAxes& p = *s.parallel;
  mustache::data transforms{mustache::data::type::list}, inverses{mustache::data::type::list};
  for (int k = 0; k < 7; ++k) {
    mustache::data row, inverse;
    row.set("values", transform_values(d, p.chain.C[k]));
    inverse.set("values", transform_values(d, p.chain.C[k].inverse()));
    transforms.push_back(row);
    inverses.push_back(inverse);
  }
  ik.set("transforms", transforms);
  ik.set("inverses", inverses);
  ik.set("signs", literals(d, std::vector<double>(p.chain.sign.begin(), p.chain.sign.end())));
  ik.set("point_in_6", literals(d, {p.point_in_6.x(), p.point_in_6.y(), p.point_in_6.z()}));
  ik.set("height", literal(d, p.height));
  ik.set("parallel_reach", literal(d, p.reach));
  ik.set("reversed", flag(s.reversed));
  for (const auto& [name, angle] : {std::pair{"psi2", p.psi2}, std::pair{"psi3", p.psi3}}) {
    ik.set(std::string("cos_") + name, literal(d, std::cos(angle)));
    ik.set(std::string("sin_") + name, literal(d, std::sin(angle)));
  }
  for (int k : {0, 5}) {
    const double phi = p.chain.sign[k] * (current[s.reversed ? 5 - k : k] + p.chain.offset[k]);
    ik.set("cos_current" + std::to_string(k), literal(d, std::cos(phi)));
    ik.set("sin_current" + std::to_string(k), literal(d, std::sin(phi)));
  }
}

// The IK of the C family, or why there is none: the spherical wrist and three parallel
// axes in closed form; the general 6R elimination (a 24 x 24 eigenproblem) is not ported.
// `polynomial`: the closed form solves a polynomial (whose cubic takes cosines).
std::string set_ik_data(mustache::data& data, const ChainModel& model, const CDialect& d, bool& polynomial) {
  // A singular branch keeps the joint at its value for q = 0 (ik()'s default `current`),
  // which the joint terms move: the geometric arm's joints at the effective q = delta(0).
  const Eigen::VectorXd current = model.joint_terms.empty() ? Eigen::VectorXd::Zero(model.dof())
                                                            : effective_joints(joint_term_geometry(model), model.joint_terms,
                                                                               Eigen::VectorXd::Zero(model.dof()));
  const DerivedIk wrist = derive_ik(model);
  std::string why;
  mustache::data ik;
  std::vector<double> offsets;
  if (wrist.available) {
    nlohmann::ordered_json unused;
    ik = wrist_ik_data(
        wrist, model, d, [&](double v) { return literal(d, v); }, -2, unused);
    ik.set("wrist", true);
    polynomial = wrist.equation != Joint3Equation::Harmonic;
    ik.set("real_roots", flag(polynomial));
    offsets.assign(wrist.offset, wrist.offset + 6);
    for (int k : {0, 3}) {
      ik.set("cos_offset" + std::to_string(k), literal(d, std::cos(current[k] + wrist.offset[k])));
      ik.set("sin_offset" + std::to_string(k), literal(d, std::sin(current[k] + wrist.offset[k])));
    }
    ik.set("ik_capacity", "16");
    ik.set("method", "spherical wrist");
  } else if (const auto s = find_closed_form(model, &why); s && s->kind == ClosedFormStructure::Kind::ParallelAxes) {
    set_parallel_data(ik, *s, d, current);
    ik.set("parallel", true);
    ik.set("real_roots", false);
    for (const Joint& j : model.joints) offsets.push_back(j.offset);
    ik.set("ik_capacity", "8");
    ik.set("method", "three parallel axes");
  } else {
    if (s && s->kind == ClosedFormStructure::Kind::General6R) {
      why =
          "the general 6R elimination (a 24 x 24 eigenproblem) is not in the C code yet; the C++ header and `kinegen ik` "
          "solve it";
    } else if (s) {
      why = "the spherical wrist " + s->detail + " is solved at run time only (kinegen ik, the C++ ClosedFormIk)";
    } else if (model.dof() != 6) {
      why = wrist.refusal;
    }
    data.set("ik", false);
    data.set("ik_max_solutions", "0");
    return why;
  }
  ik.set("ik_joint_offsets", literals(d, offsets));
  data.set("ik_max_solutions", "8");
  data.set("ik", ik);
  return "";
}

// kainjow's mustache leaves an empty line for each section; in the C code an empty line
// separates top-level declarations only: one is kept before an unindented line.
std::string tidy(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) {
      const bool next_top_level = i + 1 < lines.size() && !lines[i + 1].empty() && lines[i + 1][0] != ' ';
      const bool after_blank = !out.empty() && out.size() >= 2 && out[out.size() - 2] == '\n';
      if (!next_top_level || after_blank) continue;
    }
    out += lines[i] + "\n";
  }
  return out;
}

// The joints' limits (INFINITY where there is none) and types, as literal lists.
void set_joint_data(mustache::data& data, const ChainModel& model, const CDialect& d) {
  std::vector<double> lower, upper;
  std::string prismatic, prismatic_bool;
  bool infinite = false;
  for (const Joint& j : model.joints) {
    lower.push_back(j.lower);
    upper.push_back(j.upper);
    prismatic += std::string(prismatic.empty() ? "" : ", ") + (j.type == JointType::Prismatic ? "1" : "0");
    prismatic_bool += std::string(prismatic_bool.empty() ? "" : ", ") + (j.type == JointType::Prismatic ? "true" : "false");
    infinite = infinite || std::isinf(j.lower) || std::isinf(j.upper);
  }
  data.set("lower_limits", literals(d, lower));
  data.set("upper_limits", literals(d, upper));
  data.set("prismatic", prismatic);
  data.set("prismatic_bool", prismatic_bool);
  data.set("infinite_limits", flag(infinite));
}

// The template data of both C-family targets.
mustache::data c_family_data(const ChainModel& model, const TargetOptions& options, const CDialect& d) {
  mustache::data data;
  set_header_comment_data(data, model, options.source_file);
  std::string upper;
  for (char ch : model.name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  data.set("NAME", upper);
  data.set("struct_name", struct_name(model.name));
  data.set("real", to_string(d.scalar()));
  data.set("float", flag(d.scalar() == ScalarType::Float));
  data.set("frame_count", std::to_string(model.dof() + 1));
  data.set("reach", format_double(model.reach()));
  data.set("reach_literal", literal(d, model.reach()));
  set_joint_data(data, model, d);
  const IdentifiabilityReport position = analyze_identifiability(model, Measurement::Position);
  const IdentifiabilityReport pose = analyze_identifiability(model, Measurement::Pose);
  const DerivedKinematics derived = derive(model, position, pose);
  data.set("kept_position_count", std::to_string(position.kept.size()));
  mustache::data counts{mustache::data::type::list};
  Calls calls;
  data.set("fk", function_data(derived.fk, derived.angle_offset, d, false, counts, "fk", calls));
  data.set("jacobian", function_data(derived.jacobian, derived.angle_offset, d, false, counts, "jacobian", calls));
  data.set("frames", function_data(derived.frames, derived.angle_offset, d, false, counts, "frames", calls));
  data.set("identification_matrix_position", function_data(derived.identification_matrix_position, derived.angle_offset, d, true,
                                                           counts, "identification_matrix_position", calls));
  data.set("frame_indices", frame_indices(model.dof() + 1));
  if (model.joint_terms.empty()) {
    data.set("joint_terms", false);
  } else {
    const DerivedJointTerms terms = derive_joint_terms(model);
    mustache::data t;
    t.set("offsets", function_data(terms.offsets, terms.angle_offset, d, true, counts, "joint_term_offsets", calls));
    t.set("derivative", function_data(terms.derivative, terms.angle_offset, d, true, counts, "joint_term_derivative", calls));
    data.set("joint_terms", t);
  }
  data.set("functions", counts);
  // The float code's IK takes one Newton step with its residual in double (the fk in double).
  if (d.scalar() == ScalarType::Float && model.joint_terms.empty()) {
    const CDialect precise(ScalarType::Double, "double");
    mustache::data unused{mustache::data::type::list};
    Calls ignored;
    data.set("double_step", function_data(derived.fk, derived.angle_offset, precise, false, unused, "fk", ignored));
  } else {
    data.set("double_step", false);
  }
  set_tolerances(data, d);
  bool polynomial = false;
  const std::string no_ik = set_ik_data(data, model, d, polynomial);
  data.set("uses_sin", flag(calls.sin));
  data.set("uses_cos", flag(calls.cos || polynomial));
  data.set("has_ik", no_ik.empty() ? "1" : "0");
  data.set("ik_lines",
           wrapped_lines(no_ik.empty()
                             ? fmt::format("{}_ik: the closed form of {} ({}).", model.name, model.name, "see " + model.name + ".c")
                             : fmt::format("{}_ik returns {}_IK_NO_CLOSED_FORM: {}.", model.name, upper, no_ik),
                         92));
  data.set("no_ik_reason", no_ik);
  if (options.require_ik && !no_ik.empty()) {
    throw std::invalid_argument(options.source_file + ": --require-ik: " + model.name +
                                " has no closed-form inverse kinematics in the C code: " + no_ik);
  }
  for (const char* partial : {"c_body", "cfamily_ik_support", "cfamily_polynomial", "cfamily_ik_wrist", "cfamily_ik_wrist56",
                              "cfamily_ik_parallel", "cfamily_ik_solve", "cfamily_functions"}) {
    const std::string name = partial;
    data.set(name, mustache::partial([name] { return template_text(name); }));
  }
  return data;
}

// The files of a C-family target: each (path suffix, template) rendered from the shared data;
// `ik` and `no_ik` phrase the summary.
GeneratedFiles c_family_files(const ChainModel& model, const TargetOptions& options, bool c_target,
                              const std::vector<std::pair<std::string, std::string>>& files, const std::string& ik,
                              const std::string& no_ik) {
  mustache::data data = c_family_data(model, options, CDialect(options.scalar));
  data.set("c_target", flag(c_target));
  GeneratedFiles out;
  out.name = model.name;
  for (const auto& [suffix, name] : files)
    out.files.push_back({model.name + "/" + model.name + suffix, tidy(render(name, data))});
  const std::string why = data.get("no_ik_reason")->string_value();
  out.summary = why.empty() ? ik + ": closed form" : no_ik + ": " + why;
  return out;
}

}  // namespace

GeneratedFiles generate_c(const ChainModel& model, const TargetOptions& options) {
  return c_family_files(model, options, true, {{".h", "c_robot.h"}, {".c", "c_robot.c"}}, model.name + "_ik",
                        model.name + "_ik returns the no-closed-form code");
}

GeneratedFiles generate_cpp_standalone(const ChainModel& model, const TargetOptions& options) {
  return c_family_files(model, options, false, {{"_standalone.hpp", "cpp_standalone.hpp"}}, "ik()",
                        "ik() returns kIkNoClosedForm");
}

}  // namespace kinegen::gen
