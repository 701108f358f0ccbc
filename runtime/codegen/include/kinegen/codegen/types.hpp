// Small vocabulary types shared by the model and by generated code.
#pragma once

#include <string_view>

namespace kinegen {

enum class JointType { Revolute, Prismatic };
enum class LengthUnit { Millimetre, Metre };
enum class AngleUnit { Degree, Radian };
enum class DhConvention { Standard, Modified };

// An error parameter a measurement cannot identify (tables in generated code).
struct EliminatedParameter {
  std::string_view name;        // "eps_z0"
  std::string_view rule;        // "revolute-axis", "prismatic-axis", "last-frame-rotation", ...
  std::string_view absorption;  // "eps_y1* = eps_y1 + eps_z0", or "no effect"
};

}  // namespace kinegen
