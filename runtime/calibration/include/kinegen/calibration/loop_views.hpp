// What a camera on one link of a tree sees of a target on another (a loop
// A:B, docs/trees.md: Planning): the target in the camera's field of view, in
// focus, facing it, and the whole tree free of self-collision by a bounding
// test of its links. Planning (loop_planning.hpp) and simulation draw only
// postures these accept.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "kinegen/core/tree_model.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// A camera's limits. The camera's frame is link A's (the optical convention: z
// forward, x right, y down in the image); the target is link B's origin.
struct ViewLimits {
  // Full angles of view (rad): a pyramid `horizontal` (about y, across x) by
  // `vertical` (about x, across y); a cone of full angle `horizontal` when `cone`.
  double horizontal = 60 * M_PI / 180, vertical = 45 * M_PI / 180;
  bool cone = false;
  double near = 0.3, far = 1.5;  // the focus range: the target's depth (z) in the camera's frame (the loop's length unit)
  // The largest angle between the target's normal and its line of sight to the camera (rad).
  double facing = 60 * M_PI / 180;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // the target's seen face, in link B's frame
  // The smallest distance between the bones of two links the collision test
  // checks (each link a capsule of radius clearance / 2 around its bones); 0: no test.
  double clearance = 0.1;

  // "" or what is wrong, naming the field and saying expected vs given
  // (angles said in degrees): an angle of view not strictly between 0 and 180
  // degrees, near not below far or negative, facing not in (0, 180], a
  // normal of zero length, a clearance that is negative; any value not finite.
  std::string problem() const;
};

// Why a posture is refused, in the order they are tested; Unreached: no
// posture inside the joint limits places the target at a drawn pose (draw_seen).
enum class ViewRefusal { None, Unreached, OutOfView, OutOfRange, NotFacing, Collision };
// "seen", "out of reach", "out of view", "out of range", "not facing", "collision"
const char* to_string(ViewRefusal refusal);

// A bounding test of a tree's links against each other. Links joined by a
// joint that does not move (fixed, or a kind no loop passes: they sit at their
// origin) are one body. A body's bones are the segments from each of its links'
// frame to the frames of that link's child joints (a link without children: its
// frame's point). Two bodies are tested unless one moving joint joins them, or
// their bones are closer than the clearance at every one of kAlwaysSamples
// random postures of the tree (a fixed sequence, uniform inside the limits):
// they touch by construction (the links around a wrist's intersecting axes).
class TreeCollision {
 public:
  static constexpr int kAlwaysSamples = 100;
  TreeCollision(const TreeModel& tree, double clearance);
  // The first two links (indices) of tested bodies whose bones are closer than
  // the clearance, for the links' poses (link_poses), or nothing.
  std::optional<std::pair<int, int>> collision(const std::vector<Eigen::Isometry3d>& poses) const;
  // Pairs that no joint of `moving` (tree joint indices) moves relative to
  // each other keep the distance they have at `poses` (the links' poses at
  // rest): they leave the test. Returns the first two links of such pairs
  // that collide there, or nothing.
  std::optional<std::pair<int, int>> settle(const TreeModel& tree, const std::vector<int>& moving,
                                            const std::vector<Eigen::Isometry3d>& poses);
  std::size_t tested_pairs() const { return pairs_.size(); }
  std::size_t untested_pairs() const { return untested_; }  // neither adjacent nor the same body: touching by construction

 private:
  struct Bone {
    int link;
    Eigen::Vector3d from, to;  // in the link's frame
  };
  std::optional<std::pair<int, int>> touching(int a, int b, const std::vector<Eigen::Isometry3d>& poses) const;
  double clearance_;
  std::vector<std::vector<Bone>> bodies_;
  std::vector<std::pair<int, int>> pairs_;
  std::size_t untested_ = 0;
};

// The tree's values at rest: every moving joint at `held` (by name), else at 0
// when its limits hold 0, else at the middle of its range. Throws
// std::invalid_argument for a held name that is not a moving joint of the
// tree, or a value outside that joint's limits.
Eigen::VectorXd rest_posture(const TreeModel& tree, const std::map<std::string, double>& held);

// How many draws each limit refused, and how many were seen.
struct ViewCounts {
  std::size_t drawn = 0, seen = 0, unreached = 0, out_of_view = 0, out_of_range = 0, not_facing = 0, collision = 0;
  void add(ViewRefusal refusal);
  ViewCounts& operator+=(const ViewCounts& other);
  std::size_t refused() const { return drawn - seen; }
  // "1200 of 5000 draws seen; refused: 3000 out of reach, 500 out of view, 0 out of range, 0 not facing, 100 in collision".
  std::string summary() const;
};

// A camera on link A of a loop looking at the target on link B, the rest of
// the tree at `rest`; built once (the loop's numeric robot and the collision
// test), then asked about any number of postures. Keeps references to tree
// and loop: they must outlive it.
class LoopView {
 public:
  // Throws std::invalid_argument for limits with a problem(), a rest posture
  // of the wrong size, and one where two links the loop's joints do not move
  // relative to each other collide (named: the joints off the way need other values).
  LoopView(const TreeModel& tree, const TreeChain& loop, const ViewLimits& limits, const Eigen::VectorXd& rest);
  // The loop's joint values q (its chain's order): the nominal target seen
  // (ViewRefusal::None), or the first limit it breaks.
  ViewRefusal check(const Eigen::VectorXd& q) const;
  // The limits of view, range and facing alone, for the target's pose in the camera's frame.
  ViewRefusal sees(const Eigen::Isometry3d& target_in_camera) const;
  // A random point the limits of view and range accept, near `from` (in the
  // camera's frame): `from` moved into the view shrunk about its middle by a
  // random factor (its depth into the range, then its direction into the
  // angles); for a point behind the camera, anywhere in that view.
  Eigen::Vector3d point_in_view(const Eigen::Vector3d& from, std::mt19937_64& rng) const;
  // The nominal loop's pose of the target in the camera's frame at q.
  Eigen::Isometry3d target(const Eigen::VectorXd& q) const { return robot_->fk(q); }
  const Robot& robot() const { return *robot_; }
  // The tree's values: `rest`, the loop's joints at q.
  Eigen::VectorXd posture(const Eigen::VectorXd& q) const;
  const TreeModel& tree() const { return tree_; }
  const TreeChain& loop() const { return loop_; }
  const ViewLimits& limits() const { return limits_; }
  const Eigen::VectorXd& rest() const { return rest_; }
  const TreeCollision& collision() const { return collision_; }

 private:
  const TreeModel& tree_;
  const TreeChain& loop_;
  ViewLimits limits_;
  Eigen::VectorXd rest_;
  std::unique_ptr<Robot> robot_;
  TreeCollision collision_;
};

// `count` random postures of the loop that `view` accepts, from at most
// `max_draws` draws (stopping at `count`); uniform configurations alone seldom
// show a camera its target. A draw aims a random configuration at the
// camera: damped least squares inside the joint limits moves the target to a
// point in view near where it was (point_in_view) and turns its normal into a
// random fraction of the facing angle (its turn about the normal free), then
// LoopView::check decides (the collision test). `counts` adds what was drawn
// and refused. Throws std::invalid_argument, with the counts by limit, when
// fewer than `at_least` (default: count) are seen.
std::vector<Eigen::VectorXd> draw_seen(const LoopView& view, int count, std::mt19937_64& rng, std::size_t max_draws,
                                       ViewCounts* counts = nullptr, int at_least = -1);

}  // namespace kinegen
