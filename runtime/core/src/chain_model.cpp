#include "kinegen/core/chain_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/error_model.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace kinegen {

const char* to_string(JointType type) { return type == JointType::Revolute ? "revolute" : "prismatic"; }
const char* to_string(LengthUnit unit) { return unit == LengthUnit::Millimetre ? "mm" : "m"; }
const char* to_string(AngleUnit unit) { return unit == AngleUnit::Degree ? "deg" : "rad"; }
const char* to_string(IkPreference preference) {
  switch (preference) {
    case IkPreference::ElbowUp: return "elbow_up";
    case IkPreference::ElbowDown: return "elbow_down";
    case IkPreference::WristNoFlip: return "wrist_noflip";
    case IkPreference::WristFlip: return "wrist_flip";
  }
  return "?";
}
std::optional<IkPreference> parse_ik_preference(const std::string& word) {
  for (IkPreference p : {IkPreference::ElbowUp, IkPreference::ElbowDown, IkPreference::WristNoFlip, IkPreference::WristFlip}) {
    if (word == to_string(p)) return p;
  }
  return std::nullopt;
}
const char* to_string(DhConvention convention) {
  return convention == DhConvention::Standard ? "standard_dh" : "modified_dh";
}

SinCos exact_sincos(double angle_rad) {
  const double quarter = angle_rad / (M_PI / 2);
  const double k = std::round(quarter);
  if (std::abs(angle_rad - k * (M_PI / 2)) < 1e-12) {
    const int quadrant = static_cast<int>(((static_cast<long long>(k) % 4) + 4) % 4);
    static constexpr double kSin[4] = {0, 1, 0, -1};
    static constexpr double kCos[4] = {1, 0, -1, 0};
    return {kSin[quadrant], kCos[quadrant], true, quadrant};
  }
  return {std::sin(angle_rad), std::cos(angle_rad), false, 0};
}

Eigen::Isometry3d rot_x(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 1, 0, 0, 0, sc.c, -sc.s, 0, sc.s, sc.c;
  return t;
}

Eigen::Isometry3d rot_y(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << sc.c, 0, sc.s, 0, 1, 0, -sc.s, 0, sc.c;
  return t;
}

Eigen::Isometry3d rot_z(double angle_rad) {
  const SinCos sc = exact_sincos(angle_rad);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << sc.c, -sc.s, 0, sc.s, sc.c, 0, 0, 0, 1;
  return t;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << x, y, z;
  return t;
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(std::cos(pitch)) > 1e-9) return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
  return {0, pitch, std::atan2(-r(0, 1), r(1, 1))};
}

Eigen::Isometry3d xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  return translation(xyz.x(), xyz.y(), xyz.z()) * rot_z(rpy.z()) * rot_y(rpy.y()) * rot_x(rpy.x());
}

double ChainModel::reach() const {
  double sum = base.translation().norm() + tool.translation().norm();
  for (const Joint& joint : joints) {
    sum += joint.before.translation().norm() + joint.after.translation().norm();
    if (joint.type == JointType::Prismatic) {
      sum += std::max(std::abs(joint.lower + joint.offset), std::abs(joint.upper + joint.offset));
    }
  }
  return sum > 0 ? sum : 1.0;
}

Eigen::VectorXd ChainModel::lower_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[i].lower;
  return v;
}

Eigen::VectorXd ChainModel::upper_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[i].upper;
  return v;
}

Eigen::VectorXd random_configuration(const ChainModel& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    std::uniform_real_distribution<double> u(model.joints[i].lower, model.joints[i].upper);
    q[i] = u(rng);
  }
  return q;
}

Eigen::Isometry3d error_isometry(const double* e) { return to_isometry(error_transform(e)); }

Eigen::Matrix<double, 6, 1> error_parameters(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d w = so3::log(t.linear());
  Eigen::Matrix<double, 6, 1> e;
  e << t.translation(), w.x(), w.z(), w.y();  // x, y, z, p (about x), r (about z), s (about y)
  return e;
}

void apply_errors(ChainModel& model, const Eigen::VectorXd& eps) {
  const int count = error_parameter_count(model.dof());
  if (eps.size() != count) {
    throw std::invalid_argument("robot '" + model.name + "' has " + std::to_string(count) +
                                " error parameters, got " + std::to_string(eps.size()));
  }
  Eigen::VectorXd total = eps;
  for (int k = 0; k <= model.dof(); ++k) {
    const Eigen::Isometry3d e = error_isometry(eps.data() + kErrorsPerFrame * k);
    Eigen::Isometry3d& target = k == 0 ? model.base : model.joints[k - 1].after;
    target = target * e;
    if (model.errors.size() == count) {
      // Errors already folded in: the frame's total error is old * new.
      total.segment<6>(kErrorsPerFrame * k) =
          error_parameters(error_isometry(model.errors.data() + kErrorsPerFrame * k) * e);
    }
  }
  model.errors = total;
}

std::string content_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

}  // namespace kinegen
