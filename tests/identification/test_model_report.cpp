// What `kinegen model` says (identification/model_report.hpp) and a calibration's joint offsets
// (identification/joint_offsets.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "kinegen/identification/joint_offsets.hpp"
#include "kinegen/identification/model_report.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using namespace kinegen;

TEST(ModelReport, JsonAndTextSayTheAnalysis) {
  const auto robot = load_robot("ur5");
  const ModelReport r = analyze_model(robot->model(), ModelMeasurement::Pose);
  const IdentifiabilityReport direct = analyze_identifiability(robot->model(), Measurement::Pose);
  EXPECT_EQ(r.report.kept, direct.kept);
  const auto j = nlohmann::json::parse(model_report_json(robot->model(), r));
  EXPECT_EQ(j["measurement"], "pose");
  EXPECT_EQ(j["identifiable"], direct.kept.size());
  EXPECT_EQ(j["parameters"].size(), direct.parameters.size());
  EXPECT_FALSE(j.contains("loop"));
  const std::string text = model_report_text(robot->model(), r);
  EXPECT_NE(text.find(std::to_string(direct.kept.size()) + " of 42 parameters are identifiable"), std::string::npos) << text;
  for (const auto& [m, word] : kModelMeasurementWords) EXPECT_EQ(model_measurement_from_string(word), m);
}

TEST(ModelReport, CamerasSayWhatIsLostWithoutTouches) {
  const auto robot = load_robot("ur5");
  const ModelReport r = analyze_model(robot->model(), ModelMeasurement::Cameras);
  const auto j = nlohmann::json::parse(model_report_json(robot->model(), r));
  EXPECT_EQ(j["lost_without_touches"].size(), r.lost.size());
  EXPECT_FALSE(r.lost.empty());  // the touches tie the tool to the cameras
}

TEST(JointOffsets, EachJointsOffsetFromItsOneParameter) {
  const ChainModel model = load_robot("ur5")->model();
  const auto offsets = joint_offset_parameters(model);
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(42);
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    ASSERT_TRUE(offsets[i]);
    eps[offsets[i]->index] = offsets[i]->sign * 0.001 * (i + 1);
  }
  std::vector<std::string> warnings;
  const std::string yaml = joint_offsets_yaml(model, model, eps, false, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_NE(yaml.find("joint_offsets: [0.001, 0.002, 0.003, 0.004, 0.005, 0.006]"), std::string::npos) << yaml;
  // A parameter neither an offset nor the registration's: the list is written, with a warning that it is not all.
  std::vector<int> known = registration_parameters(model, Measurement::Pose);
  for (const auto& o : offsets) known.push_back(o->index);
  int other = 0;
  while (std::find(known.begin(), known.end(), other) != known.end()) ++other;
  eps[other] = 1e-4;
  EXPECT_NE(joint_offsets_yaml(model, model, eps, true, &warnings).find("joint_offsets: [0.05729"), std::string::npos);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(error_parameter_name(other)), std::string::npos) << warnings[0];
}

}  // namespace
