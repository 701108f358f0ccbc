// Helpers of the emitters (emit.cpp, emit_closed_form.cpp): lists wrapped at
// 100 columns, straight-line blocks as statements, template rendering.
#pragma once

#include <functional>
#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "kinegen/generator/derive_ik.hpp"
#include "kinegen/generator/printer.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// "a, b, c" broken into lines of at most 100 columns (continuation lines indented 6).
std::string wrap_list(const std::vector<std::string>& items);
std::string join_doubles(const std::vector<double>& values);
// A straight-line block printed inside a function body at `indent` spaces:
// its temporaries, then its outputs (which declare the block's results).
std::string block_text(const Program& program, const Dialect& dialect, int indent);
inline std::string block_text(const Program& program, int indent) { return block_text(program, cpp_dialect(), indent); }
// Lines as a mustache list (a template prints one per line).
kainjow::mustache::data lines_data(const std::vector<std::string>& lines);
// kainjow's mustache leaves an empty line for each section that renders nothing.
std::string without_blank_lines(const std::string& text);
// A text as a list of lines of at most `width` columns, for header comments.
kainjow::mustache::data wrapped_lines(const std::string& text, std::size_t width = 95);
// `text` on one line, for a comment of the generated code: every line end
// (\r, \n, U+2028, U+2029, which end a JavaScript comment too) becomes a space.
std::string one_line(const std::string& text);
// What every target's header comment says: the generator's version, the
// robot's name and description, its source and hash, its joints (joint_rows)
// and units; and dof.
void set_header_comment_data(kainjow::mustache::data& data, const ChainModel& model, const std::string& source_file);
// `text` on one line for a C or C++ `//` comment: one_line, trailing spaces
// dropped, and a "." after a final backslash (which would continue the comment
// onto the next line).
std::string comment_text(const std::string& text);
// The body of a C or C++ string literal: quotes and backslashes escaped, control
// characters in octal.
std::string c_literal(const std::string& text);
// The names of the symbols a program reads (q[0], s1, c2, ...).
std::set<std::string> used_symbols(const Program& program);
std::string render(const std::string& template_name, const kainjow::mustache::data& data);

// emit.cpp: the spherical-wrist solver's template data (flags, constants and
// blocks) in `dialect`, constants by `number`, blocks indented `indent` more
// than in the C++ header; block_ops gets each block's operation counts.
kainjow::mustache::data wrist_ik_data(const DerivedIk& ik, const ChainModel& model, const Dialect& dialect,
                                      const std::function<std::string(double)>& number, int indent,
                                      nlohmann::ordered_json& block_ops);

}  // namespace kinegen::gen
