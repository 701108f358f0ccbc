// Closed-form IK of a calibrated arm (docs/ik.md, "Calibrated arms"). A
// calibration moves every frame by a few tenths of a millimetre and milliradian,
// which breaks the exact structure a closed form needs: the wrist axes no longer
// meet, the parallel axes are no longer parallel. The generator keeps the
// closed form of the arm's nominal structure; its candidates are polished on
// the calibrated chain by the polish kernel (codegen/chain_polish.hpp: Newton
// steps with the chain's Jacobian, two or three to 1e-12 of the reach), and
// every solution is kept. Near a fold or a singular set of the nominal
// structure the calibrated arm may have other solutions than the nominal one
// (two merging solutions part, a singular family breaks into several), so the
// target goes to the exact method there, and wherever a candidate does not
// converge or two converge to one solution: the general 6R elimination on the
// calibrated chain (general_6r_ik.hpp). The result says which
// (AnalyticIkSolutions::exact_reason).
#pragma once

#include <cmath>
#include <optional>

#include "kinegen/codegen/analytic_ik.hpp"
#include "kinegen/codegen/axis_chain.hpp"
#include "kinegen/codegen/general_6r_ik.hpp"

namespace kinegen::ik_detail {

// Every solution of a calibrated arm reaches its target within kCalibratedAccept
// (relative to the reach, and in radians), whatever tolerance ik() was given:
// the polish aims at a tenth of it. The exact method's candidates get more steps.
// 10 steps, not 6: near a fold from the inside (two nominal solutions close
// together) Newton converges slowly, and a candidate 1e-10 of the reach away
// after 6 steps sent the target to the exact method (a fifth to a half of those
// sent because a candidate did not converge, on 10 000 targets per arm,
// docs/benchmarks.md); a candidate that does converge is a solution.
inline constexpr double kCalibratedTolerance = 1e-13, kCalibratedAccept = 1e-12;
inline constexpr int kCalibratedSteps = 10, kExactSteps = 12;

// The nominal decisions that the calibration can change, for an arm whose
// calibrated pose is within `distance` of the nominal one everywhere (reaches
// and radians, the header's kIkNominalDistance): a pair of solutions missed by
// less than kGapMargin x distance (the calibrated arm may have it), a singular
// set nearer than kRadiusMargin x sqrt(distance) (its families break into
// solutions that far from it). Margins measured on simulated calibrations
// and the real UR10's (docs/ik.md), with room: at 0.3 the real UR10 lost a
// pair of solutions on 1 of 10 000 targets (joint 5 at 0.0175 rad, where
// 0.3 x sqrt(distance) was 0.0169).
inline constexpr double kGapMargin = 2, kRadiusMargin = 0.5;

inline const char* near_decision(const DecisionMargins& m, double distance) {
  if (m.gap < kGapMargin * distance) return "the nominal structure just misses a pair of solutions the calibrated arm may have";
  if (m.radius < kRadiusMargin * std::sqrt(distance)) return "the target lies near a singular set of the nominal structure";
  return nullptr;
}

// The general 6R elimination of an all-revolute polish chain (nothing for a
// chain with a prismatic joint): its left side interpolated once.
inline std::optional<closed_form::General6R> general_6r_of(const polish::Chain& chain) {
  if (chain.prismatic) return std::nullopt;
  closed_form::General6R s;
  for (int k = 0; k <= polish::kJoints; ++k) {
    std::array<double, 12> rows;
    for (int i = 0; i < 12; ++i) rows[i] = chain.C[k][i];
    s.chain.C[k] = closed_form::transform(rows);
  }
  for (int k = 0; k < polish::kJoints; ++k) s.chain.offset[k] = chain.offset[k];
  s.chain.prepare();
  s.left = closed_form::general_6r_left(s.chain);
  return s;
}

// The exact method on the calibrated chain, its solutions polished to
// kCalibratedTolerance; `reason` says why it was needed. A chain with a
// prismatic joint, or a target where the elimination loses rank, returns no
// solution and `failure` (the caller's numeric search takes over).
template <class G>
typename G::IkSolutions exact_ik(const polish::Chain& chain, const Pose<double>& target, const char* reason) {
  static const std::optional<closed_form::General6R> general = general_6r_of(chain);
  typename G::IkSolutions out;
  out.exact_reason = reason;
  if (!general) {
    out.failure = "the calibrated arm has a prismatic joint: no general 6R elimination";
    return out;
  }
  const Eigen::Isometry3d fk = to_isometry(target);
  IkCandidates<polish::kJoints, closed_form::kGeneral6RMaxCandidates> candidates;
  auto add = [&](const closed_form::Candidate& k) { closed_form::add_candidate(general->chain, k, false, candidates); };
  const char* failure = nullptr;
  if (!closed_form::general_6r_solve(*general, closed_form::general_6r_right(general->chain, fk), fk, add, &failure)) {
    out.failure = failure;
    return out;
  }
  out = finish<G>(chain, candidates, target, kCalibratedTolerance, kExactSteps, kCalibratedAccept);
  out.exact_reason = reason;
  return out;
}

// After a calibrated arm's candidates were polished (kCalibratedTolerance,
// kCalibratedSteps) and `kept` distinct solutions kept from them: why the
// exact method must decide after all, or nullptr.
template <int Capacity>
const char* polished_verdict(const IkCandidates<polish::kJoints, Capacity>& c, int kept) {
  for (int k = 0; k < c.count; ++k) {
    if (c.p.steps[k] < 0) return "a candidate of the nominal structure did not converge on the calibrated arm";
  }
  if (kept != c.count) return "two candidates of the nominal structure converged to one solution";
  return nullptr;
}

// The exact method where the nominal structure cannot decide, and with it the
// nominal candidates that converged on the calibrated chain (c, polished), which
// the elimination can lose where the calibrated arm lies close to a special
// geometry (nearly parallel axes make its eigenproblem nearly singular).
template <class G, int Capacity>
typename G::IkSolutions exact_with_candidates(const polish::Chain& chain, const IkCandidates<G::kDof, Capacity>& c,
                                              const Pose<double>& target, const char* reason) {
  typename G::IkSolutions out = exact_ik<G>(chain, target, reason);
  if (!out.failure) merge_converged(c, joint_bounds<G>(), out, kCalibratedAccept);
  return out;
}

// The nominal structure's candidates polished on the calibrated chain, or the
// exact method where they cannot decide (above).
template <class G, int Capacity>
typename G::IkSolutions finish_calibrated(const polish::Chain& chain, IkCandidates<G::kDof, Capacity>& c,
                                          const Pose<double>& target, double distance) {
  const char* near = near_decision(c.margins, distance);
  polish_candidates(chain, c, target, kCalibratedTolerance, kCalibratedSteps);
  if (near) return exact_with_candidates<G>(chain, c, target, near);
  typename G::IkSolutions out;
  keep_polished(c, joint_bounds<G>(), out, kCalibratedAccept);
  if (const char* why = polished_verdict(c, out.count)) return exact_with_candidates<G>(chain, c, target, why);
  return out;
}

}  // namespace kinegen::ik_detail
