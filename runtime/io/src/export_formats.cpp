#include "kinegen/io/export_formats.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "kinegen/io/dh_extraction.hpp"
#include "kinegen/io/opw_parameters.hpp"
#include "kinegen/io/urdf_file.hpp"

namespace kinegen {

const char* to_string(ExportFormat format) { return word_of(kExportFormatWords, format); }
std::optional<ExportFormat> export_format_from_string(const std::string& word) { return value_of(kExportFormatWords, word); }

bool export_in_degrees(ExportFormat format) { return format == ExportFormat::Dh || format == ExportFormat::Mdh; }

std::string export_text(ChainModel model, const Eigen::VectorXd& errors, ExportFormat format, const UrKinematicsOptions& ur,
                        std::vector<std::string>* notes) {
  std::string why;
  if (format == ExportFormat::Ur) {
    const auto text = ur_kinematics_text(model, errors, ur, &why, notes);
    if (!text) throw std::invalid_argument(fmt::format("{} cannot be written as a UR calibration file: {}", model.name, why));
    return *text;
  }
  if (errors.size() > 0 && errors.any()) apply_errors(model, errors);
  if (format == ExportFormat::Urdf) return urdf_text(model);
  if (format == ExportFormat::Opw) {
    const auto p = opw_parameters(model, &why);
    if (!p) throw std::invalid_argument(fmt::format("{} has no OPW parameters: {}", model.name, why));
    return opw_yaml(*p, model);
  }
  const auto text = dh_robot_text(model, &why, format == ExportFormat::Mdh ? DhConvention::Modified : DhConvention::Standard);
  if (!text) throw std::invalid_argument(fmt::format("{}: not DH-representable: {}", model.name, why));
  return *text;
}

}  // namespace kinegen
