#include "kdl_chain.hpp"

#include <kdl_parser/kdl_parser.hpp>

#include <stdexcept>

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
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame::DH_Craig1989(row.a, row.alpha, row.d, row.theta)));
      chain.addSegment(KDL::Segment(joint, KDL::Frame::Identity()));
    }
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(model.tool)));
  return chain;
}

// The chain between the model's links as KDL reads the URDF (a loop too: KDL's
// Tree::getChain goes up from the first link to the common ancestor, then down).
KDL::Chain kdl_chain_from_urdf(const ChainModel& model) {
  if (model.urdf_base.empty() || model.urdf_tip.empty()) throw std::runtime_error(model.source_path + ": no URDF chain named");
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(model.source_text, tree)) throw std::runtime_error(model.source_path + ": kdl_parser failed");
  KDL::Chain chain;
  if (!tree.getChain(model.urdf_base, model.urdf_tip, chain)) {
    throw std::runtime_error(model.source_path + ": KDL found no chain between the named links");
  }
  return chain;
}

KDL::Chain kdl_reference_chain(const ChainModel& model) {
  return model.convention ? kdl_chain_from_dh(model) : kdl_chain_from_urdf(model);
}

}  // namespace kinegen::testing
