// A robot that is a tree (a URDF loaded whole: a mobile manipulator, a dual-arm
// torso, a humanoid): links joined by joints, each joint a fixed origin in its
// parent link's frame followed by a motion. The serial chain between any two
// links of it is a ChainModel again (tree_chain), so the generator, the numeric
// reference, identification and calibration read it as they read any chain.
//
// A loop (A, B) is the pose of link B in link A's frame, through their lowest
// common ancestor: from A up to the ancestor (each joint on the way traversed
// from its child to its parent, turning about -axis), then down to B. A chain
// from a base link to a tip below it is the loop with no way up.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

// What a tree joint is: a chain joint's motion, fixed, or a kind no chain may
// pass through (floating, planar: a mobile base's odometry; or a mimic joint).
enum class TreeJointKind { Revolute, Prismatic, Fixed, Unsupported };

struct TreeJoint {
  std::string name;
  TreeJointKind kind = TreeJointKind::Fixed;
  std::string unsupported;                                   // for Unsupported: what it is ("floating", "planar", "mimics 'x'")
  int parent = -1, child = -1;                               // link indices
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame (before motion) in the parent's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  double lower = 0, upper = 0;
  int source_line = 0;
  bool moves() const { return kind == TreeJointKind::Revolute || kind == TreeJointKind::Prismatic; }
};

struct TreeLink {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  int source_line = 0;
};

struct TreeModel {
  std::string name;         // an identifier (the URDF robot name, made one)
  std::string robot_name;   // as the file gives it
  std::string source_path;  // as given to the parser
  std::string source_text;
  LengthUnit length_unit = LengthUnit::Metre;
  std::vector<TreeLink> links;
  std::vector<TreeJoint> joints;

  int link(const std::string& name) const;   // index, or -1
  int joint(const std::string& name) const;  // index, or -1
  int root() const;                          // the link without a parent joint
  // Links from `link` up to the root, `link` first.
  std::vector<int> ancestry(int link) const;
  // The lowest common ancestor of two links.
  int common_ancestor(int a, int b) const;
};

// Every link's pose in the root's frame for one value per tree joint (fixed
// and unsupported joints' values are ignored; unsupported joints sit at their origin).
std::vector<Eigen::Isometry3d> link_poses(const TreeModel& tree, const Eigen::VectorXd& values);

// What one error frame E_k of a tree chain is, in the tree's terms (the
// chain's E_k sits after joint k, E_0 at link A's frame, E_n before the tool):
// - EndA: link A's mount on the link of the first joint of A's side (a
//   camera's optical frame on the head); with no joint on A's side, also the
//   placement of the first joint of B's side.
// - Up (A's side, traversed upwards): the inverse of the placement error of
//   tree joint `joint` on its anchor (the link of the moving joint before it).
// - Junction: where the way up meets the way down, at the common anchor: the
//   inverse placement of `joint` (the last joint up) then the placement of
//   `joint2` (the first joint down). A loop sees only their product.
// - Down (B's side): the placement error of tree joint `joint` on its anchor,
//   as in a chain.
// - EndB: link B's mount on the link of the last joint of B's side (a board on
//   the hand, the tool point); with no joint on B's side, also the inverse
//   placement of the last joint of A's side.
enum class GapKind { EndA, Up, Junction, Down, EndB };
const char* to_string(GapKind kind);  // "end-a", "up", "junction", "down", "end-b"

struct ChainGap {
  GapKind kind = GapKind::Down;
  int joint = -1, joint2 = -1;  // tree joint indices (see GapKind); -1 when none
};

struct TreeChain {
  ChainModel chain;                   // tool pose = the pose of link b in link a's frame
  int a = -1, b = -1, ancestor = -1;  // link indices
  std::vector<int> joints;            // the tree joint of each chain joint
  std::vector<bool> up;               // traversed upwards (on A's side: about -axis)
  std::vector<ChainGap> gaps;         // dof() + 1: what E_0 ... E_n are
  // Moving tree joints on the way from the root to the ancestor: they move
  // both ends together, so the loop does not see them.
  std::vector<int> shared;
};

// The chain from link `a` to link `b` of the tree. The chain's name is the
// tree's, its joints the tree joints' names, its length unit metres; its
// description says the way. Throws RobotFileError (the tree's file) naming
// the link when a or b is not in the tree, a == b, the way has no moving joint,
// or it passes an unsupported joint (floating, planar, mimic).
TreeChain tree_chain(const TreeModel& tree, const std::string& a, const std::string& b);

// New origins for tree joints that make the tree's loop the loop's chain with
// `errors` folded in (apply_errors): tree_chain of the tree with these
// origins places link b in link a exactly as apply_errors(loop.chain, errors)
// does. Each error frame goes where its GapKind says: A's mount into the
// fixed joint that carries link A on the first moving link of its side (a
// camera link's origin), B's mount into the first fixed joint after the last
// moving joint (a board's), a junction into the first joint of B's side, a
// joint's placement into its own origin. Throws std::invalid_argument when a
// mount has no fixed joint to carry it (link A or B is itself the child of a
// moving joint) and its error is not zero.
std::vector<std::pair<int, Eigen::Isometry3d>> loop_origins(const TreeModel& tree, const TreeChain& loop,
                                                            const Eigen::VectorXd& errors);

// The tree with new origins for some of its joints (loop_origins' result).
TreeModel with_origins(TreeModel tree, const std::vector<std::pair<int, Eigen::Isometry3d>>& origins);

// The errors of loop `to` once loop `from`'s errors are folded into the tree
// (loop_origins): one calibration seen through another loop, exactly. For the
// reversed loop (b:a, identified from the board's link by a camera's problem)
// or any loop through the same tree (errors_between of the two chains).
// Throws as loop_origins does.
Eigen::VectorXd loop_errors_through(const TreeModel& tree, const TreeChain& from, const Eigen::VectorXd& errors,
                                    const TreeChain& to);

// The link that carries loop end A: the child of the first joint on A's side
// (a camera's head link), or the common ancestor when A's side has no joint.
int end_a_carrier(const TreeModel& tree, const TreeChain& loop);

// What error frame E_k of the loop is, in words: "the mount of
// camera_optical_frame on head_2_link", "the placement of right_arm_3_joint",
// "the placement of head_2_joint (inverse)", "where head_1_joint meets
// right_arm_1_joint (the loop sees their product)".
std::string describe_gap(const TreeModel& tree, const TreeChain& loop, int k);

// What a loop does not see, in sentences (kinegen model --loop): the moving
// joints above the common ancestor, which move both ends together.
std::vector<std::string> unseen_by_loop(const TreeModel& tree, const TreeChain& loop);

// The loop's way, what it does not see and what each error frame is, as lines of text.
std::string loop_summary(const TreeModel& tree, const TreeChain& loop);

// The way between two links in words: "head_2_link up to torso_lift_link
// (head_2_joint, head_1_joint), down to gripper_link (arm_1_joint, ...)".
std::string describe_way(const TreeModel& tree, const TreeChain& loop);

}  // namespace kinegen
