// The arm out to other tools' formats (`kinegen export --format`): a UR
// calibration file (ROS drivers), OPW parameters (opw_kinematics, MoveIt), a
// standard or modified DH robot file, or a URDF.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/chain_model.hpp"
#include "kinegen/io/ur_kinematics.hpp"

namespace kinegen {

enum class ExportFormat { Ur, Opw, Dh, Mdh, Urdf };
inline constexpr EnumWords<ExportFormat, 5> kExportFormatWords = {{{ExportFormat::Ur, "ur"},
                                                                   {ExportFormat::Opw, "opw"},
                                                                   {ExportFormat::Dh, "dh"},
                                                                   {ExportFormat::Mdh, "mdh"},
                                                                   {ExportFormat::Urdf, "urdf"}}};
const char* to_string(ExportFormat format);
std::optional<ExportFormat> export_format_from_string(const std::string& word);

// Whether the format holds joint values in degrees (a DH robot file's revolute joints) for its joint_offsets list.
bool export_in_degrees(ExportFormat format);

// `model` with the identified errors `errors` (zero for the nominal arm) in `format`; `ur` is for
// ExportFormat::Ur only (its E_6 is not folded in: the file says so in `notes`). Throws
// std::invalid_argument naming the robot when the arm has no such form (no OPW parameters, not DH-representable,
// no UR calibration file).
std::string export_text(ChainModel model, const Eigen::VectorXd& errors, ExportFormat format, const UrKinematicsOptions& ur = {},
                        std::vector<std::string>* notes = nullptr);

}  // namespace kinegen
