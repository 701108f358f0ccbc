#include "kdl_chain.hpp"

#include <stdexcept>

namespace kinegen::testing {

namespace {
KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& R = t.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}
}  // namespace

KDL::Chain kdl_chain_from_dh(const ChainModel& model) {
  if (!model.convention || model.dh.size() != model.joints.size()) {
    throw std::invalid_argument("kdl_chain_from_dh: robot '" + model.name + "' has no DH table");
  }
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(model.base)));
  for (std::size_t i = 0; i < model.dh.size(); ++i) {
    const DhRow& row = model.dh[i];
    const KDL::Joint joint(model.joints[i].type == JointType::Revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    if (*model.convention == DhConvention::Standard) {
      chain.addSegment(KDL::Segment(joint, KDL::Frame::DH(row.a, row.alpha, row.d, row.theta)));
    } else {
      chain.addSegment(
          KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame::DH_Craig1989(row.a, row.alpha, row.d, row.theta)));
      chain.addSegment(KDL::Segment(joint, KDL::Frame::Identity()));
    }
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(model.tool)));
  return chain;
}

}  // namespace kinegen::testing
