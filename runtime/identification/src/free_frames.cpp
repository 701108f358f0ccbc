#include "kinegen/identification/free_frames.hpp"

#include <algorithm>

#include "column_basis.hpp"

namespace kinegen {

std::vector<int> kept_with_free_frames(const ChainModel& model, IdentifiabilityReport& report,
                                       const std::vector<FreeFrame>& frames, const std::string& imitated) {
  identification_detail::ColumnBasis basis(model, report.measurement);
  auto add = [&](int c) { return basis.add(c); };
  auto free_frame = [&](int c) {
    return std::find_if(frames.begin(), frames.end(), [&](const FreeFrame& f) { return f.frame == error_frame(c); });
  };
  for (const FreeFrame& f : frames) {
    for (int c = 0; c < kErrorsPerFrame; ++c) add(kErrorsPerFrame * f.frame + c);
  }
  std::vector<int> kept;
  for (int c : report.kept) {
    ErrorParameter& p = report.parameters[c];
    const auto own = free_frame(c);
    if (own != frames.end() || !add(c)) {
      p.kept = false;
      p.rule = own != frames.end() ? own->rule : frames.front().rule;
      p.explanation = own != frames.end() ? own->absorbed : imitated;
      continue;
    }
    kept.push_back(c);
  }
  report.kept = kept;
  return kept;
}

std::vector<int> kept_within_chosen(const ChainModel& model, IdentifiabilityReport& report, const std::vector<int>& chosen,
                                    const std::string& rule, const std::string& why) {
  identification_detail::ColumnBasis basis(model, report.measurement);
  auto is_chosen = [&](int c) { return std::find(chosen.begin(), chosen.end(), c) != chosen.end(); };
  std::vector<int> kept;
  for (int c : report.kept) {
    if (is_chosen(c) && basis.add(c)) kept.push_back(c);
  }
  for (ErrorParameter& p : report.parameters) {
    const bool now = std::find(kept.begin(), kept.end(), p.index) != kept.end();
    if (!is_chosen(p.index)) {
      p.kept = false;
      p.rule = rule;
      p.explanation = why;
      p.absorption.clear();
      p.absorbed_by.clear();
      p.in_kept.clear();
    } else if (!now && !p.kept && basis.add(p.index)) {
      p.kept = true;
      p.rule.clear();
      p.explanation.clear();
      p.absorption.clear();
      p.absorbed_by.clear();
      p.in_kept.clear();
      kept.push_back(p.index);
    } else if (!now && p.kept) {
      p.kept = false;  // chosen, but dependent on the chosen ones before it
      p.rule = "numeric-dependency";
      p.explanation = "within the chosen parameters its column is a combination of the others";
    }
  }
  std::sort(kept.begin(), kept.end());
  report.kept = kept;
  return kept;
}

}  // namespace kinegen
