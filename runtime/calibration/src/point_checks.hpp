// The judgement of a fixed-point calibration (internal to the calibration
// component, docs/fixed-points.md): the data against the nominal arm before
// the fit, and the fit against the nominal arm and its own statistics after.
// Every refusal is std::invalid_argument saying what was expected and given.
#pragma once

#include <vector>

#include "kinegen/calibration/fixed_points.hpp"

namespace kinegen::calibration_detail {

// Far outside: more than this many times the scale the data give (the nominal
// arm's spread at the points, or what the contacts determine a distance to).
inline constexpr double kPointsFarOutside = 5;

// Before the fit, with the nominal arm's evaluation of the contacts: a known
// distance out of scale with the arm (longer than twice its reach, or farther
// than kPointsFarOutside times the nominal spread at its two points from the
// distance the nominal arm puts between them).
void check_against_nominal(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                           const PointEvaluation& nominal);

// After it: a robot file that does not fit the contacts at all (the errors
// that explain them act far from linearly: more than 1/kPointsFarOutside of
// their effect is beyond first order, errors of the arm's own size); then, on
// the calibrated arm's own prediction of the points (the mean of each point's
// rows, as `validate` reads them back): a fit whose spread is
// worse than the nominal arm's, a known distance it misses by more than the
// nominal arm does or by more than kPointsFarOutside times what the contacts
// determine it to, and two points it moved apart or together by more than
// kPointsFarOutside times the nominal spread at them (an arm rescaled or
// folded by distances that disagree with each other).
void check_point_fit(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                     const PointEvaluation& nominal, const PointCalibration& fit);

}  // namespace kinegen::calibration_detail
