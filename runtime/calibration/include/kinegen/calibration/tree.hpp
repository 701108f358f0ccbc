// Several chains of one tree calibrated together (docs/trees.md): one
// instrument sees points on several links in one frame (motion capture, a
// tracker with several reflectors), or the tools of several branches are held
// at shared fixed points of unknown position. Each chain is a way through the
// same tree (core/tree_model.hpp: tree_chain) from one base link; an error
// frame several chains have (the placement of a joint they share) is one
// unknown, identified once, and every other frame (a branch's own joints, each
// chain's end: the point on its link) is its chain's own.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/core/tree_model.hpp"

namespace kinegen {

// Rows measured through one chain.
struct ChainRows {
  std::size_t chain = 0;  // index into the chains
  // Positions (or poses) of the chain's tool (the point on its last link), in
  // the base link's frame (TreeFrame::World) or the instrument's (Sensor);
  // with TreeFrame::FixedPoints only the joint values count.
  Measurements rows;
  int point = -1;  // TreeFrame::FixedPoints: the fixed point the rows hold the chain's tool at
};

// Where instrument rows are measured: in the chains' base link frame, or in
// the instrument's own frame, one rigid frame for every chain, identified; or
// no instrument: the rows hold tools at fixed points of unknown position,
// several chains at one point (two hands at one socket), identified with them.
enum class TreeFrame { World, Sensor, FixedPoints };

// One unknown error parameter of the tree.
struct TreeUnknown {
  std::string name;                 // "eps_x" ... "eps_s" of its frame
  std::string frame;                // what its frame is in the tree (describe_gap), e.g. "the placement of right_arm_3_joint"
  std::vector<std::size_t> chains;  // the chains that have it
  bool kept = false;
  std::string why;  // eliminated: the reason
  double value = 0, stddev = 0;
};

struct TreeCalibration {
  std::vector<TreeUnknown> unknowns;                                    // every frame of every chain, shared frames once
  std::vector<Eigen::VectorXd> errors;                                  // each chain's errors, 6(n+1), from the unknowns
  Eigen::Isometry3d world_from_sensor = Eigen::Isometry3d::Identity();  // TreeFrame::Sensor
  // Its standard deviations, as SensorFrame's (rotation vector x, y, z (rad), then translation x, y, z).
  Eigen::Matrix<double, 6, 1> frame_stddev = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Eigen::Vector3d> points;        // TreeFrame::FixedPoints: each point in the base link's frame
  std::vector<Eigen::Vector3d> point_stddev;  // and its standard deviations (the solve's covariance)
  // Position RMS of each ChainRows (length unit): against the instrument, or
  // the tools' spread about their point.
  std::vector<double> rms_before, rms_after;
  std::vector<std::vector<double>> residuals_before, residuals_after;  // each ChainRows' rows' distances
  // Of the kept unknowns (in order), then the frame's six or each point's three parameters.
  Eigen::MatrixXd covariance;
  double sigma = 0;
  int iterations = 0;
  Termination termination = Termination::Converged;
  std::string termination_message;
  // Prior::Relevance: as CalibrationResult's (the names of the unknowns held
  // at nominal: eps_<component><u / 6> for unknown u).
  Prior prior = Prior::None;
  std::size_t prior_parameters = 0;
  double effective_parameters = 0;
  std::vector<std::string> held_by_prior;
};

// Identifies the chains' errors together (Levenberg-Marquardt without a
// robust loss; the relevance prior if asked; no joint terms). Every chain
// starts at the same base link. With fixed points, which unknowns the
// contacts determine is decided on the contacts themselves (random
// configurations do not hold tools at points). Throws std::invalid_argument
// for options that do not validate, chains of other bases, a rows entry naming
// no chain or (fixed points) no point, too few equations, and rows that leave
// kept unknowns unexcited (named).
TreeCalibration calibrate_chains(const TreeModel& tree, const std::vector<TreeChain>& chains, const std::vector<ChainRows>& rows,
                                 TreeFrame frame, const CalibrationOptions& options);

}  // namespace kinegen
