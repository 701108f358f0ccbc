// Calibration through a loop of a tree (docs/trees.md): a camera on link A
// (a robot's head) reports the pose of a target on link B (a board in its
// hand) at many postures. The loop is a chain (core/tree_model.hpp:
// tree_chain), so this is a chain calibration of pose measurements: E_0 is
// A's mount (the camera on its link), E_n B's mount (the target on its link),
// the frames between them the placements of the joints on the way, each
// identified once; what the loop cannot see (the joints above the common
// ancestor, what a joint's own motion absorbs) is what the identifiability
// analysis of its chain eliminates.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"

namespace kinegen {

// One model's target-pose errors on a set of rows.
struct LoopFit {
  double position_rms = 0;  // the chain's length unit (metres for a URDF)
  double rotation_rms = 0;  // rad
  std::size_t count = 0;
};

struct LoopCalibration {
  // The loop's chain: errors (E_0: A's mount, E_n: B's mount), identifiability,
  // covariance, joint terms, prior; rms_before/after are position RMS.
  CalibrationResult chain;
  // The mounts alone (E_0 and E_n, every other error 0) fitted on the same
  // rows: the registration a calibration is compared with.
  Eigen::VectorXd registration;
  LoopFit nominal, registered, calibrated;  // on the calibration's own rows
  // The joint-offsets level's zero offsets that are no single error parameter
  // (the joints on the way up: their axes are no coordinate axes through an
  // error frame's origin): identified as constant joint terms (the joint at
  // q + value), then folded exactly into chain.errors (the frame after the
  // joint, or the one before it when only that holds no identified
  // parameter: loop_origins puts either into the URDF), so the loop's
  // fit, its calibrated URDF and every reader of the errors see the joint at
  // q + value. Joint index (0-based), value (rad or m), standard deviation.
  struct Offset {
    int joint = -1;
    double value = 0, stddev = 0;
  };
  std::vector<Offset> offsets;
};

// Identifies the loop's errors from target poses (Measurement::Pose: the
// target's pose in A's frame, at the loop chain's joint values). Options:
// Levenberg-Marquardt without a robust loss, any prior, estimated pose
// weights, and the joints' harmonics (JointTermSet::Harmonics: per joint of
// the loop's way, in its order, identified with the geometric errors as a
// chain's are; no compliance, whose gravity basis a loop's chain does not
// have). Throws std::invalid_argument for options
// that do not validate (CalibrationKind::Loop), position measurements, and
// poses that do not excite the identifiable parameters (named).
LoopCalibration calibrate_loop(const Robot& loop, const Measurements& poses, const CalibrationOptions& options);

// The mounts alone fitted on `poses` (E_0 and E_n from zero; least squares).
Eigen::VectorXd register_loop(const Robot& loop, const Measurements& poses);

// Each row's target-pose error with errors eps (and joint terms): the
// position's distance (chain length unit) and the rotation's angle (rad).
struct LoopResiduals {
  std::vector<double> position, rotation;
};
LoopResiduals loop_residuals(const Robot& loop, const Eigen::VectorXd& eps, const Measurements& poses,
                             const JointTerms& terms = {});

// The target-pose errors of the loop with errors eps (and joint terms) on rows: their RMS.
LoopFit loop_fit(const Robot& loop, const Eigen::VectorXd& eps, const Measurements& poses, const JointTerms& terms = {});

// A calibration judged on held-out target poses (`kinegen validate --loop`,
// Python's validate_loop): the nominal loop, the nominal loop with the
// registration the calibrated file stores (nothing when it stores none), and
// the calibrated loop, all without fitting anything on the rows.
struct LoopValidation {
  LoopFit nominal;
  std::optional<LoopFit> registration;
  LoopFit calibrated;
};
// `calibrated`: the same loop read from a calibrated URDF (io's load_urdf_loop).
// Throws std::invalid_argument when it is not a calibration of `nominal`'s loop.
LoopValidation validate_loop(const ChainModel& nominal, const ChainModel& calibrated, const Measurements& poses);

}  // namespace kinegen
