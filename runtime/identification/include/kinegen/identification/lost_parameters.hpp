// What a campaign loses without one of its measurements: the parameters one
// analysis keeps and another (the same model without that measurement)
// eliminates, with the reason (`kinegen model --measure points|cameras`).
#pragma once

#include <string>
#include <vector>

#include "kinegen/identification/identifiability.hpp"

namespace kinegen {

// The parameters `with` keeps and `without` eliminates, each as "NAME:
// explanation" (the rule `without` gives).
std::vector<std::string> lost_parameters(const IdentifiabilityReport& with, const IdentifiabilityReport& without);

// What contacts at two fixed points lose without a known distance between them:
// `with` (analyze_point_identifiability with one) against the same layout
// without (sample_point_layout(model, 2, 20)).
std::vector<std::string> lost_without_distance(const ChainModel& model, const IdentifiabilityReport& with);

// What camera views of a board lose without the tool's touches on it: `with`
// (analyze_camera_identifiability with touches) against the analysis without.
std::vector<std::string> lost_without_touches(const ChainModel& model, const IdentifiabilityReport& with);

}  // namespace kinegen
