// An orocos-KDL chain built from a robot's DH table (not from kinegen's chain
// model), as an independent reference for tests and the benchmark baseline.
#pragma once

#include <kdl/chain.hpp>

#include "kinegen/core/chain_model.hpp"

namespace kinegen::testing {

// Base and tool become fixed segments; each DH row a KDL::Frame::DH (standard)
// or Frame::DH_Craig1989 (modified) around a joint about/along z.
KDL::Chain kdl_chain_from_dh(const ChainModel& model);

// For a robot read from a URDF: KDL's own URDF reader (kdl_parser) on the same
// file, the chain between the links its <kinegen> element names.
KDL::Chain kdl_chain_from_urdf(const ChainModel& model);

// The DH-table chain, or the URDF one for robots without a table.
KDL::Chain kdl_reference_chain(const ChainModel& model);

}  // namespace kinegen::testing
