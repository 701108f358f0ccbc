#include "kinegen/generator/emit_js.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <set>

#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>

#include "kinegen/generator/printer.hpp"
#include "kinegen/generator/derive.hpp"
#include "kinegen/generator/emit.hpp"
#include "emit_helpers.hpp"

namespace kinegen::gen {

namespace mustache = kainjow::mustache;

namespace {

// JavaScript: `const t0`, the frames as column-major 4 x 4 arrays (three.js
// Matrix4.elements: (row, column) at column * 4 + row) f[k], vectors as arrays.
class JsDialect final : public Dialect {
 public:
  std::string declaration(const std::string& name) const override { return "const " + name; }

 protected:
  std::string pose_entry(const Place& p) const override { return fmt::format("f[{}][{}]", p.index, p.column * 4 + p.row); }
  std::string matrix_entry(const Place& p) const override {
    throw std::logic_error("generator: the JavaScript target has no matrix output " + p.name);
  }
};
const JsDialect kJs;

// `const s1 = Math.sin(q[0]), c1 = Math.cos(q[0]);` for each joint whose sine or cosine `program` uses.
mustache::data trig_lines(const Program& program, const std::vector<double>& angle_offset, const ChainModel& model, int& pairs) {
  const std::set<std::string> used = used_symbols(program);
  mustache::data lines{mustache::data::type::list};
  pairs = 0;
  for (int i = 0; i < model.dof(); ++i) {
    const std::string j = std::to_string(i + 1);
    const double offset = angle_offset[i];
    const std::string angle = offset == 0 ? fmt::format("q[{}]", i) : fmt::format("q[{}] + {}", i, format_double(offset));
    std::vector<std::string> parts;
    if (used.count("s" + j)) parts.push_back(fmt::format("s{} = Math.sin({})", j, angle));
    if (used.count("c" + j)) parts.push_back(fmt::format("c{} = Math.cos({})", j, angle));
    if (parts.empty()) continue;
    lines.push_back("const " + fmt::format("{}", fmt::join(parts, ", ")) + ";");
    ++pairs;
  }
  return lines;
}

// A JavaScript number: limits may be infinite.
std::string js_numbers(const std::vector<double>& values) {
  std::vector<std::string> items;
  for (double v : values) items.push_back(std::isfinite(v) ? format_double(v) : v > 0 ? "Infinity" : "-Infinity");
  return "[" + fmt::format("{}", fmt::join(items, ", ")) + "]";
}

// A program's temporaries and non-zero outputs as JavaScript statements.
void set_statements(mustache::data& data, const Program& program, int output_indent) {
  data.set("temporaries", lines_data(temporary_statements(program, kJs, 2)));
  data.set("output_lines", lines_data(output_statements(program, kJs, output_indent, true)));  // the arrays start at zero
}

// A calibrated file's joint terms: effectiveJoints(q), which frames(q) applies first.
void set_terms(mustache::data& data, const ChainModel& model) {
  if (model.joint_terms.empty()) {
    data.set("terms", mustache::data::type::bool_false);
    return;
  }
  const DerivedJointTerms derived = derive_joint_terms(model);
  mustache::data terms;
  int pairs = 0;
  terms.set("trig", trig_lines(derived.offsets, derived.angle_offset, model, pairs));
  set_statements(terms, derived.offsets, 2);
  data.set("terms", terms);
}

}  // namespace

std::string generate_js(const ChainModel& model, const std::string& source_file, JsForm form) {
  const DerivedFrames derived = derive_frames(model);
  mustache::data data;
  data.set("module", form == JsForm::Module ? mustache::data::type::bool_true : mustache::data::type::bool_false);
  data.set("version", kGeneratorVersion);
  data.set("name", model.name);
  data.set("name_literal", nlohmann::json(model.name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  data.set("description", one_line(model.description.empty() ? model.name : model.description));
  data.set("source_file", one_line(source_file));
  data.set("source_hash", content_hash(model.source_text));
  data.set("dof", std::to_string(model.dof()));
  data.set("frame_count", std::to_string(model.dof() + 2));
  data.set("length_unit", to_string(model.length_unit));
  data.set("reach", format_double(model.reach()));
  nlohmann::json names = nlohmann::json::array(), types = nlohmann::json::array();
  std::vector<double> lower, upper;
  for (const Joint& joint : model.joints) {
    names.push_back(joint.name);
    types.push_back(to_string(joint.type));
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
  }
  data.set("joint_names", names.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  data.set("joint_types", types.dump());
  data.set("lower", js_numbers(lower));
  data.set("upper", js_numbers(upper));
  int pairs = 0;
  data.set("trig", trig_lines(derived.program, derived.angle_offset, model, pairs));
  set_statements(data, derived.program, 4);
  set_terms(data, model);
  const OpCount ops = count_ops(derived.program);
  data.set("sincos", std::to_string(pairs));
  data.set("mul", std::to_string(ops.mul));
  data.set("add", std::to_string(ops.add));
  return render("robot.js", data);
}

}  // namespace kinegen::gen
