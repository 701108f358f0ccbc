// Filling a page's Scene from kinegen's components: the CLI (kinegen view), the
// calibration report and the demo's report build theirs with these.
#pragma once

#include "kinegen/ik/ik.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/robot.hpp"
#include "kinegen/view/page.hpp"

namespace kinegen::view {

// The scene of the robot file's arm: its file's name, zero moved into the
// limits as the first configuration, and its URDF visual meshes that can be
// read (STL, COLLADA; 64 MiB together); each one that cannot is named in the notes.
Scene scene_of(const ChainModel& nominal);

// The scene of a loop through a tree (nominal: the loop's chain), the tree
// drawn around it: the loop's joints at q (its first configuration), every
// other moving joint at zero moved into its limits.
Scene loop_scene_of(const TreeModel& tree, const TreeChain& loop, const Eigen::VectorXd& q);

// The calibrated arm (`calibrated`: the nominal arm with `eps` folded in), its
// identified errors, and the parameters the identification model eliminates,
// with their reasons (for pose measurements when an identified error is one
// position measurements cannot identify, else for position measurements).
void set_calibration(Scene& scene, const ChainModel& calibrated, const Eigen::VectorXd& eps);
// The same from the identified errors and joint terms alone (the nominal arm with them folded in).
void set_calibration(Scene& scene, const Eigen::VectorXd& eps, const JointTerms& terms);

// Every IK solution of `target` on `arm` (the nominal robot with the
// calibration's joint terms; refined for `eps` when it is not zero), as
// `kinegen ik` finds them, the chooser's pick marked, from scene.q.
void set_target(Scene& scene, const Robot& arm, const Eigen::VectorXd& eps, const Eigen::Isometry3d& target);

// A solved target: `result`'s solutions, `chosen` (an index or -1) marked.
void set_solutions(Scene& scene, const Eigen::Isometry3d& target, const IkResult& result, int chosen);

// Measured tool positions (in the robot's base frame) with where the nominal
// arm and, after set_calibration, the calibrated arm (with its joint terms)
// put the tool; `source` names them in the notes.
void add_points(Scene& scene, const Measurements& m, const Robot& nominal, const std::string& source);

// What `kinegen view` says of the page it wrote at `path` (`bytes` long): the arm, its joints, whether the
// calibrated arm, IK solutions and measured points are drawn, then the scene's notes, one a line.
std::string scene_summary(const Scene& scene, const std::string& path, std::size_t bytes);

}  // namespace kinegen::view
