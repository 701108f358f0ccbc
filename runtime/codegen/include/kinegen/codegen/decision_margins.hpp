// How near a closed form's decisions came to changing its number of solutions
// for one target (harmonic_roots, real_roots, the singular branches): a
// calibrated arm's candidates come from its nominal structure, and near a fold
// or a singular set the calibrated arm may have other solutions than the
// nominal one (calibrated_ik.hpp decides by these).
#pragma once

#include <cmath>

namespace kinegen {

// The smallest of each kind over a target's decisions.
// Both are in units the calibration's pose distance compares with (the
// equation's value over its length scale: the reach, its square, or 1).
struct DecisionMargins {
  // How far a decision without solutions was from a double root (a pair of
  // solutions just missed): a cos x + b sin x + c = 0 with |c| > r = sqrt(a^2 +
  // b^2), (|c| - r) over the equation's scale; for a polynomial, its value at
  // an extremum that does not reach zero. (Two solutions about to merge need no
  // margin: both are polished, and their not converging or converging to one
  // solution sends the target to the exact method.)
  double gap = INFINITY;
  // A distance to a singular set of the structure (the wrist centre from joint
  // 1's axis over the reach, the sine of joint 5 at a wrist): solutions there
  // form families, which a calibration breaks into others.
  double radius = INFINITY;
  void note_gap(double g) { gap = g < gap ? g : gap; }
  void note_radius(double r) { radius = r < radius ? r : radius; }
};

}  // namespace kinegen
