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
  std::string comment;          // a comment line put before the kinegen element
  std::string appended;         // elements added at the end of <robot>, before </robot>
  std::vector<std::string> removed_tags;  // self-closing elements to remove first (e.g. "kinegen_joint_terms")
};

// The edited text, or nullopt when a place to edit is not found as expected
// (then the caller writes the document its XML library prints).
std::optional<std::string> apply(const std::string& source, const Edits& edits);

}  // namespace kinegen::urdf_edit
