#include "kinegen/kinematics/spherical_wrist.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "kinegen/core/chain_views.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

// Joints 1 and 2: the wrist centre's equations in joint 1's frame. "" or why they leave it underdetermined.
std::string set_shoulder(const ChainModel& model, SphericalWrist& s) {
  // Joint 2's fixed `before` folds into joint 1's `after`: any value works.
  const Eigen::Isometry3d T1 = model.joints[0].after * model.joints[1].before;
  s.R1 = T1.linear();
  s.t1 = T1.translation();
  s.w = s.R1.transpose() * s.t1;
  s.r3 = s.R1.row(2).transpose();
  s.M << s.w.x(), s.w.y(), s.r3.x(), s.r3.y();
  const double norm = s.M.norm();
  if (norm < 1e-12) return "joints 1 and 2 leave the wrist position underdetermined";
  s.full_rank = std::abs(s.M.determinant()) > 1e-9 * norm * norm;
  if (!s.full_rank) {
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(s.M, Eigen::ComputeFullU);
    s.left_null = svd.matrixU().col(1);
    // Exact zeros where the geometry has them, so that generated code folds them.
    for (int i = 0; i < 2; ++i) {
      if (std::abs(s.left_null[i]) < 1e-12) s.left_null[i] = 0;
    }
    s.left_null.normalize();
    s.line_row = s.M.row(0).norm() >= s.M.row(1).norm() ? 0 : 1;
  }
  return "";
}

// The wrist centre: where axes 4 and 5 meet (frame 3 coordinates), checked on
// axis 6 for many wrist angles; nothing, with the reason, when they do not meet.
std::optional<Eigen::Vector3d> wrist_centre(const ChainModel& model, std::string& why) {
  const Joint &j4 = model.joints[3], &j5 = model.joints[4], &j6 = model.joints[5];
  const Eigen::Vector3d p4 = j4.before.translation(), a4 = j4.before.linear().col(2);
  const Eigen::Isometry3d f5 = j4.before * numeric::joint_motion(j4, j4.offset) * j4.after * j5.before;
  const Eigen::Vector3d p5 = f5.translation(), a5 = f5.linear().col(2);
  if (a4.cross(a5).norm() < 1e-9) {
    why = "joint axes 4 and 5 are parallel: not a spherical wrist";
    return std::nullopt;
  }
  // Closest points of the two lines: p4 + s a4, p5 + u a5.
  const Eigen::Matrix<double, 3, 2> A = (Eigen::Matrix<double, 3, 2>() << a4, -a5).finished();
  const Eigen::Vector2d su = A.colPivHouseholderQr().solve(p5 - p4);
  const Eigen::Vector3d c = p4 + su[0] * a4;
  auto distance_to_axis = [](const Eigen::Vector3d& point, const Eigen::Isometry3d& frame) {
    const Eigen::Vector3d v = point - frame.translation();
    return (v - v.dot(frame.linear().col(2)) * frame.linear().col(2)).norm();
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double tolerance = 1e-9 * model.reach();
  for (int k = 0; k < 20; ++k) {
    const double q4 = angle(rng), q5 = angle(rng);
    const Eigen::Isometry3d g5 = j4.before * numeric::joint_motion(j4, q4 + j4.offset) * j4.after * j5.before;
    const Eigen::Isometry3d g6 = g5 * numeric::joint_motion(j5, q5 + j5.offset) * j5.after * j6.before;
    if (distance_to_axis(c, j4.before) > tolerance || distance_to_axis(c, g5) > tolerance || distance_to_axis(c, g6) > tolerance) {
      why = "joint axes 4, 5 and 6 do not meet in one point: not a spherical wrist";
      return std::nullopt;
    }
  }
  return c;
}

// Joint 3 (revolute or prismatic): the wrist centre as P + U cos x + V sin x, or P + U x.
void set_joint3(const ChainModel& model, const Eigen::Vector3d& c, SphericalWrist& s) {
  const Joint &j2 = model.joints[1], &j3 = model.joints[2];
  s.prismatic3 = j3.type == JointType::Prismatic;
  s.scale3 = model.reach();
  const Eigen::Isometry3d before3_to_motion = j2.after * j3.before;
  s.before3_to_motion = before3_to_motion.linear();
  s.after3 = j3.after.linear();
  const Eigen::Matrix3d& RK = s.before3_to_motion;
  const Eigen::Vector3d w3 = j3.after * c;  // wrist centre in the moved joint-3 frame
  if (s.prismatic3) {
    s.P = before3_to_motion * w3;
    s.U = RK.col(2);
    s.V.setZero();
  } else {
    s.P = before3_to_motion.translation() + RK * Eigen::Vector3d(0, 0, w3.z());
    s.U = RK * Eigen::Vector3d(w3.x(), w3.y(), 0);
    s.V = RK * Eigen::Vector3d(-w3.y(), w3.x(), 0);
  }
}

}  // namespace

std::optional<SphericalWrist> find_spherical_wrist(const ChainModel& original, std::string* why_not) {
  auto refuse = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::optional<SphericalWrist>();
  };
  if (original.dof() != 6) {
    return refuse("the analytic solver needs 6 joints, robot has " + std::to_string(original.dof()));
  }
  const ChainModel model = with_z_axes(original);
  for (int i = 0; i < 6; ++i) {
    if (i != 2 && model.joints[i].type != JointType::Revolute) {
      return refuse("joint " + std::to_string(i + 1) + " is prismatic; only joint 3 may be");
    }
  }
  SphericalWrist s;
  s.base_inverse = (model.base * model.joints[0].before).inverse();
  s.tool_inverse = model.tool.inverse();
  if (const std::string why = set_shoulder(model, s); !why.empty()) return refuse(why);
  std::string why;
  const std::optional<Eigen::Vector3d> c = wrist_centre(model, why);
  if (!c) return refuse(why);
  const Joint &j4 = model.joints[3], &j5 = model.joints[4], &j6 = model.joints[5];
  // (0.0 + offset, as the zero configuration: never a negative zero)
  const Eigen::Isometry3d wrist_at_zero = j4.before * numeric::joint_motion(j4, 0.0 + j4.offset) * j4.after * j5.before *
                                          numeric::joint_motion(j5, 0.0 + j5.offset) * j5.after * j6.before *
                                          numeric::joint_motion(j6, 0.0 + j6.offset) * j6.after;
  s.wrist_in_6 = wrist_at_zero.inverse() * *c;
  s.B4 = j4.before.linear();
  s.C45 = (j4.after * j5.before).linear();
  s.C56 = (j5.after * j6.before).linear();
  s.A6 = j6.after.linear();
  const Eigen::Vector3d u = s.C56.col(2), m = s.C45.col(2);
  if (u.head<2>().norm() < 1e-9 || m.head<2>().norm() < 1e-9) return refuse("wrist axes coincide");
  for (int i = 0; i < 6; ++i) s.offset[i] = model.joints[i].offset;
  set_joint3(model, *c, s);
  return s;
}

bool decoupled_shoulder(const SphericalWrist& w, double reach) {
  const Eigen::Vector3d joint2_axis = w.R1.col(2);  // in frame 1
  const double length_tolerance = 1e-12 * reach;
  return std::abs(joint2_axis.z()) < 1e-12 && std::abs(w.U.z()) < length_tolerance && std::abs(w.V.z()) < length_tolerance &&
         (w.prismatic3 ? w.U.norm() > length_tolerance : std::hypot(w.P.dot(w.U), w.P.dot(w.V)) > length_tolerance * reach);
}

}  // namespace kinegen
