// The visual meshes of a URDF chain's links (for drawing the arm: kinegen view).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

struct UrdfMesh {
  int frame = 0;  // the chain frame it moves with: 0 the base link, k the child link of movable joint k
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // the visual's pose in that frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::string link, filename;  // as the URDF names them
  std::string path;            // the file found on disk; empty when it was not, and then:
  std::string problem;         // why ("file not found", "not a regular file", "leaves its package")
};

// The <visual><geometry><mesh> elements of the links from the chain's base link
// to its tip (links hung on fixed joints included) of a model read from a URDF.
// A filename "package://PKG/REST" is looked for as PKG/REST in the URDF's folder
// and the folders above it (or REST in a folder named PKG); REST may not climb out
// of PKG (".."). "file://" and plain paths are taken as they are (relative to
// the URDF's folder). Only regular files are found. Empty for other models.
std::vector<UrdfMesh> urdf_chain_meshes(const ChainModel& model);

}  // namespace kinegen
