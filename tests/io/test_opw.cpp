// OPW parameters (issue 26 item 3): derived from URDFs of the two arms whose
// parameter sets opw_kinematics publishes, checked against those values, and
// OPW's forward kinematics (written here from the paper's formulas, not the
// library's) with the exported values against the chain's; arms of other
// forms refused with the condition that fails.
#include <gtest/gtest.h>

#include <random>

#include "kinegen/io/opw_parameters.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/registry/registry.hpp"

namespace {

using kinegen::OpwParameters;

const std::string kFiles = KINEGEN_SOURCE_DIR "/tests/io/files/";

// OPW's forward kinematics as Brandstoetter et al. give it: the wrist centre
// from psi3 = atan2(a2, c3) and kappa = sqrt(a2^2 + c3^2), then R_0c R_ce.
Eigen::Isometry3d paper_forward(const OpwParameters& p, const Eigen::VectorXd& joints) {
  double q[6];
  for (int i = 0; i < 6; ++i) q[i] = joints[i] * p.sign_corrections[i] - p.offsets[i];
  const double psi3 = std::atan2(p.a2, p.c3), kappa = std::hypot(p.a2, p.c3);
  const double cx1 = p.c2 * std::sin(q[1]) + kappa * std::sin(q[1] + q[2] + psi3) + p.a1;
  const double cz1 = p.c2 * std::cos(q[1]) + kappa * std::cos(q[1] + q[2] + psi3);
  const Eigen::Vector3d c(cx1 * std::cos(q[0]) - p.b * std::sin(q[0]), cx1 * std::sin(q[0]) + p.b * std::cos(q[0]), cz1 + p.c1);
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  Eigen::Matrix3d r0c;
  r0c << c1 * c23, -s1, c1 * s23, s1 * c23, c1, s1 * s23, -s23, 0, c23;
  const double s4 = std::sin(q[3]), c4 = std::cos(q[3]), s5 = std::sin(q[4]), c5 = std::cos(q[4]);
  const double s6 = std::sin(q[5]), c6 = std::cos(q[5]);
  Eigen::Matrix3d rce;
  rce << c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5, s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5,
      -s5 * c6, s5 * s6, c5;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = r0c * rce;
  T.translation() = c + p.c4 * T.linear().col(2);
  return T;
}

void expect_same_forward(const kinegen::ChainModel& model, const OpwParameters& p) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const Eigen::Isometry3d chain = kinegen::numeric::fk(model, q), opw = paper_forward(p, q);
    ASSERT_LT((chain.translation() - opw.translation()).norm(), 1e-9 * model.reach()) << model.name << " " << q.transpose();
    ASSERT_LT(Eigen::AngleAxisd(chain.linear().transpose() * opw.linear()).angle(), 1e-9) << model.name;
    ASSERT_LT((kinegen::opw_forward(p, q).matrix() - opw.matrix()).norm(), 1e-12 * model.reach()) << model.name;
  }
}

struct Published {
  std::string file;
  OpwParameters p;
};

TEST(Opw, PublishedParameterSetsAreDerivedFromTheArmsUrdf) {
  OpwParameters abb;  // opw_kinematics makeIrb2400_10
  abb.a1 = 0.100, abb.a2 = -0.135, abb.b = 0, abb.c1 = 0.615, abb.c2 = 0.705, abb.c3 = 0.755, abb.c4 = 0.085;
  abb.offsets[2] = -M_PI / 2;
  OpwParameters kuka;  // opw_kinematics makeKukaKR6_R700_sixx
  kuka.a1 = 0.025, kuka.a2 = -0.035, kuka.b = 0, kuka.c1 = 0.400, kuka.c2 = 0.315, kuka.c3 = 0.365, kuka.c4 = 0.080;
  kuka.offsets[1] = -M_PI / 2;
  kuka.sign_corrections = {-1, 1, 1, -1, 1, -1};
  for (const Published& published : {Published{"abb_irb2400.urdf", abb}, Published{"kuka_kr6r700sixx.urdf", kuka}}) {
    const kinegen::ChainModel model = kinegen::load_urdf_file(kFiles + published.file);
    std::string why;
    const auto p = kinegen::opw_parameters(model, &why);
    ASSERT_TRUE(p) << published.file << ": " << why;
    const OpwParameters& e = published.p;
    for (const auto& [got, want] :
         {std::pair{p->a1, e.a1}, {p->a2, e.a2}, {p->b, e.b}, {p->c1, e.c1}, {p->c2, e.c2}, {p->c3, e.c3}, {p->c4, e.c4}}) {
      EXPECT_NEAR(got, want, 1e-12) << published.file;
    }
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(p->offsets[i], e.offsets[i], 1e-12) << published.file << " offset " << i;
      EXPECT_EQ(p->sign_corrections[i], e.sign_corrections[i]) << published.file << " sign " << i;
    }
    expect_same_forward(model, *p);
    // The file MoveIt's OPW plugin reads: metres, the plugin's keys.
    const std::string yaml = kinegen::opw_yaml(*p, model);
    EXPECT_NE(yaml.find("kinematics_solver_geometric_parameters:\n  a1: "), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("kinematics_solver_joint_sign_corrections: ["), std::string::npos) << yaml;
  }
}

TEST(Opw, DhArmsOfOpwFormExportAndOthersAreRefusedByName) {
  for (const char* name : {"ta40", "puma560"}) {
    const auto robot = kinegen::load_robot(name);
    std::string why;
    const auto p = kinegen::opw_parameters(robot->model(), &why);
    ASSERT_TRUE(p) << name << ": " << why;
    expect_same_forward(robot->model(), *p);
  }
  // TA-40 in mm: the file is in metres.
  const auto ta40 = kinegen::load_robot("ta40");
  EXPECT_NE(kinegen::opw_yaml(*kinegen::opw_parameters(ta40->model(), nullptr), ta40->model()).find("  c2: 0.753\n"),
            std::string::npos);
  const std::vector<std::pair<std::string, std::string>> refused = {{"ur5", "joints 4, 5 and 6 do not meet in one point"},
                                                                    {"panda", "OPW is for 6-joint arms; panda has 7"},
                                                                    {"stanford", "joint 3 is prismatic"}};
  for (const auto& [name, reason] : refused) {
    std::string why;
    EXPECT_FALSE(kinegen::opw_parameters(kinegen::load_robot(name)->model(), &why)) << name;
    EXPECT_NE(why.find(reason), std::string::npos) << name << ": " << why;
  }
  // A calibrated arm is not of OPW's form: its joint 2 and 3 axes are no longer parallel.
  kinegen::ChainModel tilted = ta40->model();
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(6 * 7);
  eps[6 * 2 + 3] = 1e-4;  // a rotation about x after link 2: joint 3 tilted against joint 2
  kinegen::apply_errors(tilted, eps);
  std::string why;
  EXPECT_FALSE(kinegen::opw_parameters(tilted, &why));
  EXPECT_FALSE(why.empty());
  // A base transform OPW cannot hold.
  kinegen::ChainModel moved = ta40->model();
  moved.base.translation() += Eigen::Vector3d(10, 0, 0);
  EXPECT_FALSE(kinegen::opw_parameters(moved, &why));
  EXPECT_NE(why.find("joint 1's axis is not the base frame's z axis"), std::string::npos) << why;
}

}  // namespace
