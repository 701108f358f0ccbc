// Fixed-point contacts on disk (docs/calibration.md): joint configurations in
// which the tool point sat at a named fixed point whose position is unknown (a
// ball in a socket, a probe tip in a cone). CSV with the header
// q1,...,qn,point; rows that share a name share the point. Errors name the
// file, line, column and column name (MeasurementFileError).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen {

struct PointContacts {
  std::vector<std::string> names;  // the points, in order of first appearance
  std::vector<Eigen::VectorXd> q;  // one configuration per row
  std::vector<int> point;          // index into names, per row
  std::vector<int> line;           // the row's line in its file (0 when not read from one)
  std::string path;                // the file read
  std::size_t size() const { return q.size(); }
  // Rows at point p.
  std::size_t count(int p) const;
  // The index of a point name, or -1.
  int find(const std::string& name) const;
};

// "" when `name` can name a fixed point (1 to 64 letters, digits, '_', '-' or
// '.'), else why not: the one rule of contacts files, plan-poses --point and
// the Python functions.
std::string point_name_problem(const std::string& name);

// A fixed point to plan contacts at: its name and about where it is (the
// robot's world frame and length unit).
struct NamedPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};
// "NAME,X,Y,Z" (plan-poses --point): throws std::invalid_argument naming what
// is wrong (the name by point_name_problem; the position is checked by the planner).
NamedPoint parse_named_point(const std::string& text);

// A known distance between two named points (the robot file's length unit).
struct KnownDistance {
  std::string a, b;
  double value = 0;
};

// Reads FILE (header q1,...,qn,point; each name as point_name_problem allows). Throws MeasurementFileError for another
// header (e.g. another robot's joint count), a bad cell, or a point with fewer
// than 2 rows (it names the point and its row's line).
PointContacts read_point_contacts(const std::string& path, const ChainModel& model);
// The tool point held on a corner of the calibration board (calibrate --images
// --touches): its joint values and the corner's index (row by row from 0).
struct CornerTouch {
  Eigen::VectorXd q;
  int corner = 0;
};
// Reads FILE (header q1,...,qn,corner) for a board of `corners` inner corners.
// Throws MeasurementFileError naming the line and cell of a joint value out of
// range or a corner that is not an index from 0 to corners - 1.
std::vector<CornerTouch> read_corner_touches(const std::string& path, const ChainModel& model, int corners);

void write_point_contacts(const std::string& path, const ChainModel& model, const PointContacts& contacts);

// "A,B,VALUE" (calibrate --distance): throws std::invalid_argument quoting the
// text and saying what is wrong (the caller names its option).
KnownDistance parse_known_distance(const std::string& text);
// Every distance must name two different points of `contacts`, each pair once
// (in either order); throws std::invalid_argument "<named>A,B,VALUE: ..."
// naming the unknown point and the file's points, or the pair's other
// distance. `named` says how the caller's user gave it: the CLI's
// "--distance ", Python's and the library's "the distance ".
void check_distances(const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                     const std::string& named = "the distance ");

// Contacts at fixed points made by the tools of several branches of a tree
// (two hands at one socket: docs/trees.md). CSV whose header names URDF
// joints, `point` (the fixed point's name) and `tool` (the link whose origin
// touched it), in any order; each tool's chain runs from `base` to its link.
struct TreeContacts {
  std::vector<std::string> names;  // the points, in order of first appearance
  std::vector<std::string> tools;  // the tool links, in order of first appearance
  std::vector<TreeChain> chains;   // base -> each tool
  std::vector<Eigen::VectorXd> q;  // per row: its tool chain's joint values
  std::vector<int> point, tool, line;
  std::size_t size() const { return q.size(); }
};
// Throws MeasurementFileError (file, line, column) for a header without
// `point` or `tool`, another column that is not a joint of the tree or is given
// twice, a tool that is not a link of the tree or whose way from `base` has no
// moving joint, a joint of a tool's way with no column and no `held` value, a
// bad cell, or a point with fewer than 2 rows.
TreeContacts read_tree_contacts(const std::string& path, const TreeModel& tree, const std::string& base,
                                const std::map<std::string, double>& held = {});

}  // namespace kinegen
