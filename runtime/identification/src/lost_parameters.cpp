// What a campaign loses without one of its measurements (identification/lost_parameters.hpp).
#include "kinegen/identification/lost_parameters.hpp"

#include "kinegen/identification/camera_identifiability.hpp"
#include "kinegen/identification/point_identifiability.hpp"

namespace kinegen {

std::vector<std::string> lost_parameters(const IdentifiabilityReport& with, const IdentifiabilityReport& without) {
  std::vector<std::string> lost;
  for (int k : with.kept) {
    if (!without.parameters[k].kept) lost.push_back(without.parameters[k].name + ": " + without.parameters[k].explanation);
  }
  return lost;
}

std::vector<std::string> lost_without_distance(const ChainModel& model, const IdentifiabilityReport& with) {
  return lost_parameters(with, analyze_point_identifiability(model, sample_point_layout(model, 2, 20, {})));
}

std::vector<std::string> lost_without_touches(const ChainModel& model, const IdentifiabilityReport& with) {
  return lost_parameters(with, analyze_camera_identifiability(model, false));
}

}  // namespace kinegen
