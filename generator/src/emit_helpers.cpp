#include "emit_helpers.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kinegen/generator/emit.hpp"
#include "kinegen/generator/printer.hpp"

namespace kinegen::gen {

const std::string& template_text(const std::string& name);  // templates.cpp

namespace mustache = kainjow::mustache;

// "a, b, c" broken into lines of at most 100 columns (continuation lines indented 6).
std::string wrap_list(const std::vector<std::string>& items) {
  std::string out, line;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
    if (!line.empty() && 6 + line.size() + 1 + piece.size() > 100) {
      out += line + "\n      ";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + piece;
  }
  return out + line;
}

std::string join_doubles(const std::vector<double>& values) {
  std::vector<std::string> items;
  for (double v : values) items.push_back(format_double(v));
  return wrap_list(items);
}

// A straight-line block printed inside a function body at `indent` spaces:
// its temporaries, then its outputs (which declare the block's results).
std::string block_text(const Program& program, const Dialect& dialect, int indent) {
  std::string out;
  for (const std::string& line : temporary_statements(program, dialect, indent)) out += line + "\n";
  for (const std::string& line : output_statements(program, dialect, indent)) out += line + "\n";
  if (!out.empty()) out.pop_back();  // the template ends the line
  return out;
}

mustache::data lines_data(const std::vector<std::string>& lines) {
  mustache::data list{mustache::data::type::list};
  for (const std::string& line : lines) list.push_back(line);
  return list;
}

// kainjow's mustache leaves an empty line for each section that renders
// nothing; templates whose output has no blank lines of its own go through this.
std::string without_blank_lines(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool separator = text.compare(i, 3, "\xE2\x80\xA8") == 0 || text.compare(i, 3, "\xE2\x80\xA9") == 0;
    if (separator) {
      out += ' ';
      i += 2;
    } else {
      out += text[i] == '\n' || text[i] == '\r' ? ' ' : text[i];
    }
  }
  return out;
}

std::string comment_text(const std::string& text) {
  std::string out = one_line(text);
  while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
  if (!out.empty() && out.back() == '\\') out += '.';
  return out;
}

std::string c_literal(const std::string& text) {
  std::string out;
  for (unsigned char ch : text) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch < 0x20 || ch == 0x7f) {
      out += fmt::format("\\{:03o}", ch);
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

void set_header_comment_data(mustache::data& data, const ChainModel& model, const std::string& source_file) {
  data.set("version", kGeneratorVersion);
  data.set("name", model.name);
  data.set("description", comment_text(model.description.empty() ? model.name : model.description));
  data.set("source_file", comment_text(source_file));
  data.set("source_file_literal", c_literal(source_file));
  data.set("source_hash", content_hash(model.source_text));
  data.set("dof", std::to_string(model.dof()));
  data.set("convention", std::string(model.convention ? to_string(*model.convention) : "general chain") +
                             (model.errors.size() ? ", calibrated (the file's identified errors are folded into the chain)" : ""));
  data.set("length_unit", to_string(model.length_unit));
  // The chain the code is of: a URDF's links (empty for a DH table), and whether it is a tree's loop.
  data.set("base_link_literal", c_literal(model.urdf_base));
  data.set("tip_link_literal", c_literal(model.urdf_tip));
  data.set("loop_value", model.urdf_loop ? "true" : "false");
  if (model.urdf_loop) {
    data.set("loop", comment_text("link " + model.urdf_tip + " in link " + model.urdf_base +
                                  "'s frame, through their lowest "
                                  "common ancestor; the joints on " +
                                  model.urdf_base +
                                  "'s side are traversed from child to "
                                  "parent (each its inverse placement, turning about -axis)."));
  } else {
    data.set("loop", mustache::data::type::bool_false);
  }
  const double angle_scale = model.file_angle_unit == AngleUnit::Degree ? 180.0 / M_PI : 1.0;
  mustache::data rows{mustache::data::type::list};
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    const DhRow row = i < static_cast<int>(model.dh.size()) ? model.dh[i] : DhRow{};
    const double limit_scale = joint.type == JointType::Revolute ? angle_scale : 1.0;
    const char* angle_unit = to_string(model.file_angle_unit);
    rows.push_back(fmt::format("{:<6} {:<10} {:<12.6g} {:<12.6g} {:<12.6g} {:<12.6g} [{:.6g}, {:.6g}]", i + 1,
                               to_string(joint.type), row.a, row.d, row.alpha * angle_scale, row.theta * angle_scale,
                               joint.lower * limit_scale, joint.upper * limit_scale) +
                   (i == 0 ? fmt::format("   ({}, {})", to_string(model.length_unit), angle_unit) : ""));
  }
  data.set("joint_rows", rows);
}

std::set<std::string> used_symbols(const Program& program) {
  std::set<std::string> names;
  auto collect = [&](const GiNaC::ex& e, auto&& self) -> void {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      names.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
      return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) self(e.op(i), self);
  };
  for (const Assignment& a : program.assignments()) collect(a.rhs, collect);
  for (const Output& o : program.outputs()) collect(o.value, collect);
  return names;
}

std::string render(const std::string& template_name, const mustache::data& data) {
  mustache::mustache tmpl(template_text(template_name));
  if (!tmpl.is_valid()) {
    throw std::logic_error("generator: template " + template_name + ": " + tmpl.error_message());
  }
  std::string out = tmpl.render(data);
  if (!tmpl.is_valid()) {
    throw std::logic_error("generator: template " + template_name + ": " + tmpl.error_message());
  }
  return out;
}

mustache::data wrapped_lines(const std::string& text, std::size_t width) {
  mustache::data lines{mustache::data::type::list};
  std::string line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace kinegen::gen
