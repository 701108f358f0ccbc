// A pose plan's figures as `plan-poses` and `simulate --loop` print them (and
// report.json could): observability indices, and for a loop the view limits,
// the candidates they refused and the joints off the loop's way.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/identification/identifiability.hpp"

namespace kinegen::report {

// {"O1": ..., "O5": ...}.
nlohmann::ordered_json observability_json(const ObservabilityIndices& o);
// The planned and random indices as a text table (a header line, then one line each).
std::string observability_table(const ObservabilityIndices& planned, const ObservabilityIndices& random);

// {drawn, seen, refused: {out_of_reach, out_of_view, out_of_range, not_facing, collision}}.
nlohmann::ordered_json view_counts_json(const ViewCounts& counts);
// The view's limits (angles in degrees, lengths in m) and the collision test's pairs.
nlohmann::ordered_json view_limits_json(const LoopView& view);
// The joints off the loop's way (by name) and their values at rest.
nlohmann::ordered_json rest_posture_json(const LoopView& view);

}  // namespace kinegen::report
