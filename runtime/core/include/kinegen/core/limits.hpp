// The sizes and value ranges kinegen accepts, checked where input is read
// (robot files, measurement and configuration files, camera files, images and
// the command line) with a located message. docs/limits.md explains each and
// what happens beyond it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace kinegen::limits {

// Files.
inline constexpr std::uintmax_t kMaxRobotFileBytes = 8u << 20;    // YAML or URDF
inline constexpr std::uintmax_t kMaxDataFileBytes = 1ull << 30;   // measurement / configuration CSV
inline constexpr std::uintmax_t kMaxCameraFileBytes = 1u << 20;   // camera YAML
inline constexpr std::uintmax_t kMaxImageFileBytes = 256u << 20;  // PNG, JPEG, ...
inline constexpr std::size_t kMaxUrdfElements = 4000;             // <link> plus <joint> elements
inline constexpr int kMaxJoints = 32;                             // moving joints of one chain
inline constexpr std::size_t kMaxMeasurementRows = 1'000'000;     // poses of one calibration file
inline constexpr std::size_t kMaxConfigurationRows = 10'000'000;  // rows of one batch / configuration file
inline constexpr double kMaxImagePixels = 50e6;                   // width * height of one image
inline constexpr int kMaxImageSide = 20'000;                      // pixels along either side

// Values. Lengths are in metres here; a robot file in mm allows 1000 times the number.
inline constexpr double kMaxLengthMetres = 1000;  // DH lengths, base/tool offsets, prismatic travel, positions
inline constexpr double kMaxAngle = 100;          // radians (about 16 turns): DH angles, limits, joint values
inline constexpr int kMaxCount = 1'000'000;       // simulated poses, check samples, random restarts

// The largest length accepted in a unit with `metres_per_unit` metres.
inline double max_length(double metres_per_unit) { return kMaxLengthMetres / metres_per_unit; }

// "" when |value| <= max and finite, else the reason ("must be finite" or
// "is out of range: |x| <= 1000 m").
inline std::string range_problem(double value, double max, const std::string& unit) {
  if (!std::isfinite(value)) return "must be finite";
  if (std::abs(value) > max) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", max);
    return std::string("is out of range (the magnitude must be at most ") + text + (unit.empty() ? "" : " ") + unit + ")";
  }
  return "";
}

}  // namespace kinegen::limits
