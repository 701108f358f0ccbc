// A URDF joint's <origin xyz rpy> read from the XML itself (io internal; the
// URDF reader and the calibrated-URDF writer share it). urdfdom's getRPY()
// snaps any pitch within 0.26 degrees of +-90 to exactly +-90 and so loses up
// to 4.5 mrad of the rotation, and its quaternion turns quarter turns into
// 2e-16 instead of 0: the attribute's own numbers through xyz_rpy give the
// exact rotation, with exact zeros that the generated code folds away.
#pragma once

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace kinegen::urdf_origin {

struct Origin {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose() const;
};

// The joint's origin (zeros without an <origin>); nullopt when an attribute is
// not three numbers.
std::optional<Origin> read(const tinyxml2::XMLElement* joint);

// The <joint name="name"> element of <robot> (nullptr if none).
const tinyxml2::XMLElement* joint_element(const tinyxml2::XMLElement* robot, const std::string& name);

}  // namespace kinegen::urdf_origin
