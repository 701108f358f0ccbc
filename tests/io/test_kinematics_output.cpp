// fk and jacobian answers (io/kinematics_output.hpp) and the export formats (io/export_formats.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "kinegen/io/export_formats.hpp"
#include "kinegen/io/kinematics_output.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

TEST(KinematicsOutput, FkAndJacobianJsonHoldTheRobotsValues) {
  const auto robot = load_robot("ur5");
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.1, -0.7, 0.9, 0.2, -0.3, 0.4).finished();
  const auto fk = nlohmann::json::parse(fk_json(*robot, q));
  const Eigen::Isometry3d pose = robot->fk(q);
  for (int r = 0; r < 3; ++r) {
    EXPECT_DOUBLE_EQ(fk["translation"][r].get<double>(), pose.translation()[r]);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(fk["rotation"][r][c].get<double>(), pose.linear()(r, c));
  }
  EXPECT_EQ(fk["units"]["length"], "m");
  const auto jac = nlohmann::json::parse(jacobian_json(*robot, q));
  const Eigen::MatrixXd J = robot->jacobian(q);
  ASSERT_EQ(jac["jacobian"].size(), 6u);
  EXPECT_DOUBLE_EQ(jac["jacobian"][2][4].get<double>(), J(2, 4));
  EXPECT_NE(fk_text(*robot, q).find("ur5 tool pose"), std::string::npos);
  EXPECT_NE(jacobian_text(*robot, q).find("rows 1-3 linear [m per joint unit]"), std::string::npos);
}

TEST(KinematicsOutput, MatrixTextPrintsRoundingNoiseAsZero) {
  Eigen::MatrixXd m(1, 2);
  m << -1e-12, 1.5;
  EXPECT_EQ(matrix_text(m), "       0.00000000     1.50000000\n");
}

TEST(ExportFormats, WordsBothWaysAndAUrdfThatReadsBackAsTheArm) {
  for (const auto& [format, word] : kExportFormatWords) {
    EXPECT_EQ(export_format_from_string(word), format);
    EXPECT_EQ(std::string(to_string(format)), word);
  }
  EXPECT_FALSE(export_format_from_string("sdf"));
  const auto robot = load_robot("ur5");
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(6 * 7);
  eps[8] = 1e-3;  // a translation error of E_1
  ChainModel calibrated = robot->model();
  apply_errors(calibrated, eps);
  const ChainModel back = parse_urdf_text(export_text(robot->model(), eps, ExportFormat::Urdf), "ur5.urdf");
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  const auto numeric = numeric_robot(back), expected = numeric_robot(calibrated);
  EXPECT_LT((numeric->fk(q).translation() - expected->fk(q).translation()).norm(), 1e-9);
  EXPECT_THROW(export_text(load_robot("panda")->model(), Eigen::VectorXd::Zero(48), ExportFormat::Opw), std::invalid_argument);
}

}  // namespace
