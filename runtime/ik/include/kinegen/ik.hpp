// kinegen's inverse kinematics in one header: load a robot, solve for a
// target pose, choose a solution.
//
//   auto arm = kinegen::load_robot("arm.yaml");
//   kinegen::IkResult r = kinegen::solve_ik(*arm, target, kinegen::IkOptions{});
//   // r.solutions: every closed-form solution (or the numeric search's), r.reachable, r.distance_outside
//   int best = kinegen::choose_solution(arm->model(), r, current);  // limits, the file's preferences, nearest
//   kinegen::IkSolver solver(*arm);                                 // built once, for many targets
//
// Link kinegen::ik (find_package(kinegen COMPONENTS ik)).
#pragma once

#include "kinegen/ik/closed_form.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/ik/turns.hpp"
#include "kinegen/kinematics.hpp"
