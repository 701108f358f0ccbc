// Every file kinegen writes reads back, whatever the names in it (issue 38):
// joint, link and robot names with XML's and YAML's special characters, "--"
// in a description or path (XML comments), joints named like the fixed joints
// kinegen adds, and two joints of one name (refused where they are read).
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <random>

#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/dh_extraction.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace {

using kinegen::ChainModel;

// Joint names XML and YAML cannot hold as they are, and the names of the fixed joints urdf_text adds.
const std::vector<std::string> kHostile = {"tool_mount", "a\"b<c>&d--e", "base_mount", "it's: {x} # [y], 'z'", "-->", "x\\y-"};

ChainModel hostile_arm() {
  std::string yaml =
      "name: hostile\ndescription: \"an arm -- with <tags> & \\\"quotes\\\" ending in a dash -\"\n"
      "units: {length: mm, angle: deg}\nconvention: standard_dh\njoints:\n";
  for (std::size_t i = 0; i < kHostile.size(); ++i) {
    std::string quoted;
    for (char c : kHostile[i]) quoted += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    yaml += "  - {name: \"" + quoted + "\", type: " + (i == 3 ? "prismatic" : "revolute") +
            ", a: " + std::to_string(100 + 10 * i) + ", d: 20, alpha: " + (i % 2 ? "90" : "0") + ", theta: 10, limits: [0, 90]}\n";
  }
  return kinegen::parse_robot_text(yaml, "x--y/hostile--.yaml");
}

double worst_fk_difference(const ChainModel& a, const ChainModel& b, double b_to_a_length = 1) {
  std::mt19937_64 rng(38);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(a, rng);
    Eigen::VectorXd qb = q;
    for (int i = 0; i < a.dof(); ++i) {
      if (a.joints[i].type == kinegen::JointType::Prismatic) qb[i] /= b_to_a_length;
    }
    Eigen::Matrix4d tb = kinegen::numeric::fk(b, qb).matrix();
    tb.topRightCorner<3, 1>() *= b_to_a_length;
    worst = std::max(worst, (kinegen::numeric::fk(a, q).matrix() - tb).cwiseAbs().maxCoeff() / std::max(1.0, a.reach()));
  }
  return worst;
}

std::vector<std::string> joint_names(const ChainModel& m) {
  std::vector<std::string> names;
  for (const auto& j : m.joints) names.push_back(j.name);
  return names;
}

TEST(HostileNames, AUrdfOfAnyNamesReadsBackWithThem) {
  const ChainModel arm = hostile_arm();
  ASSERT_EQ(joint_names(arm), kHostile);
  const std::string text = kinegen::urdf_text(arm);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << text;
  // One comment, with no "--" inside it and no "-" at its end.
  const std::size_t open = text.find("<!--"), close = text.find("-->", open + 4);
  ASSERT_NE(close, std::string::npos);
  EXPECT_EQ(text.substr(open + 4, close - open - 4).find("--"), std::string::npos) << text;
  EXPECT_NE(text[close - 1], '-');
  const ChainModel back = kinegen::parse_urdf_text(text, "back.urdf");
  EXPECT_EQ(joint_names(back), kHostile);
  EXPECT_LT(worst_fk_difference(arm, back, 1000), 1e-12);  // the URDF is in metres, the arm in mm
  // Every joint name in the document once: the fixed joints are named apart from the chain's.
  std::set<std::string> names;
  for (auto* j = doc.FirstChildElement("robot")->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    EXPECT_TRUE(names.insert(j->Attribute("name")).second) << "joint '" << j->Attribute("name") << "' twice";
  }
  EXPECT_EQ(names.size(), kHostile.size() + 2);
}

TEST(HostileNames, ARobotNameOfAnyTextIsEscaped) {
  ChainModel arm = hostile_arm();
  arm.name = "My <Arm> & \"co\"";
  const std::string text = kinegen::urdf_text(arm);
  EXPECT_NE(text.find("<robot name=\"My &lt;Arm&gt; &amp; &quot;co&quot;\">"), std::string::npos) << text;
}

TEST(HostileNames, ADhTableOfAnyNamesReadsBackWithThem) {
  const ChainModel arm = hostile_arm();
  for (const auto convention : {kinegen::DhConvention::Standard, kinegen::DhConvention::Modified}) {
    std::string why;
    const auto text = kinegen::dh_robot_text(arm, &why, convention);
    ASSERT_TRUE(text) << why;
    const ChainModel back = kinegen::parse_robot_text(*text, "back.yaml");
    EXPECT_EQ(joint_names(back), kHostile);
    EXPECT_EQ(back.description, arm.description + (convention == kinegen::DhConvention::Standard ? " as a standard DH table"
                                                                                                 : " as a modified DH table"));
    EXPECT_LT(worst_fk_difference(arm, back), 1e-12);
  }
}

TEST(HostileNames, ACalibratedUrdfOfEscapedNamesReadsBack) {
  // Names that need entities, a tip whose "_calibrated" link already exists, and a "--" in the path.
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="a&amp;b">
  <kinegen base="ba&lt;se" tip="t&quot;ip"/>
  <link name="ba&lt;se"/><link name="l&amp;1"/><link name="t&quot;ip"/><link name="t&quot;ip_calibrated"/>
  <joint name="j&amp;1" type="revolute"><parent link="ba&lt;se"/><child link="l&amp;1"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j&apos;2" type="revolute"><parent link="l&amp;1"/><child link="t&quot;ip"/><origin xyz="0.2 0 0.1" rpy="0 1 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="other" type="fixed"><parent link="ba&lt;se"/><child link="t&quot;ip_calibrated"/></joint>
</robot>
)";
  const ChainModel arm = kinegen::parse_urdf_text(urdf, "dir--x/arm-.urdf");
  ASSERT_EQ(arm.urdf_tip, "t\"ip");
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1e-3);
  Eigen::VectorXd eps(kinegen::error_parameter_count(arm.dof()));
  for (int i = 0; i < eps.size(); ++i) eps[i] = n(rng);
  const std::string text = kinegen::calibrated_robot_text(arm, eps, {}, "from a file -- named dir--x/arm-.urdf -");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << text;
  const ChainModel back = kinegen::parse_urdf_text(text, "back.urdf");
  ChainModel expected = arm;
  kinegen::apply_errors(expected, eps);
  EXPECT_LT(worst_fk_difference(expected, back), 1e-9) << text;
}

TEST(HostileNames, TwoJointsOfOneNameAreRefusedWhereTheyAreRead) {
  const std::string yaml =
      "name: twice\nunits: {length: mm, angle: deg}\nconvention: standard_dh\njoints:\n"
      "  - {name: elbow, type: revolute, a: 100, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}\n"
      "  - {type: revolute, a: 100, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}\n"
      "  - {name: elbow, type: revolute, a: 100, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}\n";
  try {
    kinegen::parse_robot_text(yaml, "twice.yaml");
    FAIL() << "accepted";
  } catch (const kinegen::RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("joints[2].name: 'elbow' is already the name of joint 1"), std::string::npos) << e.what();
  }
  ChainModel in_code = hostile_arm();
  in_code.joints[1].name = in_code.joints[0].name;  // a model built in code: urdf_text refuses it
  EXPECT_THROW(kinegen::urdf_text(in_code), std::invalid_argument);
}

}  // namespace
