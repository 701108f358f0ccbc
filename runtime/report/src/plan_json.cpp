// A pose plan's figures (report/plan_json.hpp).
#include "kinegen/report/plan_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;
constexpr double kDeg = M_PI / 180;

}  // namespace

json observability_json(const ObservabilityIndices& o) {
  return json{{"O1", o.o1}, {"O2", o.o2}, {"O3", o.o3}, {"O4", o.o4}, {"O5", o.o5}};
}

std::string observability_table(const ObservabilityIndices& planned, const ObservabilityIndices& random) {
  std::string text = fmt::format("  {:<8} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "", "O1", "O2", "O3", "O4", "O5");
  for (const auto& [name, o] : {std::pair{"planned", planned}, std::pair{"random", random}}) {
    text += fmt::format("  {:<8} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g}\n", name, o.o1, o.o2, o.o3, o.o4, o.o5);
  }
  return text;
}

json view_counts_json(const ViewCounts& c) {
  return {{"drawn", c.drawn},
          {"seen", c.seen},
          {"refused",
           {{"out_of_reach", c.unreached},
            {"out_of_view", c.out_of_view},
            {"out_of_range", c.out_of_range},
            {"not_facing", c.not_facing},
            {"collision", c.collision}}}};
}

json view_limits_json(const LoopView& view) {
  const ViewLimits& v = view.limits();
  json fov = v.cone ? json{{"cone_deg", v.horizontal / kDeg}}
                    : json{{"horizontal_deg", v.horizontal / kDeg}, {"vertical_deg", v.vertical / kDeg}};
  return {{"fov", fov},
          {"range", {v.near, v.far}},
          {"facing_deg", v.facing / kDeg},
          {"target_normal", {v.normal.x(), v.normal.y(), v.normal.z()}},
          {"clearance", v.clearance},
          {"collision_pairs",
           {{"tested", view.collision().tested_pairs()}, {"touching_by_construction", view.collision().untested_pairs()}}}};
}

json rest_posture_json(const LoopView& view) {
  json rest = json::object();
  const TreeModel& tree = view.tree();
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    const auto& way = view.loop().joints;
    if (tree.joints[t].moves() && std::find(way.begin(), way.end(), static_cast<int>(t)) == way.end()) {
      rest[tree.joints[t].name] = view.rest()[static_cast<int>(t)];
    }
  }
  return rest;
}

}  // namespace kinegen::report
