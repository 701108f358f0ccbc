// A tree calibrated from files (docs/trees.md, `kinegen calibrate ROBOT.urdf
// --tree-points FILE --format FMT` and `--tree-contacts FILE`): the rows of
// io's readers as the chains' rows of calibrate_chains (tree.hpp), the points
// identified on their links, and validations on held-out rows of a calibrated
// tree's URDF (calibrated_file.hpp: calibrated_tree_urdf_text).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/calibration/tree.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/io/tracker_file.hpp"

namespace kinegen {

// One ChainRows per point of the format (chain p: the point's chain), instrument rows.
std::vector<ChainRows> tree_point_rows(const std::vector<Measurements>& points);
// One ChainRows per tool and fixed point that has contacts (chain: the tool's, point: the fixed point's index).
std::vector<ChainRows> tree_contact_rows(const TreeContacts& contacts);

// A chain's point on its last link from its errors: E_n's translation in link
// B's frame (the chain's tool is link B), where a marker's position is given.
Eigen::Vector3d point_on_link(const ChainModel& chain, const Eigen::VectorXd& errors);
// Each point of the format as the calibration identified it on its link.
std::vector<LinkPoint> identified_points(const TreePointsFormat& format, const TreeCalibration& c);

// Each point's position RMS (metres) through `chains` (one per point) with the
// points on their links; the instrument's frame fitted to the rows themselves
// (sensor: register_points) or the base link's (world). `rms_all` over every row.
struct TreePointFit {
  std::vector<double> rms;
  std::vector<std::size_t> rows;
  double rms_all = 0;
};
// `frame`: the instrument's frame given (world_from_sensor), nothing fitted.
TreePointFit tree_point_fit(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows,
                            const std::vector<Eigen::Vector3d>& points, bool sensor, const Eigen::Isometry3d* frame = nullptr);
// The registration alone: the points on their links (and in a sensor frame the
// frame) fitted to the rows with the chains as they are (alternating closed
// forms until they settle), then tree_point_fit. The best a nominal tree does there.
TreePointFit tree_point_registration(const std::vector<ChainModel>& chains, const std::vector<Measurements>& rows, bool sensor);
// The registration baseline of a tree calibrated from points, as the
// calibrated URDF stores it (calibrated_tree_urdf_text's `registration`): each
// point of the format on its link, fitted so with the nominal chains on the
// calibration's own rows.
std::vector<LinkPoint> tree_points_registration(const TreePointsFormat& format, const std::vector<Measurements>& rows, bool sensor);

// validate --tree-points: the nominal tree with its registration fitted on
// the rows, and the calibrated tree with the points it stores (link_points)
// and, in a sensor frame, the frame fitted on the rows; and, when the
// calibrated file stores the instrument's frame (stored_sensor_frame), the
// calibrated tree in that frame, nothing fitted on the rows (the instrument
// has not moved since the calibration); and, when it stores the registration
// baseline's points (registration_link_points), the nominal tree with those
// points (in a sensor frame, the frame fitted on the rows as the calibrated
// tree's is): the training registration, never one fitted on these rows.
// Throws std::invalid_argument naming a point of the format the calibrated file does not store.
struct TreePointsValidation {
  TreePointFit nominal, calibrated;
  std::optional<TreePointFit> stored_frame;
  bool sensor = false;  // the rows are in the instrument's own frame
  std::optional<TreePointFit> registration;
};
TreePointsValidation validate_tree_points(const TreeModel& calibrated, const TreePointsFormat& format,
                                          const std::vector<Measurements>& rows, bool sensor);

// validate --tree-contacts: each fixed point's spread (the RMS distance of the
// tools' points from their mean) through the nominal and the calibrated tree.
struct TreeContactsValidation {
  std::vector<double> nominal, calibrated;  // per point
  double nominal_all = 0, calibrated_all = 0;
};
TreeContactsValidation validate_tree_contacts(const TreeModel& calibrated, const TreeContacts& contacts);

}  // namespace kinegen
