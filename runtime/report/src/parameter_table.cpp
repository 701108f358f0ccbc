#include "kinegen/report/parameter_table.hpp"

#include "report_parts.hpp"

namespace kinegen::report {

std::string parameter_tables_html(const Robot& robot, const CalibrationResult& result, const Eigen::VectorXd* truth) {
  parts::json p = parts::parameters_json(robot, result, Eigen::MatrixXd());
  const std::vector<int>& kept = result.identifiability.kept;
  for (std::size_t i = 0; truth && i < kept.size(); ++i) p["identified"][i]["true"] = (*truth)[kept[i]];
  return parts::html_parameters(p["identified"], p["eliminated"], p["choice"].get<std::string>());
}

}  // namespace kinegen::report
