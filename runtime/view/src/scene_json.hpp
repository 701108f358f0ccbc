// The page's data: the scene as the JSON the viewer reads (web/src/viewer.js).
#pragma once

#include <nlohmann/json.hpp>

#include "kinegen/view/page.hpp"

namespace kinegen::view {

nlohmann::json scene_json(const Scene& scene);

}  // namespace kinegen::view
