// Helpers of the emitters (emit.cpp, emit_closed_form.cpp): lists wrapped at
// 100 columns, straight-line blocks as statements, template rendering.
#pragma once

#include <kainjow/mustache.hpp>
#include <set>
#include <string>
#include <vector>

#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// "a, b, c" broken into lines of at most 100 columns (continuation lines indented 6).
std::string wrap_list(const std::vector<std::string>& items);
std::string join_doubles(const std::vector<double>& values);
// A straight-line block printed inside a function body at `indent` spaces.
std::string block_text(const Program& program, int indent);
// kainjow's mustache leaves an empty line for each section that renders nothing.
std::string without_blank_lines(const std::string& text);
// A text as a list of lines of at most `width` columns, for header comments.
kainjow::mustache::data wrapped_lines(const std::string& text, std::size_t width = 95);
// `text` on one line, for a comment of the generated code: every line end
// (\r, \n, U+2028, U+2029, which end a JavaScript comment too) becomes a space.
std::string one_line(const std::string& text);
// The names of the symbols a program reads (q[0], s1, c2, ...).
std::set<std::string> used_symbols(const Program& program);
std::string render(const std::string& template_name, const kainjow::mustache::data& data);

}  // namespace kinegen::gen
