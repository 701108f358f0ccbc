#include "urdf_text_edit.hpp"

#include <iterator>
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

// The joint element of the kinematic tree: a <joint> with a type (a
// transmission's <joint name=...> has none), outside comments.
bool replace_origin(std::string& text, const std::string& joint, const std::string& tag) {
  const std::string view = masked(text);
  const std::regex start("<joint\\b[^>]*\\bname\\s*=\\s*[\"']" + escaped(joint) + "[\"'][^>]*>");
  std::smatch open;
  bool found = false;
  for (auto it = std::sregex_iterator(view.begin(), view.end(), start); it != std::sregex_iterator(); ++it) {
    if (std::regex_search(it->str(), std::regex(R"(\btype\s*=)"))) {
      if (found) return false;  // two such joints: not ours to choose
      open = *it;
      found = true;
    }
  }
  if (!found || open.str().rfind("/>") == open.length() - 2) return false;
  const std::size_t body = static_cast<std::size_t>(open.position() + open.length());
  const std::size_t close = view.find("</joint>", body);
  if (close == std::string::npos) return false;
  std::smatch origin;
  const std::string inside = view.substr(body, close - body);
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
      tag.replace(static_cast<std::size_t>(m.position()), static_cast<std::size_t>(m.length()),
                  name + "=\"" + xml_attribute(value) + "\"");
    } else {
      tag.insert(tag.size() - 2, " " + name + "=\"" + xml_attribute(value) + "\"");
    }
  }
  return tag;
}

}  // namespace

// The text with every comment and CDATA section blanked (same length), so
// that searches see only the document's elements.
std::string masked(const std::string& text) {
  std::string out = text;
  for (const auto& [open, close] : {std::pair<std::string, std::string>{"<!--", "-->"}, {"<![CDATA[", "]]>"}}) {
    for (std::size_t at = out.find(open); at != std::string::npos; at = out.find(open, at)) {
      const std::size_t end = out.find(close, at + open.size());
      const std::size_t stop = end == std::string::npos ? out.size() : end + close.size();
      for (std::size_t i = at; i < stop; ++i) {
        if (out[i] != '\n') out[i] = ' ';
      }
      at = stop;
    }
  }
  return out;
}

std::string xml_attribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

std::string xml_comment(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out.push_back(' ');
    out.push_back(c);
  }
  if (!out.empty() && out.back() == '-') out.push_back(' ');
  return out;
}

std::optional<std::string> apply(const std::string& source, const Edits& edits) {
  std::string text = source;
  for (const std::string& tag : edits.removed_tags) {
    std::smatch m;
    std::string view = masked(text);
    while (std::regex_search(view, m, std::regex("[ \\t]*<" + escaped(tag) + "\\b[^>]*/>[ \\t]*\\n?"))) {
      text.erase(static_cast<std::size_t>(m.position()), static_cast<std::size_t>(m.length()));
      view = masked(text);
    }
    if (view.find("<" + tag) != std::string::npos) return std::nullopt;  // written with a closing tag
  }
  for (const auto& [joint, tag] : edits.origins) {
    if (!replace_origin(text, joint, tag)) return std::nullopt;
  }
  const std::string view = masked(text);
  std::smatch robot;
  if (!std::regex_search(view, robot, std::regex(R"(<robot\b[^>]*>)"))) return std::nullopt;
  const std::size_t robot_end = static_cast<std::size_t>(robot.position() + robot.length());
  // kinegen's element: one, self-closing; anything else is left to the XML library.
  const std::regex any_kinegen(R"(<kinegen[\s/>])");
  const auto count = std::distance(std::sregex_iterator(view.begin(), view.end(), any_kinegen), std::sregex_iterator());
  std::smatch kinegen;
  const std::string lead = edits.comment.empty() ? "" : edits.comment;
  if (count > 1) return std::nullopt;
  if (std::regex_search(view, kinegen, std::regex(R"(<kinegen\b[^>]*/>)"))) {
    const std::string indent = indent_at(text, static_cast<std::size_t>(kinegen.position()));
    const std::string tag =
        with_attributes(text.substr(static_cast<std::size_t>(kinegen.position()), static_cast<std::size_t>(kinegen.length())),
                        edits.kinegen_attributes);
    text.replace(static_cast<std::size_t>(kinegen.position()), static_cast<std::size_t>(kinegen.length()),
                 lead.empty() ? tag : lead + "\n" + indent + tag);
  } else {
    if (count > 0) return std::nullopt;  // a <kinegen> element with children
    const std::string tag = with_attributes("<kinegen/>", edits.kinegen_attributes);
    text.insert(robot_end, "\n  " + (lead.empty() ? "" : lead + "\n  ") + tag);
  }
  const std::size_t close = masked(text).rfind("</robot>");
  if (close == std::string::npos) return std::nullopt;
  if (!edits.appended.empty()) text.insert(close, edits.appended);
  return text;
}

}  // namespace kinegen::urdf_edit
