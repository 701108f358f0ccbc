#include "urdf_text_edit.hpp"

#include <regex>

namespace kinegen::urdf_edit {

namespace {

std::string escaped(const std::string& text) { return std::regex_replace(text, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); }

// The indentation of the line holding position `at`.
std::string indent_at(const std::string& text, std::size_t at) {
  const std::size_t line = text.rfind('\n', at);
  const std::size_t start = line == std::string::npos ? 0 : line + 1;
  std::size_t end = start;
  while (end < text.size() && (text[end] == ' ' || text[end] == '\t')) ++end;
  return text.substr(start, end - start);
}

bool replace_origin(std::string& text, const std::string& joint, const std::string& tag) {
  std::smatch open;
  const std::regex start("<joint\\b[^>]*\\bname\\s*=\\s*[\"']" + escaped(joint) + "[\"'][^>]*>");
  if (!std::regex_search(text, open, start) || open.str().back() != '>' || open.str().rfind("/>") == open.length() - 2) return false;
  const std::size_t body = static_cast<std::size_t>(open.position() + open.length());
  const std::size_t close = text.find("</joint>", body);
  if (close == std::string::npos) return false;
  std::smatch origin;
  const std::string inside = text.substr(body, close - body);
  if (std::regex_search(inside, origin, std::regex(R"(<origin\b[^>]*?/>)"))) {
    text.replace(body + static_cast<std::size_t>(origin.position()), static_cast<std::size_t>(origin.length()), tag);
    return true;
  }
  if (inside.find("<origin") != std::string::npos) return false;  // an <origin>...</origin> form: not ours to rewrite
  text.insert(body, "\n" + indent_at(text, static_cast<std::size_t>(open.position())) + "  " + tag);
  return true;
}

// The tag with each attribute set: its value replaced where it is there, added before "/>" where not.
std::string with_attributes(std::string tag, const std::vector<std::pair<std::string, std::string>>& attributes) {
  for (const auto& [name, value] : attributes) {
    const std::regex present("\\b" + escaped(name) + "\\s*=\\s*(\"[^\"]*\"|'[^']*')");
    std::smatch m;
    if (std::regex_search(tag, m, present)) {
      tag.replace(static_cast<std::size_t>(m.position()), static_cast<std::size_t>(m.length()), name + "=\"" + value + "\"");
    } else {
      tag.insert(tag.size() - 2, " " + name + "=\"" + value + "\"");
    }
  }
  return tag;
}

}  // namespace

std::optional<std::string> apply(const std::string& source, const Edits& edits) {
  std::string text = source;
  for (const std::string& tag : edits.removed_tags) {
    text = std::regex_replace(text, std::regex("[ \\t]*<" + escaped(tag) + "\\b[^>]*/>[ \\t]*\\n?"), "");
  }
  for (const auto& [joint, tag] : edits.origins) {
    if (!replace_origin(text, joint, tag)) return std::nullopt;
  }
  std::smatch robot;
  if (!std::regex_search(text, robot, std::regex(R"(<robot\b[^>]*>)"))) return std::nullopt;
  const std::size_t robot_end = static_cast<std::size_t>(robot.position() + robot.length());
  std::smatch kinegen;
  const std::string lead = edits.comment.empty() ? "" : edits.comment;
  if (std::regex_search(text, kinegen, std::regex(R"(<kinegen\b[^>]*/>)"))) {
    const std::string indent = indent_at(text, static_cast<std::size_t>(kinegen.position()));
    const std::string tag = with_attributes(kinegen.str(), edits.kinegen_attributes);
    text.replace(static_cast<std::size_t>(kinegen.position()), static_cast<std::size_t>(kinegen.length()),
                 lead.empty() ? tag : lead + "\n" + indent + tag);
  } else {
    if (text.find("<kinegen") != std::string::npos && text.find("<kinegen_") == std::string::npos) return std::nullopt;
    const std::string tag = with_attributes("<kinegen/>", edits.kinegen_attributes);
    text.insert(robot_end, "\n  " + (lead.empty() ? "" : lead + "\n  ") + tag);
  }
  const std::size_t close = text.rfind("</robot>");
  if (close == std::string::npos) return std::nullopt;
  if (!edits.appended.empty()) text.insert(close, edits.appended);
  return text;
}

}  // namespace kinegen::urdf_edit
