// The real UR10 of the IPA dataset (Series A, development data) read through a
// tracker format of examples/tracker/, split into even rows (fit) and odd rows
// (held out), and a fit set re-split as two series seen by a moved tracker.
#pragma once

#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/tracker_file.hpp"
#include "real_data.hpp"
#include "kinegen/registry/registry.hpp"

namespace kinegen::testing {

// The rows of `all` with index parity `parity` (0: even, 1: odd).
inline Measurements every_other(const Measurements& all, std::size_t parity) {
  Measurements m;
  m.kind = all.kind;
  for (std::size_t k = parity; k < all.size(); k += 2) {
    m.q.push_back(all.q[k]);
    m.position.push_back(all.position[k]);
    if (all.kind == Measurement::Pose) m.rotation.push_back(all.rotation[k]);
  }
  return m;
}

struct Ur10SeriesA {
  std::unique_ptr<Robot> robot;
  Measurements all, fit, held;
};

// Empty when the real data (real_data.hpp: KINEGEN_REAL_DATA or ../shared/data/realdata) is not there.
inline std::optional<Ur10SeriesA> ur10_series_a(const std::string& format_name) {
  namespace fs = std::filesystem;
  const fs::path data = test_support::real_data_dir() / "ipa_ur10_landgraf/Series_A/measurements_grid.csv";
  if (!fs::exists(data)) return std::nullopt;
  Ur10SeriesA d;
  d.robot = load_robot(std::string(KINEGEN_SOURCE_DIR) + "/examples/python/ur10.yaml");
  const TrackerFormat format =
      read_tracker_format(std::string(KINEGEN_SOURCE_DIR) + "/examples/tracker/" + format_name, d.robot->model());
  d.all = read_tracker_measurements(data.string(), d.robot->model(), format, nullptr);
  d.fit = every_other(d.all, 0);
  d.held = every_other(d.all, 1);
  return d;
}

// A sensor pose: a turn about `axis`, then `offset`.
inline Eigen::Isometry3d sensor_pose(double turn, const Eigen::Vector3d& axis, const Eigen::Vector3d& offset) {
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.linear() = Eigen::AngleAxisd(turn, axis.normalized()).toRotationMatrix();
  S.translation() = offset;
  return S;
}

// `fit` as two interleaved series (rows in pairs, so both see the whole
// workspace), the second seen through a tracker moved by `moved`
// (x_moved = moved * x; orientations turned with it).
inline std::vector<Measurements> two_series(const Measurements& fit, const Eigen::Isometry3d& moved) {
  std::vector<Measurements> halves(2);
  for (std::size_t k = 0; k < fit.size(); ++k) {
    const int half = (k / 2) % 2;
    Measurements& m = halves[half];
    m.kind = fit.kind;
    m.q.push_back(fit.q[k]);
    m.position.push_back(half == 0 ? fit.position[k] : Eigen::Vector3d(moved * fit.position[k]));
    if (fit.kind == Measurement::Pose) {
      m.rotation.push_back(half == 0 ? fit.rotation[k] : so3::log(moved.linear() * so3::exp(fit.rotation[k])));
    }
  }
  return halves;
}

}  // namespace kinegen::testing
