#include "kinegen/error_model.hpp"

namespace kinegen {

const char* to_string(Measurement measurement) { return measurement == Measurement::Position ? "position" : "pose"; }

std::string error_parameter_name(int index) {
  return std::string("eps_") + kErrorComponentNames[index % kErrorsPerFrame] + std::to_string(index / kErrorsPerFrame);
}

}  // namespace kinegen
