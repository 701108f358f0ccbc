// Fixed-point contacts on disk (docs/calibration.md): joint configurations in
// which the tool point sat at a named fixed point whose position is unknown (a
// ball in a socket, a probe tip in a cone). CSV with the header
// q1,...,qn,point; rows that share a name share the point. Errors name the
// file, line, column and column name (MeasurementFileError).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/file_error.hpp"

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

// A known distance between two named points (the robot file's length unit).
struct KnownDistance {
  std::string a, b;
  double value = 0;
};

// Reads FILE (header q1,...,qn,point; a point name is 1 to 64 characters of
// letters, digits, '_', '-' or '.'). Throws MeasurementFileError for another
// header (e.g. another robot's joint count), a bad cell, or a point with fewer
// than 2 rows (it names the point and its row's line).
PointContacts read_point_contacts(const std::string& path, const ChainModel& model);
void write_point_contacts(const std::string& path, const ChainModel& model, const PointContacts& contacts);

// "A,B,VALUE" (--distance): throws std::invalid_argument naming what is wrong.
KnownDistance parse_known_distance(const std::string& text);
// Every distance must name two different points of `contacts`, each pair once
// (in either order); throws std::invalid_argument naming the unknown point and
// the file's points, or the pair's other distance.
void check_distances(const PointContacts& contacts, const std::vector<KnownDistance>& distances);

}  // namespace kinegen
