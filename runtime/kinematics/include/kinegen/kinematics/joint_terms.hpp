// The non-geometric joint terms (core/chain_model.hpp, JointTerms) evaluated
// on a chain: joint compliance under gravity and first harmonics of the joint
// angles, as a basis whose coefficients enter linearly.
//
// Compliance: the deflection of joint i is compliance_i * tau_i(q), where
// tau_i is the gravity torque about joint i's axis of unit masses lumped at
// every later link frame's origin and at the tool point (gravity along -z of
// the world frame): tau_i = sum_p (z_i x (p - o_i)) . (0, 0, -1). The masses
// and the joint's stiffness combine into one coefficient per joint (length
// unit^-1 for revolute joints). Prismatic joints take the axial force
// (number of masses) z_i . (0, 0, -1).
// Harmonics: sine_i sin(q_i) + cosine_i cos(q_i) (gear eccentricity), revolute joints.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// delta(q) = B(q) c with c = [compliance; sine; cosine]: B is n x 3n, its
// torques taken on joint_term_geometry(model) (whatever model is given: the
// nominal, a calibrated one, a robot with terms).
Eigen::MatrixXd joint_term_basis(const ChainModel& model, const Eigen::VectorXd& q);

// The 3n coefficients of `terms` (zeros where a vector is empty), and back.
Eigen::VectorXd joint_term_coefficients(const JointTerms& terms, int dof);
JointTerms joint_terms_of(const Eigen::VectorXd& coefficients, int dof);
// "compliance_2", "sine_1", ...: coefficient `index` of that vector (joints from 1).
std::string joint_term_coefficient_name(int index, int dof);
// Coefficient by coefficient a + b (terms identified through a robot that already applies a), on a's lever (else b's).
JointTerms joint_terms_sum(const JointTerms& a, const JointTerms& b, int dof);

// The geometry the terms' lever arms are taken on: the nominal arm, as in the
// identification (a calibrated file's errors, folded into its frames, taken
// out; a calibrated URDF's recorded nominal origins, JointTerms::lever, put
// back), without a lever of its own. Every evaluation of the terms (the
// calibration, the robot with terms, IK, generated code from kinegen-gen)
// takes them on it, so a calibrated file reads back as the fitted arm.
ChainModel joint_term_geometry(ChainModel model);

// q + delta(q) for the terms (q itself when there are none).
Eigen::VectorXd effective_joints(const ChainModel& model, const JointTerms& terms, const Eigen::VectorXd& q);

// The commanded joints that reach the effective joints q_eff: q + delta(q) = q_eff,
// by fixed-point iteration (delta changes by far less than q does). Empty when
// it does not converge to 1e-14 rad in 50 steps.
std::optional<Eigen::VectorXd> commanded_joints(const ChainModel& model, const JointTerms& terms, const Eigen::VectorXd& q_eff);

// Solutions of the geometric arm (its joints at the effective values) as
// commanded joints of `robot`, the arm with `terms` (lever: joint_term_geometry):
// each through commanded_joints, kept when robot.fk reaches the target within
// `tolerance` (relative to the reach; rad), its limit flags taken on the commanded values.
std::vector<IkSolution> commanded_solutions(const Robot& robot, const ChainModel& lever, const JointTerms& terms,
                                            const std::vector<IkSolution>& effective, const Eigen::Isometry3d& target,
                                            double tolerance);

// The joints to evaluate `robot` at so that its arm moves as q + delta(q),
// delta of its own applied terms (Robot::applied_terms) plus `extra`, their
// sum, as the robot's calibrated file holds them: q + delta_extra(q) for a
// robot that applies none, else the commanded joints of its own terms that
// reach q + delta_sum(q) (commanded_joints; to first order when that does not
// converge). What a calibration of a robot with terms identifies on top of them.
Eigen::VectorXd joints_with_terms(const Robot& robot, const JointTerms& extra, const Eigen::VectorXd& q);

// The robot with joint terms applied (its model() carries them): every
// evaluation at q is the inner robot's at q + delta(q); the Jacobians carry
// (I + d delta / dq); the analytic IK maps each solution back through
// commanded_joints. Empty terms give the robot back unchanged. load_robot
// applies a robot file's own terms, the CLI a --calibration file's, so they
// reach fk, ik, locate, reach, hand-eye and Python alike.
std::unique_ptr<Robot> with_joint_terms(std::unique_ptr<Robot> robot, const JointTerms& terms);

}  // namespace kinegen
