#include "kinegen/report/cross_validation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/plot.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

json score_json(const HeldOutScore& s) {
  if (!s.solved) return {{"solved", false}, {"why", s.why}};
  json j = {{"solved", true}};
  j.update(json(s.error));
  if (s.distance_error >= 0) j["distance_error"] = s.distance_error;
  if (!s.points.empty()) j["points"] = s.points;
  return j;
}

std::string score_text(const HeldOutScore& s) {
  if (!s.solved) return "not fitted: " + s.why;
  std::string text = fmt::format("{:>10.4g} {:>10.4g} {:>10.4g}", s.error.rms, s.error.p95, s.error.max);
  if (s.distance_error >= 0) text += fmt::format("  distance error {:.4g}", s.distance_error);
  for (std::size_t p = 0; p < s.points.size(); ++p) text += fmt::format("{} {:.4g}", p ? "," : "  points' RMS", s.points[p].rms);
  return text;
}

std::string cell_html(const json& s) {
  if (!s.value("solved", false)) return "<td>not fitted: " + html_escape(s.value("why", std::string())) + "</td>";
  std::string cell =
      fmt::format("<td>{:.4g} / {:.4g} / {:.4g}", s["rms"].get<double>(), s["p95"].get<double>(), s["max"].get<double>());
  if (s.contains("distance_error")) cell += fmt::format("<br>distance {:.4g}", s["distance_error"].get<double>());
  return cell + "</td>";
}

}  // namespace

json cross_validation_json(const SessionCrossValidation& cv, const std::string& length_unit) {
  json sessions = json::array(), levels = json::array();
  for (std::size_t s = 0; s < cv.sessions.size(); ++s) {
    sessions.push_back({{"name", cv.sessions[s]}, {"rows", cv.rows[s]}, {"nominal", score_json(cv.nominal[s])}});
  }
  for (const LevelScores& l : cv.levels) {
    json held = json::array();
    for (const HeldOutScore& s : l.sessions) held.push_back(score_json(s));
    levels.push_back({{"level", l.level},
                      {"description", l.description},
                      {"held_out", held},
                      {"mean_rms", std::isfinite(l.mean_rms) ? json(l.mean_rms) : json(nullptr)},
                      {"holds", l.holds}});
  }
  json j = {{"by", "sessions"},     {"what", cv.what},  {"unit", length_unit},
            {"sessions", sessions}, {"levels", levels}, {"recommended", cv.recommended},
            {"rule", cv.rule}};
  if (!cv.points.empty()) j["points"] = cv.points;  // each score's "points" in this order; its rms etc. all together
  return j;
}

std::string cross_validation_text(const SessionCrossValidation& cv, const std::string& length_unit) {
  std::string out = fmt::format(
      "cross-validation by session: held-out {} ({}), each session held out and every level fitted on "
      "the others\n    {:<14} {:>10} {:>10} {:>10}\n",
      cv.what, length_unit, "", "rms", "p95", "max");
  for (std::size_t s = 0; s < cv.sessions.size(); ++s) {
    out += fmt::format("  session {} ({} rows)\n    {:<14} {}\n", cv.sessions[s], cv.rows[s], "nominal", score_text(cv.nominal[s]));
    for (const LevelScores& l : cv.levels) out += fmt::format("    {:<14} {}\n", l.level, score_text(l.sessions[s]));
  }
  for (const LevelScores& l : cv.levels) {
    out += fmt::format("  {:<14} mean held-out RMS {:.4g} {}{}  ({})\n", l.level, l.mean_rms, length_unit,
                       l.holds ? ", holds" : ", does NOT hold", l.description);
  }
  return out + "  recommended level: " + cv.recommended + " (" + cv.rule + ")\n";
}

void add_cross_validation(CalibrationSummary& s, const SessionCrossValidation& cv) {
  s.sections.emplace_back("cross_validation", cross_validation_json(cv, s.length_unit));
  s.details_text += cross_validation_text(cv, s.length_unit);
  s.warnings.insert(s.warnings.end(), cv.warnings.begin(), cv.warnings.end());
}

void add_loss_selection(CalibrationSummary& s, const LossSelection& losses) {
  json candidates = json::array();
  std::string text = fmt::format("loss chosen by holding each session out in turn: {} (held-out RMS, {})\n",
                                 to_string(losses.chosen), s.length_unit);
  for (const LossCandidate& c : losses.candidates) {
    json held = json::array();
    for (const HeldOutScore& h : c.sessions) held.push_back(score_json(h));
    candidates.push_back({{"loss", to_string(c.loss)},
                          {"held_out", held},
                          {"mean_rms", std::isfinite(c.mean_rms) ? json(c.mean_rms) : json(nullptr)},
                          {"chosen", c.chosen}});
    text += fmt::format("  {:<8} mean {:>10.4g}  per session", to_string(c.loss), c.mean_rms);
    for (const HeldOutScore& h : c.sessions) text += h.solved ? fmt::format(" {:.4g}", h.error.rms) : " not fitted";
    text += c.chosen ? "  (chosen)\n" : "\n";
  }
  s.sections.emplace_back("loss_selection", json{{"by", "sessions"},
                                                 {"unit", s.length_unit},
                                                 {"sessions", losses.sessions},
                                                 {"candidates", candidates},
                                                 {"chosen", to_string(losses.chosen)},
                                                 {"rule", losses.rule}});
  s.details_text += text + "  (" + losses.rule + ")\n";
}

std::string cross_validation_html(const json& cv) {
  std::string html = fmt::format(
      "<h2>Cross-validation by session</h2><p>Each session held out in turn, every level fitted on the "
      "others; held-out {} ({}): RMS / p95 / max.</p><table><tr><th>session</th><th>rows</th><th>nominal</th>",
      html_escape(cv["what"].get<std::string>()), html_escape(cv["unit"].get<std::string>()));
  for (const json& l : cv["levels"]) html += "<th>" + html_escape(l["level"].get<std::string>()) + "</th>";
  html += "</tr>";
  for (std::size_t s = 0; s < cv["sessions"].size(); ++s) {
    const json& session = cv["sessions"][s];
    html += fmt::format("<tr><td style='text-align:left'>{}</td><td>{}</td>{}", html_escape(session["name"].get<std::string>()),
                        session["rows"].get<std::size_t>(), cell_html(session["nominal"]));
    for (const json& l : cv["levels"]) html += cell_html(l["held_out"][s]);
    html += "</tr>";
  }
  html += "<tr><td style='text-align:left'>mean RMS</td><td></td><td></td>";
  for (const json& l : cv["levels"]) {
    html += l["mean_rms"].is_number()
                ? fmt::format("<td>{:.4g}{}</td>", l["mean_rms"].get<double>(), l["holds"].get<bool>() ? "" : " (does not hold)")
                : "<td>not fitted on every fold</td>";
  }
  return html + "</tr></table><p><b>Recommended level: " + html_escape(cv["recommended"].get<std::string>()) + "</b> (" +
         html_escape(cv["rule"].get<std::string>()) + ").</p>";
}

}  // namespace kinegen::report
