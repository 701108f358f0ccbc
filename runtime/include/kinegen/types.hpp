// Small vocabulary types shared by the model and by generated code.
#pragma once

namespace kinegen {

enum class JointType { Revolute, Prismatic };
enum class LengthUnit { Millimetre, Metre };
enum class AngleUnit { Degree, Radian };
enum class DhConvention { Standard, Modified };

}  // namespace kinegen
