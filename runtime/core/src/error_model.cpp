#include "kinegen/core/error_model.hpp"

#include "kinegen/codegen/enum_words.hpp"

namespace kinegen {

namespace {

constexpr EnumWords<Measurement, 2> kMeasurements = {{{Measurement::Position, "position"}, {Measurement::Pose, "pose"}}};

}  // namespace

const char* to_string(Measurement measurement) { return word_of(kMeasurements, measurement); }

std::string error_parameter_name(int index) {
  return std::string("eps_") + kErrorComponentNames[error_component(index)] + std::to_string(error_frame(index));
}

}  // namespace kinegen
