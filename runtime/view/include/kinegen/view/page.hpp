// The 3D page of a chain (kinegen view): one self-contained HTML file with
// three.js and the viewer (web/src, bundled by esbuild at build time), each
// arm's frames as the generator's JavaScript, and the scene's data as JSON. It
// opens from file:// and makes no request. The caller gathers the scene (IK
// solutions, measurements, identified parameters); this component draws it.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen::view {

struct Solution {
  Eigen::VectorXd q;
  bool within_limits = true;
  bool singular = false;
  bool chosen = false;
};

// One measured tool position and where each arm puts the tool at its q.
struct MeasuredPoint {
  Eigen::VectorXd q;
  Eigen::Vector3d measured, nominal, calibrated;
};

struct Parameter {
  std::string name;
  double value = 0;  // rad or the file's length unit
  std::string unit;
};

struct Eliminated {
  std::string name, reason;
};

// A URDF visual mesh, drawn on link frame `frame` (0: the base link, k: the child of joint k).
struct Mesh {
  int frame = 0;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // the visual's origin in that frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::string format;  // "stl" or "dae"
  std::string name;    // as the URDF names it
  std::string bytes;   // the file's content
};

// A loop through a tree robot (the report of calibrate --loop): the whole tree
// drawn at `values` (one per tree joint; the loop's own joints follow the
// page's sliders), the scene's chain being the loop's (tree_chain: link B in
// link A's frame), drawn at link A's pose.
struct TreeLoop {
  TreeModel tree;
  TreeChain loop;
  Eigen::VectorXd values;
};

struct Scene {
  ChainModel nominal;                    // the robot file's arm
  std::optional<ChainModel> calibrated;  // with a calibration: its errors folded into the chain
  std::string source_name;               // how the page names the robot file
  Eigen::VectorXd q;                     // the configuration shown first
  std::optional<Eigen::Isometry3d> target;
  std::vector<double> target_xyzrpy;  // the target as given (x, y, z, roll, pitch, yaw); empty: from `target`
  std::vector<Solution> solutions;    // kinegen's IK solutions of `target`
  std::vector<MeasuredPoint> points;
  std::vector<Parameter> identified;
  std::vector<Eliminated> eliminated;
  std::string measurement;  // what the eliminated parameters are eliminated for: "position" or "pose"
  std::vector<Mesh> meshes;
  std::vector<std::string> notes;  // shown in the page's Notes panel
  std::optional<TreeLoop> tree;    // a loop's page: the tree around the chain
};

// False when this kinegen was built without the page's script (no npm at build time).
bool page_available();

// The page's HTML.
std::string page_html(const Scene& scene);

}  // namespace kinegen::view
