// Edits of a URDF's text that keep everything else in it byte for byte
// (layout, comments, attribute order): a calibrated URDF differs from the
// user's file only where kinegen changed something (calibrated_urdf.cpp).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kinegen::urdf_edit {

struct Edits {
  std::vector<std::pair<std::string, std::string>> origins;  // joint name, its new <origin .../> tag
  // Attributes of the file's <kinegen .../> element, set (others kept), or of a new one first in <robot>.
  std::vector<std::pair<std::string, std::string>> kinegen_attributes;
  std::string comment;                    // a comment line put before the kinegen element
  std::string appended;                   // elements added at the end of <robot>, before </robot>
  std::vector<std::string> removed_tags;  // self-closing elements to remove first (e.g. "kinegen_joint_terms")
};

// The text with every comment and CDATA section blanked (same length, line
// ends kept), so that searches see only the document's elements.
std::string masked(const std::string& text);

// `text` as an XML attribute value between double quotes: & < > " ' as
// entities, tab, LF and CR as character references (so that attribute
// normalization keeps them). Names reach here as UTF-8 without other control
// characters (the readers refuse those).
std::string xml_attribute(const std::string& text);
// `text` as the body of an XML comment: no "--" and no "-" at the end, which
// XML forbids there (a file path or description may hold them).
std::string xml_comment(const std::string& text);

// The edited text, or nullopt when a place to edit is not found as expected
// (then the caller writes the document its XML library prints).
std::optional<std::string> apply(const std::string& source, const Edits& edits);

}  // namespace kinegen::urdf_edit
