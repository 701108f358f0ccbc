#include "kinegen/kinematics/numeric_reference.hpp"

#include <stdexcept>

#include "kinegen/core/error_model.hpp"
#include <string>

namespace kinegen::numeric {

namespace {
void check_size(const ChainModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.dof()) {
    throw std::invalid_argument("robot '" + model.name + "' has " + std::to_string(model.dof()) + " joints, got " +
                                std::to_string(q.size()) + " joint values");
  }
}
}  // namespace

Eigen::Isometry3d joint_motion(const Joint& joint, double value) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::Revolute) {
    m.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  } else {
    m.translation() = value * joint.axis;
  }
  return m;
}

std::vector<Eigen::Isometry3d> frames(const ChainModel& model, const Eigen::VectorXd& q) {
  check_size(model, q);
  std::vector<Eigen::Isometry3d> result;
  result.reserve(model.joints.size() + 1);
  result.push_back(model.base);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    result.push_back(result.back() * joint.before * joint_motion(joint, q[i] + joint.offset) * joint.after);
  }
  return result;
}

Eigen::Isometry3d fk(const ChainModel& model, const Eigen::VectorXd& q) { return frames(model, q).back() * model.tool; }

Eigen::MatrixXd jacobian(const ChainModel& model, const Eigen::VectorXd& q) {
  return jacobian_from_frames(model, frames(model, q));
}

Eigen::MatrixXd jacobian_from_frames(const ChainModel& model, const std::vector<Eigen::Isometry3d>& link) {
  const Eigen::Vector3d tip = (link.back() * model.tool).translation();
  Eigen::MatrixXd J(6, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    const Eigen::Isometry3d joint_frame = link[i] * joint.before;
    const Eigen::Vector3d axis = joint_frame.linear() * joint.axis;
    const bool revolute = joint.type == JointType::Revolute;
    J.block<3, 1>(0, i) = revolute ? axis.cross(tip - joint_frame.translation()) : axis;
    J.block<3, 1>(3, i) = revolute ? axis : Eigen::Vector3d::Zero();
  }
  return J;
}

Eigen::Isometry3d fk_errors(const ChainModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& eps) {
  check_size(model, q);
  if (eps.size() != error_parameter_count(model.dof())) {
    throw std::invalid_argument("robot '" + model.name + "' has " + std::to_string(error_parameter_count(model.dof())) +
                                " error parameters, got " + std::to_string(eps.size()));
  }
  auto error = [&](int frame) { return error_isometry(eps.data() + kErrorsPerFrame * frame); };
  Eigen::Isometry3d T = model.base * error(0);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    T = T * joint.before * joint_motion(joint, q[i] + joint.offset) * joint.after * error(i + 1);
  }
  return T * model.tool;
}

Eigen::MatrixXd error_jacobian(const ChainModel& model, const Eigen::VectorXd& q) {
  return error_jacobian_from_frames(frames(model, q), model.tool);
}

Eigen::MatrixXd error_jacobian_from_frames(const std::vector<Eigen::Isometry3d>& error_frames, const Eigen::Isometry3d& tool) {
  const Eigen::Vector3d tip = (error_frames.back() * tool).translation();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, kErrorsPerFrame * error_frames.size());
  for (std::size_t k = 0; k < error_frames.size(); ++k) {
    const Eigen::Matrix3d& R = error_frames[k].linear();
    const Eigen::Vector3d lever = tip - error_frames[k].translation();
    const int c = kErrorsPerFrame * static_cast<int>(k);
    const int rotation_column[3] = {kErrP, kErrS, kErrR};  // about x, y, z
    for (int axis = 0; axis < 3; ++axis) {
      J.block<3, 1>(0, c + axis) = R.col(axis);
      J.block<3, 1>(0, c + rotation_column[axis]) = R.col(axis).cross(lever);
      J.block<3, 1>(3, c + rotation_column[axis]) = R.col(axis);
    }
  }
  return J;
}

}  // namespace kinegen::numeric
