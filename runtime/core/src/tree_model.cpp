#include "kinegen/core/tree_model.hpp"

#include <algorithm>
#include <functional>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/core/file_error.hpp"

namespace kinegen {

namespace {

// The chain joint that traverses tree joint `t`, downwards (as the tree has it)
// or upwards (child to parent: about -axis, the same joint value).
Joint chain_joint(const TreeJoint& t, const Eigen::Isometry3d& before, const Eigen::Isometry3d& after, bool up) {
  Joint j;
  j.name = t.name;
  j.type = t.kind == TreeJointKind::Prismatic ? JointType::Prismatic : JointType::Revolute;
  j.before = before;
  j.axis = up ? Eigen::Vector3d(-t.axis) : t.axis;
  j.after = after;
  j.lower = t.lower;
  j.upper = t.upper;
  j.source_line = t.source_line;
  return j;
}

void refuse_unsupported(const TreeModel& tree, const TreeJoint& t, const std::string& a, const std::string& b) {
  if (t.kind != TreeJointKind::Unsupported) return;
  throw RobotFileError(tree.source_path, t.source_line, 0, "joint '" + t.name + "'",
                       "the way from '" + a + "' to '" + b + "' passes this joint, which is " + t.unsupported +
                           " (a chain takes revolute, continuous, prismatic and fixed joints)");
}

// The tree joints from link `from` up to (not past) link `to`, an ancestor: child to parent.
std::vector<int> joints_up(const TreeModel& tree, int from, int to) {
  std::vector<int> out;
  for (int l = from; l != to; l = tree.joints[tree.links[l].parent_joint].parent) out.push_back(tree.links[l].parent_joint);
  return out;
}

// The way up from A: each moving joint turns about -axis; its `after` climbs
// to the link its gap sits at (the next moving joint's child, or the ancestor).
void add_way_up(const TreeModel& tree, const std::vector<int>& up, TreeChain& loop, Eigen::Isometry3d& pending) {
  for (int t : up) {
    const TreeJoint& j = tree.joints[t];
    if (!j.moves()) {
      pending = pending * j.origin.inverse();
      continue;
    }
    loop.chain.joints.push_back(chain_joint(j, pending, j.origin.inverse(), true));
    loop.joints.push_back(t);
    loop.up.push_back(true);
    loop.gaps.push_back({GapKind::Up, t, -1});
    pending = Eigen::Isometry3d::Identity();
  }
  // The fixed joints after the last moving one climb into its `after` (its gap sits at the ancestor).
  if (!loop.chain.joints.empty()) {
    loop.chain.joints.back().after = loop.chain.joints.back().after * pending;
    pending = Eigen::Isometry3d::Identity();
  }
}

// The way down to B, as a chain from a base link reads a URDF: `before` is the
// fixed path and the origin, `after` the identity, the rest the tool.
void add_way_down(const TreeModel& tree, const std::vector<int>& down, TreeChain& loop, Eigen::Isometry3d& pending) {
  for (int t : down) {
    const TreeJoint& j = tree.joints[t];
    if (!j.moves()) {
      pending = pending * j.origin;
      continue;
    }
    ChainGap& previous = loop.gaps.back();
    if (previous.kind == GapKind::Up) {
      previous = {GapKind::Junction, previous.joint, t};
    } else if (previous.kind == GapKind::Down) {
      previous.joint = t;
    } else if (previous.kind == GapKind::EndA) {
      previous.joint2 = t;
    }
    loop.chain.joints.push_back(chain_joint(j, pending * j.origin, Eigen::Isometry3d::Identity(), false));
    loop.joints.push_back(t);
    loop.up.push_back(false);
    loop.gaps.push_back({GapKind::Down, -1, -1});
    pending = Eigen::Isometry3d::Identity();
  }
}

std::string joint_names(const TreeModel& tree, const std::vector<int>& joints) {
  std::string out;
  for (int t : joints) {
    if (tree.joints[t].moves()) out += (out.empty() ? "" : ", ") + tree.joints[t].name;
  }
  return out.empty() ? "no moving joint" : out;
}

}  // namespace

constexpr EnumWords<GapKind, 5> kGapKinds = {{{GapKind::EndA, "end-a"},
                                              {GapKind::Up, "up"},
                                              {GapKind::Junction, "junction"},
                                              {GapKind::Down, "down"},
                                              {GapKind::EndB, "end-b"}}};

const char* to_string(GapKind kind) { return word_of(kGapKinds, kind); }

int TreeModel::link(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

int TreeModel::joint(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

int TreeModel::root() const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent_joint < 0) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> TreeModel::ancestry(int l) const {
  std::vector<int> out;
  for (; l >= 0; l = links[l].parent_joint < 0 ? -1 : joints[links[l].parent_joint].parent) out.push_back(l);
  return out;
}

int TreeModel::common_ancestor(int a, int b) const {
  const std::vector<int> of_a = ancestry(a), of_b = ancestry(b);
  for (int l : of_a) {
    if (std::find(of_b.begin(), of_b.end(), l) != of_b.end()) return l;
  }
  return -1;
}

std::vector<Eigen::Isometry3d> link_poses(const TreeModel& tree, const Eigen::VectorXd& values) {
  std::vector<Eigen::Isometry3d> pose(tree.links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> done(tree.links.size(), false);
  const std::function<void(int)> place = [&](int l) {
    if (done[l]) return;
    done[l] = true;
    const int t = tree.links[l].parent_joint;
    if (t < 0) return;
    const TreeJoint& j = tree.joints[t];
    place(j.parent);
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.kind == TreeJointKind::Revolute) motion.linear() = Eigen::AngleAxisd(values[t], j.axis).toRotationMatrix();
    if (j.kind == TreeJointKind::Prismatic) motion.translation() = values[t] * j.axis;
    pose[l] = pose[j.parent] * j.origin * motion;
  };
  for (std::size_t l = 0; l < tree.links.size(); ++l) place(static_cast<int>(l));
  return pose;
}

TreeChain tree_chain(const TreeModel& tree, const std::string& a, const std::string& b) {
  TreeChain loop;
  loop.a = tree.link(a);
  loop.b = tree.link(b);
  for (const auto& [index, name] : {std::pair{loop.a, a}, std::pair{loop.b, b}}) {
    if (index < 0) throw RobotFileError(tree.source_path, 0, 0, "link '" + name + "'", "no link of that name in the tree");
  }
  if (loop.a == loop.b)
    throw RobotFileError(tree.source_path, tree.links[loop.a].source_line, 0, "link '" + a + "'",
                         "a loop needs two different links");
  loop.ancestor = tree.common_ancestor(loop.a, loop.b);
  if (loop.ancestor < 0) {
    throw RobotFileError(tree.source_path, 0, 0, "links '" + a + "' and '" + b + "'", "no common ancestor (not one tree)");
  }
  const std::vector<int> up = joints_up(tree, loop.a, loop.ancestor);
  std::vector<int> down = joints_up(tree, loop.b, loop.ancestor);
  std::reverse(down.begin(), down.end());
  for (int t : up) refuse_unsupported(tree, tree.joints[t], a, b);
  for (int t : down) refuse_unsupported(tree, tree.joints[t], a, b);
  ChainModel& chain = loop.chain;
  // Its own name (generated code of a loop is not the tree's main chain's), the tree's for a chain down from a base link.
  chain.name = up.empty() ? tree.name : tree.name + "_" + identifier_of(a) + "_to_" + identifier_of(b);
  chain.source_path = tree.source_path;
  chain.source_text = tree.source_text;
  chain.length_unit = tree.length_unit;
  chain.file_angle_unit = AngleUnit::Radian;
  chain.urdf_base = a;
  chain.urdf_tip = b;
  chain.urdf_loop = true;
  loop.gaps.push_back({GapKind::EndA, -1, -1});
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  add_way_up(tree, up, loop, pending);
  add_way_down(tree, down, loop, pending);
  chain.tool = pending;
  if (chain.joints.empty()) {
    throw RobotFileError(tree.source_path, tree.links[loop.b].source_line, 0, "links '" + a + "' and '" + b + "'",
                         "no moving joint on the way between them: " + describe_way(tree, loop));
  }
  loop.gaps.back().kind = loop.gaps.back().kind == GapKind::Up ? GapKind::EndB : loop.gaps.back().kind;
  if (loop.gaps.back().kind == GapKind::Down) loop.gaps.back() = {GapKind::EndB, -1, -1};
  for (int l = loop.ancestor; tree.links[l].parent_joint >= 0;) {
    const TreeJoint& j = tree.joints[tree.links[l].parent_joint];
    if (j.moves()) loop.shared.push_back(tree.links[l].parent_joint);
    l = j.parent;
  }
  chain.description = "URDF robot '" + tree.robot_name + "', " +
                      (up.empty() ? "chain " + a + " -> " + b : "loop " + a + " -> " + b + ": " + describe_way(tree, loop));
  return loop;
}

namespace {

// The product of the origins of the fixed joints `ids` (in the order given), inverted when `up`.
Eigen::Isometry3d fixed_path(const TreeModel& tree, const std::vector<int>& ids, bool up) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  for (int t : ids) p = p * (up ? tree.joints[t].origin.inverse() : tree.joints[t].origin);
  return p;
}

// The joints of `way` before the first moving one (all of them when none moves).
std::vector<int> leading_fixed(const TreeModel& tree, const std::vector<int>& way) {
  std::vector<int> out;
  for (int t : way) {
    if (tree.joints[t].moves()) break;
    out.push_back(t);
  }
  return out;
}

// The fixed joints of `way` between the moving joint at position `from` and the next moving one.
std::vector<int> fixed_after(const TreeModel& tree, const std::vector<int>& way, std::size_t from) {
  std::vector<int> out;
  for (std::size_t i = from + 1; i < way.size() && !tree.joints[way[i]].moves(); ++i) out.push_back(way[i]);
  return out;
}

std::size_t position_of(const std::vector<int>& way, int t) {
  return static_cast<std::size_t>(std::find(way.begin(), way.end(), t) - way.begin());
}

struct Way {
  std::vector<int> up, down;  // A to the ancestor (child to parent), the ancestor to B
};

// A's mount: into the topmost fixed joint of A's side below its first moving joint (or the ancestor).
void place_end_a(const TreeModel& tree, const Way& way, const ChainGap& gap, const Eigen::Isometry3d& E,
                 std::vector<std::pair<int, Eigen::Isometry3d>>& out) {
  const std::vector<int> mount = leading_fixed(tree, way.up);
  if (!mount.empty()) {
    const int top = mount.back();
    const Eigen::Isometry3d R = fixed_path(tree, std::vector<int>(mount.begin(), mount.end() - 1), true);
    out.emplace_back(top, tree.joints[top].origin * R.inverse() * E.inverse() * R);
    return;
  }
  if (gap.joint2 >= 0) {  // A is the ancestor: the placement of B's first joint
    const Eigen::Isometry3d F = fixed_path(tree, leading_fixed(tree, way.down), false);
    out.emplace_back(gap.joint2, F.inverse() * E * F * tree.joints[gap.joint2].origin);
    return;
  }
  if (!E.isApprox(Eigen::Isometry3d::Identity(), 1e-14)) {
    throw std::invalid_argument("link '" + tree.links[tree.joints[way.up.front()].child].name + "' is moved by joint '" +
                                tree.joints[way.up.front()].name + "' directly: no fixed joint carries its mount");
  }
}

// B's mount: into the first fixed joint after the last moving joint of B's side.
void place_end_b(const TreeModel& tree, const Way& way, const ChainGap& gap, const Eigen::Isometry3d& E,
                 std::vector<std::pair<int, Eigen::Isometry3d>>& out) {
  if (way.down.empty() || leading_fixed(tree, way.down).size() == way.down.size()) {  // no moving joint down: the last one up
    const int t = gap.joint;
    const Eigen::Isometry3d P = fixed_path(tree, fixed_after(tree, way.up, position_of(way.up, t)), true);
    out.emplace_back(t, P * E.inverse() * P.inverse() * tree.joints[t].origin);
    return;
  }
  std::size_t last = way.down.size();
  while (last-- > 0 && !tree.joints[way.down[last]].moves()) {
  }
  if (last + 1 < way.down.size()) {
    const int t = way.down[last + 1];
    out.emplace_back(t, E * tree.joints[t].origin);
  } else if (!E.isApprox(Eigen::Isometry3d::Identity(), 1e-14)) {
    throw std::invalid_argument("link '" + tree.links[tree.joints[way.down.back()].child].name + "' is moved by joint '" +
                                tree.joints[way.down.back()].name + "' directly: no fixed joint carries its mount");
  }
}

}  // namespace

std::vector<std::pair<int, Eigen::Isometry3d>> loop_origins(const TreeModel& tree, const TreeChain& loop,
                                                            const Eigen::VectorXd& errors) {
  Way way{joints_up(tree, loop.a, loop.ancestor), joints_up(tree, loop.b, loop.ancestor)};
  std::reverse(way.down.begin(), way.down.end());
  std::vector<std::pair<int, Eigen::Isometry3d>> out;
  for (std::size_t k = 0; k < loop.gaps.size(); ++k) {
    const ChainGap& g = loop.gaps[k];
    const Eigen::Isometry3d E = error_isometry(errors.data() + kErrorsPerFrame * k);
    if (g.kind == GapKind::EndA) {
      place_end_a(tree, way, g, E, out);
    } else if (g.kind == GapKind::EndB) {
      place_end_b(tree, way, g, E, out);
    } else if (g.kind == GapKind::Up) {
      out.emplace_back(g.joint, E.inverse() * tree.joints[g.joint].origin);
    } else {  // Down and Junction: the placement of the next joint down, after the fixed joints before it
      const int t = g.kind == GapKind::Down ? g.joint : g.joint2;
      const std::size_t at = position_of(way.down, t);
      std::vector<int> before;
      for (std::size_t i = at; i-- > 0 && !tree.joints[way.down[i]].moves();) before.insert(before.begin(), way.down[i]);
      const Eigen::Isometry3d F = fixed_path(tree, before, false);
      out.emplace_back(t, F.inverse() * E * F * tree.joints[t].origin);
    }
  }
  return out;
}

TreeModel with_origins(TreeModel tree, const std::vector<std::pair<int, Eigen::Isometry3d>>& origins) {
  for (const auto& [t, origin] : origins) tree.joints[static_cast<std::size_t>(t)].origin = origin;
  return tree;
}

Eigen::VectorXd loop_errors_through(const TreeModel& tree, const TreeChain& from, const Eigen::VectorXd& errors,
                                    const TreeChain& to) {
  const TreeModel folded = with_origins(tree, loop_origins(tree, from, errors));
  return errors_between(to.chain, tree_chain(folded, tree.links[to.a].name, tree.links[to.b].name).chain);
}

int end_a_carrier(const TreeModel& tree, const TreeChain& loop) {
  return !loop.up.empty() && loop.up.front() ? tree.joints[loop.joints.front()].child : loop.ancestor;
}

std::string describe_gap(const TreeModel& tree, const TreeChain& loop, int k) {
  const ChainGap& g = loop.gaps.at(static_cast<std::size_t>(k));
  auto joint = [&](int t) { return tree.joints[t].name; };
  auto link = [&](int l) { return tree.links[l].name; };
  auto carrier = [&](int t) { return t < 0 ? link(loop.ancestor) : link(tree.joints[t].child); };  // cf. end_a_carrier
  switch (g.kind) {
    case GapKind::EndA:
      if (loop.up.empty() || !loop.up.front())
        return "the mount of " + link(loop.a) + (g.joint2 >= 0 ? " (with the placement of " + joint(g.joint2) + ")" : "");
      return "the mount of " + link(loop.a) + " on " + carrier(loop.joints.front());
    case GapKind::Up: return "the placement of " + joint(g.joint) + " (inverse)";
    case GapKind::Junction: return "where " + joint(g.joint) + " meets " + joint(g.joint2) + " (the loop sees their product)";
    case GapKind::Down: return "the placement of " + joint(g.joint);
    case GapKind::EndB:
      if (loop.up.empty() || !loop.up.back()) return "the mount of " + link(loop.b) + " on " + carrier(loop.joints.back());
      return "the mount of " + link(loop.b) + " (with the placement of " + joint(g.joint) + ")";
  }
  return "";
}

std::vector<std::string> unseen_by_loop(const TreeModel& tree, const TreeChain& loop) {
  std::vector<std::string> out;
  for (int t : loop.shared) {
    out.push_back(tree.joints[t].name + " (and its placement): it is above " + tree.links[loop.ancestor].name +
                  ", the common ancestor of the loop's two ends, so it moves both ends together and the loop does not see it");
  }
  const std::size_t on_way = joints_up(tree, loop.a, loop.ancestor).size() + joints_up(tree, loop.b, loop.ancestor).size();
  const std::size_t above = tree.ancestry(loop.ancestor).size() - 1;
  const std::size_t others = tree.joints.size() - on_way - above;
  if (others > 0)
    out.push_back(std::to_string(others) + " joints on other branches of the tree: the loop's way does not pass them");
  return out;
}

std::string loop_summary(const TreeModel& tree, const TreeChain& loop) {
  std::string out = "The loop: " + describe_way(tree, loop) + "\nWhat it does not see:\n";
  for (const std::string& s : unseen_by_loop(tree, loop)) out += "  " + s + "\n";
  out += "Its error frames in the tree:\n";
  for (int k = 0; k <= loop.chain.dof(); ++k) out += "  E_" + std::to_string(k) + "  " + describe_gap(tree, loop, k) + "\n";
  return out;
}

std::string describe_way(const TreeModel& tree, const TreeChain& loop) {
  const std::vector<int> up = joints_up(tree, loop.a, loop.ancestor);
  std::vector<int> down = joints_up(tree, loop.b, loop.ancestor);
  std::reverse(down.begin(), down.end());
  const std::string& a = tree.links[loop.a].name;
  const std::string& top = tree.links[loop.ancestor].name;
  const std::string& b = tree.links[loop.b].name;
  if (up.empty()) return a + " down to " + b + " (" + joint_names(tree, down) + ")";
  if (down.empty()) return a + " up to " + b + " (" + joint_names(tree, up) + ")";
  return a + " up to " + top + " (" + joint_names(tree, up) + "), down to " + b + " (" + joint_names(tree, down) + ")";
}

}  // namespace kinegen
