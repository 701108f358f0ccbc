// Which error parameters a camera on the tool identifies from views of a
// fixed target (a board) whose pose is unknown, the camera's mount on the tool
// unknown too: the target absorbs the base error E_0 (rule "camera-target"),
// the mount the last frame's error E_n ("camera-mount"), with whatever a
// motion of either imitates. Touches of target points by the tool point bring
// back what the tool point shows of E_n.
#pragma once

#include <Eigen/Core>

#include "kinegen/identification/identifiability.hpp"
#include "kinegen/identification/parameter_levels.hpp"

namespace kinegen {

// The scaled rows of the camera's pose at q (6: scaled_identification_matrix's
// scaling) and of the tool point (3): every error column, then the target's 6
// (a rigid motion in front of the arm) and the mount's 6 (behind the last
// frame; the camera rows only).
Eigen::MatrixXd camera_identification_rows(const ChainModel& model, const Eigen::VectorXd& q);

// The pose analysis with those eliminations (`touches`: with touches), on the
// parameters `choice` leaves free (apply_choice, before the eliminations).
IdentifiabilityReport analyze_camera_identifiability(const ChainModel& model, bool touches, const ParameterChoice& choice = {});

}  // namespace kinegen
