#include "emit_ik_data.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "emit_helpers.hpp"
#include "kinegen/generator/printer.hpp"
#include "kinegen/kinematics/closed_form_structure.hpp"

namespace kinegen::gen {

namespace {

std::string list(const double* v, int n) {
  std::vector<std::string> items;
  for (int i = 0; i < n; ++i) items.push_back(format_double(v[i] + 0.0));  // + 0.0: no "-0.0"
  return wrap_list(items);
}

// {{C[0] row by row}, ..., {C[6]}}, prismatic bits, reach, {offsets}: one transform per line.
std::string chain_initializer(const polish::Chain& chain) {
  std::string text = "{";
  for (int k = 0; k <= polish::kJoints; ++k) {
    text += (k == 0 ? "{" : "       {") + list(chain.C[k], 12) + (k < polish::kJoints ? "},\n" : "}},\n");
  }
  return text + fmt::format("      {}u, {}, {{{}}}", chain.prismatic, format_double(chain.reach), list(chain.offset, 6));
}

}  // namespace

void set_ik_chain_data(kainjow::mustache::data& d, const ChainModel& model) {
  d.set("ik_chain", chain_initializer(polish_chain(model)));
}

void set_calibrated_ik_data(kainjow::mustache::data& d, nlohmann::ordered_json& manifest_ik, std::string& includes,
                            const NominalStructure& nominal, int max_solutions) {
  using kainjow::mustache::data;
  d.set("ik_calibrated", nominal.calibrated ? data::type::bool_true : data::type::bool_false);
  d.set("ik_max_solutions", std::to_string(nominal.calibrated ? 16 : max_solutions));
  if (!nominal.calibrated) return;
  // Rounded up to 3 significant digits: the same text from every build (the
  // last digits of the sampled distance follow the compiler's rounding).
  auto rounded = [](double v) {
    const double unit = std::pow(10.0, std::floor(std::log10(v)) - 2);
    return std::stod(fmt::format("{:.3g}", std::ceil(v / unit) * unit));  // the double nearest the 3 digits
  };
  const double distance = rounded(nominal.distance), file_distance = rounded(nominal.nominal_distance);
  d.set("ik_nominal_distance", format_double(distance));
  d.set("calibrated_lines",
        wrapped_lines(fmt::format(
            "Calibrated arm: the closed form above is its nominal structure's ({}; the file's nominal chain with "
            "the errors that keep it, those that break it taken out); every candidate is polished on the calibrated "
            "chain (kIkChain) to 1e-12 of the reach. Near a fold or a singular set of the nominal structure, or where "
            "a candidate does not converge, the target goes to the general 6R elimination on the calibrated chain "
            "(codegen/calibrated_ik.hpp), and the result's exact_reason says why. The calibrated arm is within {:.3g} "
            "of that structure's chain (reaches, rad; {:.3g} of the file's nominal chain).",
            nominal.structure, distance, file_distance)));
  includes += "\n#include \"kinegen/codegen/calibrated_ik.hpp\"";
  manifest_ik["calibrated"] = {{"nominal_structure", nominal.structure},
                               {"distance_from_nominal", distance},
                               {"distance_from_file_nominal", file_distance},
                               {"tolerance", 1e-12},
                               {"exact_method", "general_6r"}};
  manifest_ik["max_solutions"] = 16;
}

}  // namespace kinegen::gen
