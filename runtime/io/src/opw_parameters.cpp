#include "kinegen/io/opw_parameters.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

struct Axis {
  Eigen::Vector3d direction, point;
};

// The joint axes and the tool pose of the chain at q, in the base frame.
struct Pose {
  std::array<Axis, 6> axes;
  Eigen::Isometry3d tool;
};

Pose pose_at(const ChainModel& model, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> f = numeric::frames(model, q);
  Pose p;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Isometry3d joint = f[i] * model.joints[i].before;
    p.axes[i] = {joint.linear() * model.joints[i].axis.normalized(), joint.translation()};
  }
  p.tool = f.back() * model.tool;
  return p;
}

// The angle about +y (Ry) that turns the x-z part of v onto +z.
double onto_z_about_y(const Eigen::Vector3d& v) { return std::atan2(-v.x(), v.z()); }

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

int sign_of(double v) { return v < 0 ? -1 : 1; }

// The point of line a nearest line b, and the lines' distance.
std::pair<Eigen::Vector3d, double> nearest(const Axis& a, const Axis& b) {
  const Eigen::Vector3d w = a.point - b.point;
  const double d = a.direction.dot(b.direction), e = a.direction.dot(w), f = b.direction.dot(w);
  const double denominator = 1 - d * d;
  const double s = denominator < 1e-18 ? 0 : (d * f - e) / denominator;
  const Eigen::Vector3d on_a = a.point + s * a.direction;
  const Eigen::Vector3d off = (on_a - b.point) - b.direction * b.direction.dot(on_a - b.point);
  return {on_a, off.norm()};
}

// The derivation's state: the configuration that is OPW's zero, joint by joint.
class Derivation {
 public:
  explicit Derivation(const ChainModel& model) : model_(model), q_(Eigen::VectorXd::Zero(6)), length_(1e-9 * model.reach()) {}

  std::optional<OpwParameters> run(std::string* why);

 private:
  bool fail(std::string* why, const std::string& text) const {
    if (why) *why = text;
    return false;
  }
  bool base(std::string* why);
  bool arm(std::string* why);
  bool wrist(std::string* why);
  bool agrees(std::string* why) const;
  Pose now() const { return pose_at(model_, q_); }

  const ChainModel& model_;
  Eigen::VectorXd q_;
  double length_;
  static constexpr double kAngle = 1e-9;
  OpwParameters p_;
};

// Joint 1 the base z axis; joint 1 turned so that joint 2's axis is along y,
// joint 2 at x >= 0; joint 2 turned so that joint 3 is straight above it.
bool Derivation::base(std::string* why) {
  Pose a = now();
  const Axis& j1 = a.axes[0];
  p_.sign_corrections[0] = sign_of(j1.direction.z());
  if ((j1.direction - p_.sign_corrections[0] * Eigen::Vector3d::UnitZ()).norm() > kAngle || j1.point.head<2>().norm() > length_) {
    return fail(why, "joint 1's axis is not the base frame's z axis (OPW has no base transform)");
  }
  if (std::abs(a.axes[1].direction.z()) > kAngle) return fail(why, "joints 1 and 2 are not perpendicular");
  if (a.axes[1].direction.cross(a.axes[2].direction).norm() > kAngle) return fail(why, "joints 2 and 3 are not parallel");
  const Eigen::Vector3d d2 = a.axes[1].direction;
  double turn = M_PI / 2 - std::atan2(d2.y(), d2.x());  // about +z: joint 2's axis onto +y
  const Eigen::Vector3d p2 = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * a.axes[1].point;
  if (p2.x() < -length_) turn += M_PI;  // joint 2 in front of joint 1: a1 >= 0
  p_.sign_corrections[1] = p2.x() < -length_ ? -1 : 1;
  q_[0] = p_.sign_corrections[0] * turn;
  a = now();
  p_.sign_corrections[2] = sign_of(a.axes[2].direction.y());
  const Eigen::Vector3d v = a.axes[2].point - a.axes[1].point;
  p_.c2 = Eigen::Vector2d(v.x(), v.z()).norm();
  if (p_.c2 <= length_) return fail(why, "joints 2 and 3 lie on one line (no upper arm)");
  q_[1] = p_.sign_corrections[1] * onto_z_about_y(v);
  return true;
}

// The wrist centre C where joints 4, 5 and 6 meet; joint 3 turned so that
// joint 4's axis is along z with C above joint 3.
bool Derivation::arm(std::string* why) {
  Pose a = now();
  p_.a1 = a.axes[1].point.x();
  p_.c1 = a.axes[1].point.z();
  const auto [centre, apart45] = nearest(a.axes[3], a.axes[4]);
  if (apart45 > length_ || nearest(a.axes[5], a.axes[4]).second > length_ ||
      (a.axes[5].point - centre).cross(a.axes[5].direction).norm() > length_) {
    return fail(why, "joints 4, 5 and 6 do not meet in one point (no spherical wrist)");
  }
  if (std::abs(a.axes[3].direction.dot(a.axes[2].direction)) > kAngle) return fail(why, "joints 3 and 4 are not perpendicular");
  if (std::abs(a.axes[3].direction.dot(a.axes[4].direction)) > kAngle ||
      std::abs(a.axes[4].direction.dot(a.axes[5].direction)) > kAngle) {
    return fail(why, "the wrist is not orthogonal (joint 5 must be perpendicular to joints 4 and 6)");
  }
  const Eigen::Vector3d w = centre - a.axes[2].point;
  const double along = w.dot(a.axes[3].direction);
  const Eigen::Vector3d up = (std::abs(along) > length_ ? sign_of(along) : 1) * a.axes[3].direction;
  q_[2] = p_.sign_corrections[2] * onto_z_about_y(up);
  a = now();
  p_.sign_corrections[3] = sign_of(a.axes[3].direction.z());
  const Eigen::Vector3d c = nearest(a.axes[3], a.axes[4]).first;
  const Eigen::Vector3d from3 = c - a.axes[2].point;
  p_.a2 = from3.x();
  p_.c3 = from3.z();
  p_.b = c.y();
  return true;
}

// Joint 4 turned so that joint 5's axis is +y, joint 5 so that the tool is
// above C on joint 6's axis, joint 6 so that the tool's x axis is the base's.
bool Derivation::wrist(std::string* why) {
  Pose a = now();
  const Eigen::Vector3d d5 = a.axes[4].direction;
  q_[3] = p_.sign_corrections[3] * (M_PI / 2 - std::atan2(d5.y(), d5.x()));
  a = now();
  const Eigen::Vector3d centre = nearest(a.axes[3], a.axes[4]).first;
  const Eigen::Vector3d t = a.tool.translation() - centre;
  const Eigen::Vector3d d6 = a.axes[5].direction;
  if (t.cross(d6).norm() > length_) return fail(why, "the tool origin is not on joint 6's axis (OPW has no tool transform)");
  const Eigen::Vector3d up = (std::abs(t.dot(d6)) > length_ ? sign_of(t.dot(d6)) : 1) * d6;
  q_[4] = onto_z_about_y(up);
  a = now();
  p_.sign_corrections[5] = sign_of(a.axes[5].direction.z());
  p_.c4 = (a.tool.translation() - nearest(a.axes[3], a.axes[4]).first).z();
  const Eigen::Matrix3d R = a.tool.linear();
  if ((R.col(2) - Eigen::Vector3d::UnitZ()).norm() > kAngle) {
    return fail(why, "the tool frame's z axis is not joint 6's axis pointing away from the wrist (OPW has no tool transform)");
  }
  q_[5] = p_.sign_corrections[5] * -std::atan2(R(1, 0), R(0, 0));
  return true;
}

bool Derivation::agrees(std::string* why) const {
  std::mt19937_64 rng(26);
  double worst = 0, worst_rotation = 0;
  for (int k = 0; k < 64; ++k) {
    const Eigen::VectorXd q = random_configuration(model_, rng);
    const Eigen::Isometry3d chain = numeric::fk(model_, q), opw = opw_forward(p_, q);
    worst = std::max(worst, (chain.translation() - opw.translation()).norm());
    worst_rotation = std::max(worst_rotation, Eigen::AngleAxisd(chain.linear().transpose() * opw.linear()).angle());
  }
  if (worst <= 1e-9 * model_.reach() && worst_rotation <= 1e-9) return true;
  return fail(why, fmt::format("OPW's forward kinematics with the derived parameters is {:.3g} {} and {:.3g} rad from the "
                               "arm's (the arm is not of OPW's form)",
                               worst, to_string(model_.length_unit), worst_rotation));
}

std::optional<OpwParameters> Derivation::run(std::string* why) {
  if (model_.dof() != 6)
    return fail(why, fmt::format("OPW is for 6-joint arms; {} has {}", model_.name, model_.dof())), std::nullopt;
  for (int i = 0; i < 6; ++i) {
    if (model_.joints[i].type != JointType::Revolute) return fail(why, fmt::format("joint {} is prismatic", i + 1)), std::nullopt;
  }
  if (!base(why) || !arm(why) || !wrist(why)) return std::nullopt;
  for (int i = 0; i < 6; ++i) p_.offsets[i] = wrap(p_.sign_corrections[i] * q_[i]);
  if (!agrees(why)) return std::nullopt;
  return p_;
}

}  // namespace

std::optional<OpwParameters> opw_parameters(const ChainModel& model, std::string* why_not) {
  return Derivation(model).run(why_not);
}

Eigen::Isometry3d opw_forward(const OpwParameters& p, const Eigen::Matrix<double, 6, 1>& joints) {
  double q[6];
  for (int i = 0; i < 6; ++i) q[i] = joints[i] * p.sign_corrections[i] - p.offsets[i];
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  // The wrist centre: joint 2 at (a1, c1) in the plane turned by q1, the upper
  // arm c2, the forearm (a2, c3) turned by q2 + q3; b across the plane.
  const Vector3d in_plane(p.a1 + p.c2 * std::sin(q[1]) + p.a2 * std::cos(q[1] + q[2]) + p.c3 * std::sin(q[1] + q[2]), p.b,
                          p.c1 + p.c2 * std::cos(q[1]) - p.a2 * std::sin(q[1] + q[2]) + p.c3 * std::cos(q[1] + q[2]));
  const Eigen::Matrix3d R =
      (AngleAxisd(q[0], Vector3d::UnitZ()) * AngleAxisd(q[1] + q[2], Vector3d::UnitY()) * AngleAxisd(q[3], Vector3d::UnitZ()) *
       AngleAxisd(q[4], Vector3d::UnitY()) * AngleAxisd(q[5], Vector3d::UnitZ()))
          .toRotationMatrix();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = AngleAxisd(q[0], Vector3d::UnitZ()) * in_plane + p.c4 * R.col(2);
  return T;
}

std::string opw_yaml(const OpwParameters& p, const ChainModel& model) {
  const double m = metres_per_unit(model.length_unit);
  // 14 significant digits, and rounding residue (below 1e-12 of the reach, or of a radian) as 0.
  const double tiny = 1e-12 * model.reach() * m;
  auto length = [&](double v) { return std::abs(v * m) < tiny ? 0.0 : v * m; };
  auto list = [](const auto& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = static_cast<double>(v[i]);
      s += fmt::format("{}{:.14g}", i ? ", " : "", std::abs(x) < 1e-12 ? 0.0 : x);
    }
    return "[" + s + "]";
  };
  return fmt::format(
      "# OPW parameters of {} (kinegen export --format opw{}{}).\n"
      "# Lengths in m (as ROS has them), angles in rad. opw_kinematics: Parameters{{a1, a2, b, c1, c2, c3, c4,\n"
      "# offsets, sign_corrections}}; OPW's joint value is q * sign_correction - offset.\n"
      "kinematics_solver: moveit_opw_kinematics_plugin/MoveItOPWKinematicsPlugin\n"
      "kinematics_solver_geometric_parameters:\n"
      "  a1: {:.14g}\n  a2: {:.14g}\n  b: {:.14g}\n  c1: {:.14g}\n  c2: {:.14g}\n  c3: {:.14g}\n  c4: {:.14g}\n"
      "kinematics_solver_joint_offsets: {}\n"
      "kinematics_solver_joint_sign_corrections: {}\n",
      model.name, model.source_path.empty() ? "" : ", from ", model.source_path, length(p.a1), length(p.a2), length(p.b),
      length(p.c1), length(p.c2), length(p.c3), length(p.c4), list(p.offsets), list(p.sign_corrections));
}

}  // namespace kinegen
