// The JavaScript target: a chain's forward kinematics of every frame as a small
// script or ES module (templates/robot.js.mustache), printed from the same
// symbolic frames as the C++ header. The 3D view (kinegen view) runs it in the page.
#pragma once

#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::gen {

enum class JsForm {
  Module,  // `export const robot`, `export function frames`: generated/<name>/<name>.mjs
  Script,  // the same declarations without `export`, for a page's inline <script>
};

// `source_file` is how the code names its source, as for the C++ header.
std::string generate_js(const ChainModel& model, const std::string& source_file, JsForm form);

}  // namespace kinegen::gen
