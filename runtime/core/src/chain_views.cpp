#include "kinegen/core/chain_views.hpp"

#include <cmath>
#include <stdexcept>

namespace kinegen {

namespace {

// The shortest rotation taking the direction of `from` to that of `to`: Eigen's
// Quaternion::setFromTwoVectors, bit for bit, except that its SVD branch for
// nearly opposite vectors (ten seconds of compile time) is replaced by a half
// turn about a normal of `from`, which leaves a nearby, well-conditioned case.
Eigen::Matrix3d shortest_rotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d a = from.normalized(), b = to.normalized();
  const double c = b.dot(a);
  if (c < -1 + 1e-12) {
    const Eigen::Vector3d normal = a.unitOrthogonal();
    const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(M_PI, normal).toRotationMatrix();
    return shortest_rotation(half_turn * a, b) * half_turn;
  }
  const Eigen::Vector3d axis = a.cross(b);
  const double s = std::sqrt((1 + c) * 2), invs = 1 / s;
  return Eigen::Quaterniond(s * 0.5, axis.x() * invs, axis.y() * invs, axis.z() * invs).toRotationMatrix();
}

// A rotation Q with Q e_z = axis; exact (entries 0, +-1) for coordinate axes.
Eigen::Matrix3d rotation_from_z(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    for (double sign : {1.0, -1.0}) {
      if (axis != sign * Eigen::Vector3d::Unit(k)) continue;
      // Columns (x, y, z) of a right-handed frame whose z is sign e_k.
      const Eigen::Vector3d z = sign * Eigen::Vector3d::Unit(k), x = Eigen::Vector3d::Unit((k + 1) % 3);
      Eigen::Matrix3d q;
      q << x, z.cross(x), z;
      return q;
    }
  }
  return shortest_rotation(Eigen::Vector3d::UnitZ(), axis);
}

Eigen::Isometry3d motion(const Joint& joint, double value) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::Revolute) {
    m.linear() = Eigen::AngleAxisd(value + joint.offset, joint.axis.normalized()).toRotationMatrix();
  } else {
    m.translation() = (value + joint.offset) * joint.axis.normalized();
  }
  return m;
}

}  // namespace

ChainModel with_z_axes(const ChainModel& model) {
  ChainModel z = model;
  for (Joint& joint : z.joints) {
    if (joint.axis == Eigen::Vector3d::UnitZ()) continue;
    Eigen::Isometry3d q = Eigen::Isometry3d::Identity();
    q.linear() = rotation_from_z(joint.axis.normalized());
    joint.before = joint.before * q;
    joint.after = q.inverse() * joint.after;
    joint.axis = Eigen::Vector3d::UnitZ();
  }
  return z;
}

ChainModel reversed_chain(const ChainModel& model) {
  ChainModel r = model;
  r.name = model.name + " (reversed)";
  r.base = model.tool.inverse();
  r.tool = model.base.inverse();
  r.errors.resize(0);
  r.joint_terms = JointTerms{};
  r.ik_preferences.clear();
  r.joints.assign(model.joints.rbegin(), model.joints.rend());
  for (Joint& joint : r.joints) {
    const Eigen::Isometry3d before = joint.before;
    joint.before = joint.after.inverse();
    joint.after = before.inverse();
    joint.axis = -joint.axis;
  }
  return r;
}

ChainModel with_joint_fixed(const ChainModel& model, int index, double value) {
  if (index < 0 || index >= model.dof()) {
    throw std::invalid_argument("with_joint_fixed: joint " + std::to_string(index + 1) + " of a " + std::to_string(model.dof()) +
                                "-joint chain");
  }
  ChainModel f = model;
  const Joint& held = model.joints[index];
  const Eigen::Isometry3d link = held.before * motion(held, value) * held.after;
  if (index + 1 < model.dof()) {
    f.joints[index + 1].before = link * f.joints[index + 1].before;
  } else if (index > 0) {
    f.joints[index - 1].after = f.joints[index - 1].after * link;
  } else {
    f.tool = link * f.tool;
  }
  f.joints.erase(f.joints.begin() + index);
  f.errors.resize(0);
  f.joint_terms = JointTerms{};
  return f;
}

}  // namespace kinegen
