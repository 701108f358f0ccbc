#include "kinegen/core/error_model.hpp"

namespace kinegen {

const char* to_string(Measurement measurement) { return measurement == Measurement::Position ? "position" : "pose"; }

std::string error_parameter_name(int index) {
  return std::string("eps_") + kErrorComponentNames[error_component(index)] + std::to_string(error_frame(index));
}

}  // namespace kinegen
