// kinegen's kinematics in one header (as pinocchio/algorithm/kinematics.hpp):
// load a robot and evaluate it.
//
//   std::unique_ptr<kinegen::Robot> arm = kinegen::load_robot("arm.yaml");  // or a URDF, or a compiled-in name
//   Eigen::Isometry3d T = arm->fk(q);           // tool pose in the base frame, q in radians
//   Eigen::MatrixXd J = arm->jacobian(q);       // 6 x n, position rows then rotation rows, world frame
//   arm->model().units                          // the file's length unit
//
// A compiled-in robot (or its file, byte for byte) runs its generated code;
// any other file runs the numeric reference, or its generated code compiled
// on first use by compile_robot. Link kinegen::registry
// (find_package(kinegen COMPONENTS registry)).
#pragma once

#include "kinegen/core/chain_model.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/kinematics/robot.hpp"
#include "kinegen/registry/compiled_robot.hpp"
#include "kinegen/registry/registry.hpp"
