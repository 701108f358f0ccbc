#include "kinegen/calibration/loop_views.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>

#include "kinegen/codegen/enum_words.hpp"

namespace kinegen {

namespace {

constexpr double kDegree = M_PI / 180;

// The distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time
// Collision Detection, 5.1.9: the closest points by clamped parameters).
double segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double tiny = 1e-18;
  double s = 0, t = 0;
  if (a <= tiny && e <= tiny) return r.norm();
  if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > tiny ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// The body of each link: links joined by joints that do not move share one.
std::vector<int> body_of_links(const TreeModel& tree) {
  std::vector<int> root(tree.links.size());
  std::iota(root.begin(), root.end(), 0);
  const std::function<int(int)> find = [&](int l) { return root[l] == l ? l : root[l] = find(root[l]); };
  for (const TreeJoint& j : tree.joints) {
    if (!j.moves()) root[find(j.child)] = find(j.parent);
  }
  std::vector<int> body(tree.links.size(), -1), index(tree.links.size(), -1);
  int bodies = 0;
  for (std::size_t l = 0; l < tree.links.size(); ++l) {
    const int r = find(static_cast<int>(l));
    if (index[r] < 0) index[r] = bodies++;
    body[l] = index[r];
  }
  return body;
}

bool finite(double v) { return std::isfinite(v); }

// Moves q (damped least squares, inside the joint limits) until the target
// is at `point` in the camera's frame (within 1e-3 of the loop's reach) with
// its normal within `facing` of its line of sight; false when it stalls (the
// squared error not halved in 6 steps: a point out of reach, a limit in the way).
bool aim(const LoopView& view, const Eigen::Vector3d& point, double facing, Eigen::VectorXd& q) {
  const Robot& robot = view.robot();
  const ChainModel& model = view.loop().chain;
  const double reach = model.reach();
  // The scaled error: position over the reach, then the turn that brings the normal into the cone.
  auto error = [&](const Eigen::VectorXd& at, Eigen::Vector3d* normal) {
    const Eigen::Isometry3d T = robot.fk(at);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = (point - T.translation()) / reach;
    *normal = T.linear() * view.limits().normal;
    const Eigen::Vector3d sight = -T.translation().normalized(), axis = normal->cross(sight);
    const double angle = std::atan2(axis.norm(), normal->dot(sight));
    e.tail<3>() =
        angle > facing && axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized() * (angle - facing)) : Eigen::Vector3d::Zero();
    return e;
  };
  Eigen::Vector3d normal;
  Eigen::Matrix<double, 6, 1> e = error(q, &normal);
  double lambda = 1e-2;
  constexpr int kSteps = 40, kWindow = 6;
  double last[kWindow];
  for (int it = 0; it < kSteps; ++it) {
    if (e.head<3>().norm() < 1e-3 && e.tail<3>().norm() == 0) return true;
    if (it >= kWindow && e.squaredNorm() > 0.5 * last[it % kWindow]) return false;
    last[it % kWindow] = e.squaredNorm();
    Eigen::MatrixXd J = robot.jacobian(q);  // position rows, then rotation rows, in the camera's frame
    J.topRows(3) /= reach;
    // The turn about the normal is free: only the normal's direction is asked for.
    J.bottomRows(3) = (Eigen::Matrix3d::Identity() - normal * normal.transpose()) * J.bottomRows(3);
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd step =
        (H + lambda * Eigen::MatrixXd(H.diagonal().asDiagonal()) + 1e-9 * Eigen::MatrixXd::Identity(H.rows(), H.cols()))
            .ldlt()
            .solve(J.transpose() * e);
    Eigen::VectorXd trial = q + step;
    for (int i = 0; i < model.dof(); ++i) trial[i] = std::clamp(trial[i], model.joints[i].lower, model.joints[i].upper);
    Eigen::Vector3d trial_normal;
    const Eigen::Matrix<double, 6, 1> e_trial = error(trial, &trial_normal);
    if (e_trial.squaredNorm() < e.squaredNorm()) {
      q = trial, e = e_trial, normal = trial_normal;
      lambda = std::max(lambda / 3, 1e-7);
    } else {
      lambda *= 4;
    }
  }
  return e.head<3>().norm() < 1e-3 && e.tail<3>().norm() == 0;
}

}  // namespace

std::string ViewLimits::problem() const {
  auto angle = [](const char* what, double value) -> std::string {
    if (finite(value) && value > 0 && value < M_PI) return "";
    return fmt::format("{}: expected an angle strictly between 0 and 180 degrees, given {:g}", what, value / kDegree);
  };
  if (std::string p = angle(cone ? "the cone's angle of view" : "the horizontal angle of view", horizontal); !p.empty()) return p;
  if (!cone) {
    if (std::string p = angle("the vertical angle of view", vertical); !p.empty()) return p;
  }
  if (!finite(near) || !finite(far) || near < 0 || near >= far) {
    return fmt::format("the range: expected 0 <= near < far, given near {:g}, far {:g}", near, far);
  }
  if (!finite(facing) || facing <= 0 || facing > M_PI) {
    return fmt::format("the facing angle: expected more than 0 and at most 180 degrees, given {:g}", facing / kDegree);
  }
  if (!normal.allFinite() || normal.norm() < 1e-9) return "the target's normal: expected a non-zero vector";
  if (!finite(clearance) || clearance < 0) return fmt::format("the clearance: expected 0 or more, given {:g}", clearance);
  return "";
}

namespace {

constexpr EnumWords<ViewRefusal, 6> kViewRefusals = {{{ViewRefusal::None, "seen"},
                                                      {ViewRefusal::Unreached, "out of reach"},
                                                      {ViewRefusal::OutOfView, "out of view"},
                                                      {ViewRefusal::OutOfRange, "out of range"},
                                                      {ViewRefusal::NotFacing, "not facing"},
                                                      {ViewRefusal::Collision, "collision"}}};

}  // namespace

const char* to_string(ViewRefusal refusal) { return word_of(kViewRefusals, refusal); }

TreeCollision::TreeCollision(const TreeModel& tree, double clearance) : clearance_(clearance) {
  const std::vector<int> body = body_of_links(tree);
  const int bodies = body.empty() ? 0 : *std::max_element(body.begin(), body.end()) + 1;
  bodies_.resize(bodies);
  std::vector<std::vector<char>> adjacent(bodies, std::vector<char>(bodies, 0));
  std::vector<bool> has_child(tree.links.size(), false);
  for (const TreeJoint& j : tree.joints) {
    bodies_[body[j.parent]].push_back({j.parent, Eigen::Vector3d::Zero(), j.origin.translation()});
    has_child[j.parent] = true;
    if (j.moves()) adjacent[body[j.parent]][body[j.child]] = adjacent[body[j.child]][body[j.parent]] = 1;
  }
  for (std::size_t l = 0; l < tree.links.size(); ++l) {
    if (!has_child[l]) bodies_[body[l]].push_back({static_cast<int>(l), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  }
  if (clearance_ <= 0) return;
  std::vector<std::pair<int, int>> always;
  for (int a = 0; a < bodies; ++a) {
    for (int b = a + 1; b < bodies; ++b) {
      if (!adjacent[a][b]) always.emplace_back(a, b);
    }
  }
  std::mt19937_64 rng(1);
  for (int sample = 0; sample < kAlwaysSamples && !always.empty(); ++sample) {
    Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<int>(tree.joints.size()));
    for (std::size_t t = 0; t < tree.joints.size(); ++t) {
      const TreeJoint& j = tree.joints[t];
      if (j.moves()) values[static_cast<int>(t)] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    const std::vector<Eigen::Isometry3d> poses = link_poses(tree, values);
    for (std::size_t k = 0; k < always.size();) {  // apart once: tested
      if (touching(always[k].first, always[k].second, poses)) {
        ++k;
        continue;
      }
      pairs_.push_back(always[k]);
      always.erase(always.begin() + static_cast<long>(k));
    }
  }
  untested_ = always.size();
  std::sort(pairs_.begin(), pairs_.end());
}

std::optional<std::pair<int, int>> TreeCollision::touching(int a, int b, const std::vector<Eigen::Isometry3d>& poses) const {
  for (const Bone& x : bodies_[a]) {
    const Eigen::Vector3d xa = poses[x.link] * x.from, xb = poses[x.link] * x.to;
    for (const Bone& y : bodies_[b]) {
      if (segment_distance(xa, xb, poses[y.link] * y.from, poses[y.link] * y.to) < clearance_) return std::pair{x.link, y.link};
    }
  }
  return std::nullopt;
}

std::optional<std::pair<int, int>> TreeCollision::settle(const TreeModel& tree, const std::vector<int>& moving,
                                                         const std::vector<Eigen::Isometry3d>& poses) {
  auto moved = [&](int a, int b) {  // a joint of `moving` on the way between a link of each body
    const int la = bodies_[a].front().link, lb = bodies_[b].front().link, top = tree.common_ancestor(la, lb);
    for (int l : {la, lb}) {
      for (; l != top; l = tree.joints[tree.links[l].parent_joint].parent) {
        if (std::find(moving.begin(), moving.end(), tree.links[l].parent_joint) != moving.end()) return true;
      }
    }
    return false;
  };
  std::optional<std::pair<int, int>> hit;
  std::vector<std::pair<int, int>> kept;
  for (const auto& [a, b] : pairs_) {
    if (moved(a, b)) {
      kept.emplace_back(a, b);
    } else if (!hit) {
      hit = touching(a, b, poses);
    }
  }
  pairs_ = kept;
  return hit;
}

std::optional<std::pair<int, int>> TreeCollision::collision(const std::vector<Eigen::Isometry3d>& poses) const {
  for (const auto& [a, b] : pairs_) {
    if (auto links = touching(a, b, poses)) return links;
  }
  return std::nullopt;
}

Eigen::VectorXd rest_posture(const TreeModel& tree, const std::map<std::string, double>& held) {
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(static_cast<int>(tree.joints.size()));
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    const TreeJoint& j = tree.joints[t];
    if (j.moves() && !(j.lower <= 0 && 0 <= j.upper)) rest[static_cast<int>(t)] = 0.5 * (j.lower + j.upper);
  }
  for (const auto& [name, value] : held) {
    const int t = tree.joint(name);
    if (t < 0 || !tree.joints[t].moves()) {
      throw std::invalid_argument("--joint " + name + ": " + (t < 0 ? "not a joint of " : "not a moving joint of ") +
                                  tree.robot_name);
    }
    const TreeJoint& j = tree.joints[t];
    if (!(value >= j.lower && value <= j.upper)) {
      throw std::invalid_argument(
          fmt::format("--joint {}={:g}: outside the joint's limits [{:g}, {:g}]", name, value, j.lower, j.upper));
    }
    rest[t] = value;
  }
  return rest;
}

void ViewCounts::add(ViewRefusal refusal) {
  ++drawn;
  switch (refusal) {
    case ViewRefusal::None: ++seen; break;
    case ViewRefusal::Unreached: ++unreached; break;
    case ViewRefusal::OutOfView: ++out_of_view; break;
    case ViewRefusal::OutOfRange: ++out_of_range; break;
    case ViewRefusal::NotFacing: ++not_facing; break;
    case ViewRefusal::Collision: ++collision; break;
  }
}

ViewCounts& ViewCounts::operator+=(const ViewCounts& o) {
  drawn += o.drawn, seen += o.seen, unreached += o.unreached, out_of_view += o.out_of_view;
  out_of_range += o.out_of_range, not_facing += o.not_facing, collision += o.collision;
  return *this;
}

std::string ViewCounts::summary() const {
  return fmt::format(
      "{} of {} draws seen; refused: {} out of reach, {} out of view, {} out of range, {} not facing, {} in collision", seen,
      drawn, unreached, out_of_view, out_of_range, not_facing, collision);
}

LoopView::LoopView(const TreeModel& tree, const TreeChain& loop, const ViewLimits& limits, const Eigen::VectorXd& rest)
    : tree_(tree), loop_(loop), limits_(limits), rest_(rest), robot_(numeric_robot(loop.chain)), collision_(tree, limits.clearance) {
  if (const std::string p = limits.problem(); !p.empty()) throw std::invalid_argument(p);
  if (rest.size() != static_cast<int>(tree.joints.size())) {
    throw std::invalid_argument(
        fmt::format("a rest posture has one value per joint of the tree ({}), given {}", tree.joints.size(), rest.size()));
  }
  limits_.normal.normalize();
  if (limits.clearance <= 0) return;
  if (const auto hit = collision_.settle(tree, loop.joints, link_poses(tree, rest))) {
    throw std::invalid_argument(fmt::format(
        "at rest, {} and {} are closer than the clearance ({:g} m) whatever the loop's joints do: give the joints off the "
        "loop's way other values (--joint NAME=VALUE), or a smaller clearance",
        tree.links[hit->first].name, tree.links[hit->second].name, limits.clearance));
  }
}

Eigen::VectorXd LoopView::posture(const Eigen::VectorXd& q) const {
  Eigen::VectorXd values = rest_;
  for (std::size_t k = 0; k < loop_.joints.size(); ++k) values[loop_.joints[k]] = q[static_cast<int>(k)];
  return values;
}

ViewRefusal LoopView::sees(const Eigen::Isometry3d& target_in_camera) const {
  const Eigen::Vector3d p = target_in_camera.translation();
  if (!(p.z() > 0)) return ViewRefusal::OutOfView;
  const bool inside = limits_.cone ? std::atan2(p.head<2>().norm(), p.z()) <= limits_.horizontal / 2
                                   : std::atan2(std::abs(p.x()), p.z()) <= limits_.horizontal / 2 &&
                                         std::atan2(std::abs(p.y()), p.z()) <= limits_.vertical / 2;
  if (!inside) return ViewRefusal::OutOfView;
  if (p.z() < limits_.near || p.z() > limits_.far) return ViewRefusal::OutOfRange;
  const Eigen::Vector3d normal = target_in_camera.linear() * limits_.normal;
  const double cosine = std::clamp(normal.dot(-p.normalized()), -1.0, 1.0);
  if (std::acos(cosine) > limits_.facing) return ViewRefusal::NotFacing;
  return ViewRefusal::None;
}

Eigen::Vector3d LoopView::point_in_view(const Eigen::Vector3d& from, std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> unit(0, 1);
  const ViewLimits& v = limits_;
  const double u = 0.2 + 0.8 * unit(rng), margin = 0.5 * (1 - u) * (v.far - v.near);  // the view's shrink factor
  const Eigen::Vector3d direction =
      from.z() > 1e-9 ? Eigen::Vector3d(from / from.z()) : Eigen::Vector3d(2 * unit(rng) - 1, 2 * unit(rng) - 1, 1);
  const double depth =
      std::clamp(from.z() > 1e-9 ? from.z() : v.near + unit(rng) * (v.far - v.near), v.near + margin, v.far - margin);
  Eigen::Vector2d side = direction.head<2>();
  if (v.cone) {
    const double t = std::tan(u * v.horizontal / 2);
    if (side.norm() > t) side *= t / side.norm();
  } else {
    const double tx = std::tan(u * v.horizontal / 2), ty = std::tan(u * v.vertical / 2);
    side = Eigen::Vector2d(std::clamp(side.x(), -tx, tx), std::clamp(side.y(), -ty, ty));
  }
  return Eigen::Vector3d(side.x(), side.y(), 1) * depth;
}

ViewRefusal LoopView::check(const Eigen::VectorXd& q) const {
  const ViewRefusal seen = sees(robot_->fk(q));
  if (seen != ViewRefusal::None || limits_.clearance <= 0) return seen;
  return collision_.collision(link_poses(tree_, posture(q))) ? ViewRefusal::Collision : ViewRefusal::None;
}

std::vector<Eigen::VectorXd> draw_seen(const LoopView& view, int count, std::mt19937_64& rng, std::size_t max_draws,
                                       ViewCounts* counts, int at_least) {
  ViewCounts c;
  std::vector<Eigen::VectorXd> seen;
  std::uniform_real_distribution<double> unit(0, 1);
  while (static_cast<int>(seen.size()) < count && c.drawn < max_draws) {
    Eigen::VectorXd q = random_configuration(view.loop().chain, rng);
    const Eigen::Vector3d point = view.point_in_view(view.target(q).translation(), rng);
    if (!aim(view, point, (0.1 + 0.8 * unit(rng)) * view.limits().facing, q)) {
      c.add(ViewRefusal::Unreached);
      continue;
    }
    const ViewRefusal refusal = view.check(q);
    c.add(refusal);
    if (refusal == ViewRefusal::None) seen.push_back(std::move(q));
  }
  if (counts) *counts += c;
  if (at_least < 0) at_least = count;
  if (static_cast<int>(seen.size()) < at_least) {
    const TreeModel& tree = view.tree();
    throw std::invalid_argument(fmt::format(
        "only {} of {} random postures keep {} in view of {} within the limits ({}), fewer than the {} asked for: widen the "
        "angle of view, the range or the facing angle, lower the clearance, or ask for fewer",
        c.seen, c.drawn, tree.links[view.loop().b].name, tree.links[view.loop().a].name, c.summary(), at_least));
  }
  return seen;
}

}  // namespace kinegen
