#include "kinegen/calibration/tree_files.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

std::vector<ChainRows> tree_point_rows(const std::vector<Measurements>& points) {
  std::vector<ChainRows> out;
  for (std::size_t p = 0; p < points.size(); ++p) out.push_back({p, points[p], -1});
  return out;
}

std::vector<ChainRows> tree_contact_rows(const TreeContacts& contacts) {
  std::vector<ChainRows> out;
  for (std::size_t t = 0; t < contacts.tools.size(); ++t) {
    for (std::size_t p = 0; p < contacts.names.size(); ++p) {
      ChainRows r{t, {}, static_cast<int>(p)};
      for (std::size_t k = 0; k < contacts.size(); ++k) {
        if (contacts.tool[k] == static_cast<int>(t) && contacts.point[k] == static_cast<int>(p))
          r.rows.q.push_back(contacts.q[k]);
      }
      r.rows.position.assign(r.rows.size(), Eigen::Vector3d::Zero());
      if (r.rows.size() > 0) out.push_back(r);
    }
  }
  return out;
}

Eigen::Vector3d point_on_link(const ChainModel& chain, const Eigen::VectorXd& errors) {
  const Eigen::Isometry3d end = error_isometry(errors.data() + kErrorsPerFrame * chain.dof());
  return (chain.tool.inverse() * end * chain.tool).translation();
}

std::vector<LinkPoint> identified_points(const TreePointsFormat& format, const TreeCalibration& c) {
  std::vector<LinkPoint> out;
  for (std::size_t p = 0; p < format.points.size(); ++p) {
    out.push_back({format.points[p].name, format.points[p].link, point_on_link(format.points[p].chain.chain, c.errors[p])});
  }
  return out;
}

namespace {

// Each row's point in the base link's frame through its chain.
std::vector<Eigen::Vector3d> world_points(const ChainModel& chain, const Measurements& rows, const Eigen::Vector3d& point) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::VectorXd& q : rows.q) out.push_back(numeric::fk(chain, q) * point);
  return out;
}

// The frame mapping every measured row onto the chains' points (identity in the world frame).
Eigen::Isometry3d fitted_frame(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows,
                               const std::vector<Eigen::Vector3d>& points, bool sensor) {
  if (!sensor) return Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> world, measured;
  for (std::size_t p = 0; p < chains.size(); ++p) {
    const auto w = world_points(chains[p], rows[p], points[p]);
    world.insert(world.end(), w.begin(), w.end());
    measured.insert(measured.end(), rows[p].position.begin(), rows[p].position.end());
  }
  return register_points(world, measured);
}

}  // namespace

TreePointFit tree_point_fit(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows,
                            const std::vector<Eigen::Vector3d>& points, bool sensor, const Eigen::Isometry3d* frame) {
  const Eigen::Isometry3d world_from_sensor = frame ? *frame : fitted_frame(chains, rows, points, sensor);
  TreePointFit fit;
  double all = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < chains.size(); ++p) {
    const auto w = world_points(chains[p], rows[p], points[p]);
    double sum = 0;
    for (std::size_t k = 0; k < w.size(); ++k) sum += (world_from_sensor * rows[p].position[k] - w[k]).squaredNorm();
    fit.rms.push_back(std::sqrt(sum / static_cast<double>(std::max<std::size_t>(w.size(), 1))));
    fit.rows.push_back(w.size());
    all += sum;
    count += w.size();
  }
  fit.rms_all = std::sqrt(all / static_cast<double>(std::max<std::size_t>(count, 1)));
  return fit;
}

namespace {

// The registration's points on their links (alternating closed forms with the frame in a sensor's frame).
std::vector<Eigen::Vector3d> registered_points(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows,
                                               bool sensor) {
  std::vector<Eigen::Vector3d> points(chains.size(), Eigen::Vector3d::Zero());
  Eigen::Isometry3d world_from_sensor = Eigen::Isometry3d::Identity();
  for (int iteration = 0; iteration < (sensor ? 200 : 1); ++iteration) {
    // Each point on its link: the mean of the measured points carried into the link's frame.
    for (std::size_t p = 0; p < chains.size(); ++p) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < rows[p].size(); ++k)
        sum += numeric::fk(chains[p], rows[p].q[k]).inverse() * (world_from_sensor * rows[p].position[k]);
      points[p] = sum / static_cast<double>(std::max<std::size_t>(rows[p].size(), 1));
    }
    if (!sensor) break;
    const Eigen::Isometry3d next = fitted_frame(chains, rows, points, true);
    const double change = (next.matrix() - world_from_sensor.matrix()).cwiseAbs().maxCoeff();
    world_from_sensor = next;
    if (change < 1e-12) break;
  }
  return points;
}

}  // namespace

TreePointFit tree_point_registration(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows, bool sensor) {
  return tree_point_fit(chains, rows, registered_points(chains, rows, sensor), sensor);
}

std::vector<LinkPoint> tree_points_registration(const TreePointsFormat& format, const std::vector<Measurements>& rows, bool sensor) {
  std::vector<ChainModel> chains;
  for (const TreePointColumns& p : format.points) chains.push_back(p.chain.chain);
  const std::vector<Eigen::Vector3d> points = registered_points(chains, rows, sensor);
  std::vector<LinkPoint> out;
  for (std::size_t p = 0; p < points.size(); ++p) out.push_back({format.points[p].name, format.points[p].link, points[p]});
  return out;
}

TreePointsValidation validate_tree_points(const TreeModel& calibrated, const TreePointsFormat& format,
                                          const std::vector<Measurements>& rows, bool sensor) {
  const std::vector<LinkPoint> stored = link_points(calibrated), registration = registration_link_points(calibrated);
  std::vector<ChainModel> nominal, calibrated_chains;
  std::vector<Eigen::Vector3d> points, registered;
  for (const TreePointColumns& p : format.points) {
    const auto at = std::find_if(registration.begin(), registration.end(),
                                 [&](const LinkPoint& s) { return s.name == p.name && s.link == p.link; });
    if (at != registration.end()) registered.push_back(at->xyz);
    const auto it =
        std::find_if(stored.begin(), stored.end(), [&](const LinkPoint& s) { return s.name == p.name && s.link == p.link; });
    if (it == stored.end()) {
      throw std::invalid_argument("--calibration: " + calibrated.source_path + " stores no point '" + p.name + "' on " + p.link +
                                  " (calibrate --tree-points writes each point of its format)");
    }
    nominal.push_back(p.chain.chain);
    calibrated_chains.push_back(tree_chain(calibrated, format.base, p.link).chain);
    points.push_back(it->xyz);
  }
  TreePointsValidation v{
      tree_point_registration(nominal, rows, sensor), tree_point_fit(calibrated_chains, rows, points, sensor), {}, sensor};
  const std::optional<Eigen::Isometry3d> frame = sensor ? stored_sensor_frame(calibrated, format.base) : std::nullopt;
  if (frame) v.stored_frame = tree_point_fit(calibrated_chains, rows, points, true, &*frame);
  if (registered.size() == points.size()) v.registration = tree_point_fit(nominal, rows, registered, sensor);
  return v;
}

namespace {

// Each fixed point's spread through `chains` (the tools' chains), and over every contact.
std::vector<double> spreads(const std::vector<ChainModel>& chains, const TreeContacts& contacts, double& all) {
  std::vector<Eigen::Vector3d> at;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    at.push_back(numeric::fk(chains[contacts.tool[k]], contacts.q[k]).translation());
  std::vector<double> out;
  double total = 0;
  for (std::size_t p = 0; p < contacts.names.size(); ++p) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double n = 0, sum = 0;
    for (std::size_t k = 0; k < at.size(); ++k) {
      if (contacts.point[k] == static_cast<int>(p)) mean += at[k], n += 1;
    }
    mean /= n;
    for (std::size_t k = 0; k < at.size(); ++k) {
      if (contacts.point[k] == static_cast<int>(p)) sum += (at[k] - mean).squaredNorm();
    }
    out.push_back(std::sqrt(sum / n));
    total += sum;
  }
  all = std::sqrt(total / static_cast<double>(std::max<std::size_t>(at.size(), 1)));
  return out;
}

}  // namespace

TreeContactsValidation validate_tree_contacts(const TreeModel& calibrated, const TreeContacts& contacts) {
  std::vector<ChainModel> nominal, calibrated_chains;
  for (std::size_t t = 0; t < contacts.tools.size(); ++t) {
    nominal.push_back(contacts.chains[t].chain);
    calibrated_chains.push_back(tree_chain(calibrated, contacts.chains[t].chain.urdf_base, contacts.tools[t]).chain);
  }
  TreeContactsValidation v;
  v.nominal = spreads(nominal, contacts, v.nominal_all);
  v.calibrated = spreads(calibrated_chains, contacts, v.calibrated_all);
  return v;
}

}  // namespace kinegen
