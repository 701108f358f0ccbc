// The IK data of a generated header beyond the closed form's own blocks
// (emit_ik_data.cpp): the chain the polish kernel checks every candidate on,
// and a calibrated arm's nominal structure (codegen/calibrated_ik.hpp).
#pragma once

#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>

#include "kinegen/core/chain_model.hpp"
#include "kinegen/kinematics/nominal_structure.hpp"

namespace kinegen::gen {

// Sets "ik_chain" in the IK section's data: kIkChain's initializer, the arm as
// kinegen::polish::Chain (codegen/chain_polish.hpp).
void set_ik_chain_data(kainjow::mustache::data& d, const ChainModel& model);

// A calibrated arm (nominal.calibrated): ik_calibrated, its distance from the
// nominal chain, the description's lines, the include of calibrated_ik.hpp
// (appended to `includes`), up to 16 solutions, and the manifest's "calibrated" entry.
// Otherwise ik_calibrated false and `max_solutions`.
void set_calibrated_ik_data(kainjow::mustache::data& d, nlohmann::ordered_json& manifest_ik, std::string& includes,
                            const NominalStructure& nominal, int max_solutions);

}  // namespace kinegen::gen
