// The C target check's report as `kinegen check --target c` prints it, and its verdict.
#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "kinegen/check/c_target.hpp"

namespace kinegen {

double CIkAgreement::median_position() const {
  if (positions.empty()) return 0;
  std::vector<double> sorted = positions;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

void CTargetReport::judge() {
  const bool single = scalar == "float";
  tolerance = single ? 2e-5 : 1e-12;
  pass = true;
  for (const CFunctionError& f : functions) pass = pass && f.length <= tolerance * reach && f.unitless <= tolerance;
  if (!has_ik) return;
  const double residual = single ? 1e-4 : 1e-9;
  pass = pass && ik.position <= residual * reach && ik.rotation <= residual && ik.same_count >= 0.99 * ik.targets;
}

namespace {

using json = nlohmann::ordered_json;

std::string ik_line(const char* label, const CIkAgreement& a, double reach, const char* match) {
  const double percent = a.targets ? 100.0 * a.same_count / a.targets : 100.0;
  return fmt::format(
      "  {:<27} {:>5} targets: the CLI's count on {:.2f} %; of its {} solutions {} lost, {} with none "
      "within {}; |fk(ik(T)) - T| relative median {:.2e}, max {:.2e} / {:.2e} rad\n",
      label, a.targets, percent, a.reference_solutions, a.lost, a.moved, match, a.median_position() / reach, a.position / reach,
      a.rotation);
}

json ik_json(const CIkAgreement& a, double reach) {
  return {{"targets", a.targets},
          {"same_count", a.same_count},
          {"reference_solutions", a.reference_solutions},
          {"lost", a.lost},
          {"none_near", a.moved},
          {"median_rel_position", a.median_position() / reach},
          {"max_position", a.position},
          {"max_rel_position", a.position / reach},
          {"max_rotation", a.rotation}};
}

json c_target_object(const CTargetReport& r, const std::string& length_unit) {
  json functions = json::object();
  for (const CFunctionError& f : r.functions) {
    functions[f.function] = {
        {"max_abs_length", f.length}, {"max_rel_length", f.length / r.reach}, {"max_abs_unitless", f.unitless}};
  }
  json out = {{"robot", r.robot},         {"target", "c"},          {"scalar", r.scalar}, {"compiler", r.compiler},
              {"samples", r.samples},     {"seed", r.seed},         {"reach", r.reach},   {"length_unit", length_unit},
              {"tolerance", r.tolerance}, {"functions", functions}, {"pass", r.pass}};
  if (r.has_ik) {
    out["ik"] = ik_json(r.ik, r.reach);
    for (int d = 0; d < 3; ++d) out["ik_near_singular"][fmt::format("1e-{}", 2 * (d + 1))] = ik_json(r.near_singular[d], r.reach);
  } else {
    out["ik"] = nullptr;
  }
  return out;
}

}  // namespace

std::string c_target_json(const CTargetReport& r, const std::string& length_unit) {
  return c_target_object(r, length_unit).dump(2) + "\n";
}

std::string c_target_text(const CTargetReport& r, const std::string& length_unit) {
  static constexpr const char* kNear[3] = {"ik, 1e-2 from singular", "ik, 1e-4 from singular", "ik, 1e-6 from singular"};
  std::string text =
      fmt::format("{}: the C target ({}, {}) vs the numeric reference, {} random configurations (seed {}), reach {:.6g} {}\n",
                  r.robot, r.scalar, r.compiler, r.samples, r.seed, r.reach, length_unit);
  for (const CFunctionError& f : r.functions) {
    text += fmt::format("  {:<31} max |d length| {:.3e} (relative {:.3e})  max |d unitless| {:.3e}\n", f.function, f.length,
                        f.length / r.reach, f.unitless);
  }
  if (r.has_ik) {
    const char* match = r.scalar == "float" ? "1e-3" : "1e-6";
    text += ik_line("ik", r.ik, r.reach, match);
    for (int d = 0; d < 3; ++d) text += ik_line(kNear[d], r.near_singular[d], r.reach, match);
  } else {
    text += "  ik                              not in the C code (it returns the no-closed-form code; see the header)\n";
  }
  return text + (r.pass ? "pass" : "FAIL") +
         fmt::format(" (tolerance {:.0e} of the reach and in rad; ik: the CLI's count on 99 % of the targets)\n", r.tolerance);
}

}  // namespace kinegen
