// The nominal structure of a calibrated arm, for closed-form IK (docs/ik.md,
// "Calibrated arms"): a calibration breaks the exact structure a closed form
// needs (axes that met no longer meet), so generated ik() and the run-time
// solvers take the closed form of the chain the file was calibrated from, and
// polish its candidates on the calibrated chain (codegen/calibrated_ik.hpp).
#pragma once

#include <string>

#include "kinegen/core/chain_model.hpp"

namespace kinegen {

struct NominalStructure {
  // The chain the closed form is derived on: the arm itself, or, when the
  // calibration broke a structure its nominal chain (without_errors) has, the
  // nominal chain with every error parameter that keeps the structure (the
  // base's and the tool's, lengths, rotations about the axes...: only those
  // that break it are left out).
  ChainModel model;
  bool calibrated = false;  // the closed form's candidates are polished on the arm
  // The arm's largest pose distance from `model` at configurations within the
  // limits (position in reaches or rotation in rad, the larger): how much of
  // the calibration breaks the structure. The margins of calibrated_ik.hpp scale with it.
  double distance = 0;
  double nominal_distance = 0;  // the same from the file's nominal chain (without_errors)
  std::string structure;        // the nominal closed form ("spherical wrist", ...), when calibrated
};

// For a 6-joint calibrated file (errors folded into the chain) whose nominal
// chain has a spherical wrist or three parallel axes that the calibrated one
// lacks: the nominal chain with the errors that keep that structure. Otherwise
// the arm itself, not calibrated.
NominalStructure nominal_structure(const ChainModel& arm);

// The largest pose distance of two chains of one arm (same joints) at
// `samples` configurations within the limits (a fixed seed): position in
// reaches of `a` or rotation in rad, the larger.
double pose_distance(const ChainModel& a, const ChainModel& b, int samples = 256);

}  // namespace kinegen
