// An orocos-KDL chain built from a robot's DH table (not from kinegen's chain
// model), as an independent reference for tests and the benchmark baseline.
#pragma once

#include <kdl/chain.hpp>

#include "kinegen/chain_model.hpp"

namespace kinegen::testing {

// Base and tool become fixed segments; each DH row a KDL::Frame::DH (standard)
// or Frame::DH_Craig1989 (modified) around a joint about/along z.
KDL::Chain kdl_chain_from_dh(const ChainModel& model);

}  // namespace kinegen::testing
