// Symbolic derivation of a robot's analytic inverse kinematics (spherical
// wrist, Pieper's reduction) into straight-line blocks that the ik() template
// strings together. The structure comes from kinegen::find_spherical_wrist, the
// same analysis the run-time solver uses; here every constant of it is folded
// exactly into the expressions.
#pragma once

#include <Eigen/Core>
#include <string>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/generator/program.hpp"

namespace kinegen::gen {

// How joint 3's variable x (angle or travel, offset included) is found.
enum class Joint3Equation {
  Harmonic,   // ka cos x + kb sin x + kc = 0: two closed-form solutions
  HalfAngle,  // polynomial of degree <= 4 in u = tan(x / 2), coefficients e0..e4
  Travel,     // polynomial of degree <= 4 in v = x / kIkTravelScale (prismatic joint 3)
};

struct DerivedIk {
  bool available = false;
  // Decoupled (the seed's way, section 4.5): joint 2's axis is perpendicular to
  // joint 1's and joint 3 moves in the plane normal to joint 2's axis, so the
  // wrist centre's component along joint 2's axis is a constant d: joint 1 in
  // closed form (two solutions), then joints 2 and 3 as a planar arm
  // (|h(x)| = |g|: two more). Otherwise Pieper's general reduction below.
  bool decoupled = false;
  double shoulder_offset = 0;                               // d
  Eigen::Vector2d shoulder_axis = Eigen::Vector2d::Zero();  // joint 2's axis in frame 1: (cos beta, sin beta)
  // c1, s1, wx, wy, wz -> gx, gy, gg = |g|^2 (decoupled only).
  Program plane;
  std::string refusal;  // why there is no closed form, when not available
  Joint3Equation equation = Joint3Equation::Harmonic;
  int degree = 0;                                   // of the equation: 1 (Harmonic) or the polynomial's structural degree
  bool full_rank = true;                            // false: the shoulder leaves a line-circle intersection for joint 2
  Eigen::Vector2d along = Eigen::Vector2d::Zero();  // the line's direction when not full rank
  Eigen::Vector3d wrist_in_6 = Eigen::Vector3d::Zero();
  double travel_scale = 1;
  double offset[6] = {0, 0, 0, 0, 0, 0};
  // Inputs R(i, j), p[i] (the target) -> wx, wy, wz (wrist centre in joint 1's
  // frame), xa0..2 and xc0..2 (columns 0 and 2 of the target orientation in
  // joint 1's frame times A6^T).
  Program target;
  // rho = |w|^2, wz (decoupled: gg) -> ka, kb, kc or e0..e4 (normalized by the reach squared).
  Program equation_block;
  // c3, s3 (or x3), rho, wz -> hz and either gx, gy (full rank) or fx, fy, rest
  // (joint 2's g is f +- sqrt(rest) along); decoupled: c3, s3 (or x3) -> hx, hy.
  Program arm;
  // gx, gy, hz -> vx, vy (the wrist centre, before joint 1's motion).
  // hx, hy -> joint 2's angle is that of g minus that of h. Decoupled: wx, wy
  // -> ja, jb, jc: joint 1 from ja cos(theta1) + jb sin(theta1) = jc.
  Program shoulder;
  // c1, s1, c2, s2, c3, s3, xa*, xc* -> na0..2, nc0..2 (columns 0 and 2 of the
  // wrist rotation N) and wa, wb, wr: wa cos(theta4) + wb sin(theta4) = wr.
  Program wrist_axis;
  // c4, s4, nc* -> w5c, w5s: theta5 = atan2(w5s, w5c).
  Program wrist5;
  // c4, s4, c5, s5, na* -> k0, k1: theta6 = atan2(k1, k0).
  Program wrist6;
};

DerivedIk derive_ik(const ChainModel& model);

}  // namespace kinegen::gen
