// The closed-form IK section for arms without a spherical wrist
// (templates/ik_closed_form.mustache) and its manifest entry.
#include <fmt/format.h>

#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>

#include "emit_helpers.hpp"
#include "emit_ik_data.hpp"
#include "kinegen/generator/printer.hpp"
#include "kinegen/generator/derive_closed_form.hpp"

namespace kinegen::gen {

namespace mustache = kainjow::mustache;

namespace {

std::string doubles(const double* v, int n) {
  std::vector<std::string> items;
  for (int i = 0; i < n; ++i) items.push_back(format_double(v[i] + 0.0));  // + 0.0: no "-0.0"
  return wrap_list(items);
}

void set_chain_data(mustache::data& d, const closed_form::AxisChain& chain) {
  mustache::data transforms{mustache::data::type::list};
  for (int k = 0; k < 7; ++k) {
    const Eigen::Isometry3d& t = chain.C[k];
    std::vector<std::string> items;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) items.push_back(format_double(t.linear()(r, c) + 0.0));
      items.push_back(format_double(t.translation()[r] + 0.0));
    }
    mustache::data row;
    row.set("index", std::to_string(k));
    row.set("values", wrap_list(items));
    transforms.push_back(row);
  }
  d.set("transforms", transforms);
  d.set("signs", doubles(chain.sign.data(), 6));
  d.set("chain_offsets", doubles(chain.offset.data(), 6));
}

}  // namespace

// True, with the section's data and the manifest entry, when the arm has a
// closed form of its own kind; false with the reason otherwise.
bool set_closed_form_ik_data(mustache::data& data, nlohmann::ordered_json& manifest_ik, const ChainModel& model,
                             std::string* why_not) {
  const NominalStructure nominal = nominal_structure(model);  // a calibrated arm: its nominal chain's structure
  const std::optional<DerivedClosedForm> derived = derive_closed_form(nominal.model, why_not);
  if (!derived) return false;
  const ClosedFormStructure& s = derived->structure;
  const bool general = s.kind == ClosedFormStructure::Kind::General6R;
  mustache::data d;
  d.set("max_solutions", std::to_string(s.max_solutions));
  d.set("method_name", s.name);
  d.set("capacity", general ? "24" : "8");
  d.set("structure_type", general ? "General6R" : "ParallelAxes");
  d.set("reversed", s.reversed ? mustache::data::type::bool_true : mustache::data::type::bool_false);
  d.set("reversed_bool", s.reversed ? "true" : "false");
  std::vector<double> offsets;
  for (const Joint& j : model.joints) offsets.push_back(j.offset);
  d.set("joint_offsets", join_doubles(offsets));
  std::string description = "Method: " + s.name + " (" + s.detail + ").";
  nlohmann::ordered_json blocks = nlohmann::ordered_json::object();
  if (general) {
    set_chain_data(d, derived->general_chain());
    Eigen::Matrix<double, 14, 27, Eigen::RowMajor> rows = derived->left;
    d.set("left", doubles(rows.data(), 14 * 27));
    d.set("right_block", block_text(derived->right, 4));
    const OpCount ops = count_ops(derived->right);
    blocks["right"] = {{"mul", ops.mul}, {"add", ops.add}};
    description += fmt::format(
        " Joints 1 and 2 leave Raghavan and Roth's fourteen equations by a null space; the 12 x 12 matrix polynomial in"
        " joint 3's half-angle is solved as a 24 x 24 eigenproblem, joints 4 and 5 from its null vector, joint 6 from the"
        " orientation. The right side's 126 coefficients ({} mul, {} add) are straight-line code below.",
        ops.mul, ops.add);
    d.set("ik_general", true);
    d.set("ik_parallel", false);
  } else {
    const closed_form::ParallelAxes& p = *s.parallel;
    set_chain_data(d, p.chain);
    d.set("point_in_6", fmt::format("{}, {}, {}", format_double(p.point_in_6.x()), format_double(p.point_in_6.y()),
                                    format_double(p.point_in_6.z())));
    d.set("height", format_double(p.height));
    d.set("psi2", format_double(p.psi2));
    d.set("psi3", format_double(p.psi3));
    d.set("reach", format_double(p.reach));
    description +=
        " Joint 1 from the circle the point where axes 5 and 6 meet keeps along the parallel axes (two solutions),"
        " joint 5 from the parallel direction seen in the tool frame (two), joint 6 from the rest of it, joints 2 to 4"
        " as a planar three-link arm (two).";
    d.set("ik_general", false);
    d.set("ik_parallel", true);
  }
  if (!s.passed.empty()) description += " Not a simpler form: " + s.passed + ".";
  d.set("description_lines", wrapped_lines(description));
  set_ik_chain_data(d, model);
  std::string includes =
      general ? "\n#include \"kinegen/codegen/general_6r_ik.hpp\"" : "\n#include \"kinegen/codegen/parallel_axes_ik.hpp\"";
  manifest_ik = {{"analytic", true},
                 {"method", general ? "general_6r" : "three_parallel_axes"},
                 {"structure", s.detail},
                 {"from_the_tool", s.reversed},
                 {"max_solutions", s.max_solutions},
                 {"simpler_forms", s.passed},
                 {"blocks", blocks}};
  set_calibrated_ik_data(d, manifest_ik, includes, nominal, s.max_solutions);
  data.set("ik_includes", includes);
  data.set("ik", d);
  return true;
}

}  // namespace kinegen::gen
