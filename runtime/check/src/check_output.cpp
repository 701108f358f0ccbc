// `kinegen check`'s report on the C++ code as text or JSON (check/check_output.hpp).
#include "kinegen/check/check_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace kinegen {

using json = nlohmann::ordered_json;

std::string check_report_output_json(const CheckReport& report, const std::string& length_unit) {
  json functions = json::object();
  for (const auto& f : report.functions) {
    functions[f.function] = {{"max_abs_length", f.max_abs_length},
                             {"max_rel_length", f.max_rel_length},
                             {"max_abs_unitless", f.max_abs_unitless},
                             {"pass", f.pass}};
    if (f.function == "ik") {
      functions[f.function]["count_mismatches"] = f.mismatches;
      functions[f.function]["missed"] = f.missed;
      functions[f.function]["note"] = f.note;
      if (f.exact_mismatches >= 0) {  // a calibrated arm: its fast path against its exact method
        functions[f.function]["exact_count_mismatches"] = f.exact_mismatches;
        functions[f.function]["solved_by_exact_method"] = f.exact_solved;
      }
    }
  }
  json out = {{"robot", report.robot},     {"units", {{"length", length_unit}, {"angle", "rad"}}},
              {"samples", report.samples}, {"seed", report.seed},
              {"reach", report.reach},     {"tolerance", report.tolerance},
              {"functions", functions},    {"pass", report.pass}};
  return out.dump(2) + "\n";
}

std::string check_report_text(const CheckReport& report, const std::string& length_unit) {
  std::string text = fmt::format("{}: generated vs numeric reference, {} random configurations (seed {}), reach {:.6g} {}\n",
                                 report.robot, report.samples, report.seed, report.reach, length_unit);
  for (const auto& f : report.functions) {
    if (f.function == "ik") {
      const std::string exact = f.exact_mismatches < 0
                                    ? ""
                                    : fmt::format(
                                          ", {} with the exact method (the calibrated arm's general 6R; it solved {} "
                                          "targets itself)",
                                          f.exact_mismatches, f.exact_solved);
      text += f.note.empty() ? fmt::format(
                                   "  {:<17} max |fk(ik(T)) - T| {:.3e} (relative {:.3e}) / {:.3e} rad; {} "
                                   "count mismatches with the run-time solver{}, {} configurations missed  {}\n",
                                   f.function, f.max_abs_length, f.max_rel_length, f.max_abs_unitless, f.mismatches, exact,
                                   f.missed, f.pass ? "ok" : "FAIL")
                             : fmt::format("  {:<17} not checked: {}\n", f.function, f.note);
      continue;
    }
    text += fmt::format("  {:<17} max |d length| {:.3e} (relative {:.3e})  max |d rotation| {:.3e}  {}\n", f.function,
                        f.max_abs_length, f.max_rel_length, f.max_abs_unitless, f.pass ? "ok" : "FAIL");
  }
  return text + (report.pass ? "pass" : "FAIL") +
         fmt::format(" (tolerance {:.0e}; 1e-06 for central differences)\n", report.tolerance);
}

}  // namespace kinegen
