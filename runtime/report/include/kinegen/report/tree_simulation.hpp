// `kinegen simulate` for a tree's several chains (docs/trees.md): a true tree
// (every joint on the chains' ways off its URDF origin by a drawn error, or a
// true tree's URDF this command wrote), and either markers on several links
// seen by one instrument (the CSV and the format file calibrate --tree-points
// reads) or the tools of several branches held at shared fixed points (the
// CSV calibrate --tree-contacts reads), with noise; the true tree as a URDF.
// Every output is checked writable before any is written.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/report/run_output.hpp"

namespace kinegen::report {

struct TreeSimulation {
  std::string robot;     // the tree's URDF
  std::string base;      // the chains' first link ("": the tree's root)
  std::string truth_in;  // the true tree: a URDF simulate wrote (its origins and markers); "": drawn
  // Markers (--tree-points): each on a link (name: the link), its position in the link's frame (metres).
  // Empty with truth_in: the true tree's <kinegen_point/> markers.
  std::vector<NamedPoint> markers;
  bool sensor = false;  // the markers in the instrument's own frame (a fixed pose, printed) instead of the base link's
  double hidden = 0;    // the fraction of rows that miss each marker (empty cells; every row sees one)
  // Or contacts (--tree-contacts): the tools and the fixed points (base link frame) each holds in turn.
  std::vector<std::string> tools;
  std::vector<NamedPoint> fixed_points;
  // Postures (markers: rows), or contacts per tool and fixed point.
  int poses = 60;
  // Per coordinate (metres): the markers' measurement noise, or how far a tool misses its point.
  double noise = 0;
  // The true tree's errors per joint on the ways: translation per coordinate (m), rotation per axis (rad).
  double translation_error = 1e-3, rotation_error = 0.25 * M_PI / 180;
  std::uint64_t seed = 1;
  std::string out, format_out, truth_out;  // the CSV, the markers' format file, the true tree's URDF ("": none)
};

// A true tree (simulate's draw, and the tests'): each of `joints` (tree joint
// indices, in this order) off its origin by a drawn error composed after it
// (origin * error), a translation of `translation_error` per coordinate, then
// a rotation of `rotation_error` per axis of a rotation vector (normal draws).
TreeModel drawn_true_tree(TreeModel tree, const std::vector<int>& joints, double translation_error, double rotation_error,
                          std::mt19937_64& rng);

// Throws std::invalid_argument naming the option (--tree-marker, --tree-tool,
// --point, --format-out, --truth-in, ...) for what cannot be simulated, and
// RobotFileError for links not in the tree or ways without a moving joint.
RunOutput simulate_tree(const TreeSimulation& in);

}  // namespace kinegen::report
