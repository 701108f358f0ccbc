#include "kinegen/report/tree_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "kinegen/calibration/sensor_frames.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/scene.hpp"
#include "report_parts.hpp"

namespace kinegen::report {

namespace {

using namespace parts;

// What rows entry i is: its chain's point (markers), or its tool at its fixed point (contacts).
std::string entry_name(const TreeRun& run, std::size_t i) {
  const ChainRows& r = run.rows[i];
  return r.point >= 0 ? run.chain_names[r.chain] + " at " + run.fixed_points[r.point] : run.chain_names[r.chain];
}

// Each rows entry's residual per row, nominal (the start: the nominal tree with its registration) and calibrated.
json per_row_json(const TreeRun& run) {
  json out = json::array();
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    out.push_back({{"name", entry_name(run, i)},
                   {"chain", run.chain_names[run.rows[i].chain]},
                   {"nominal", run.result.residuals_before[i]},
                   {"calibrated", run.result.residuals_after[i]}});
  }
  return out;
}

// The kept unknowns' correlation (their block of the covariance).
Eigen::MatrixXd kept_correlation(const TreeRun& run) {
  std::size_t kept = 0;
  for (const TreeUnknown& u : run.result.unknowns) kept += u.kept;
  const Eigen::Index n = static_cast<Eigen::Index>(kept);
  if (run.result.covariance.rows() < n) return Eigen::MatrixXd::Zero(n, n);
  return correlation(run.result.covariance.topLeftCorner(n, n));
}

json matrix_json(const Eigen::MatrixXd& m) {
  json out = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    out.push_back(row);
  }
  return out;
}

std::string html_chains(const json& j) {
  std::string html =
      "<h2>The chains</h2><table><tr><th>chain</th><th>link</th><th style='text-align:left'>way</th><th>rows</th>"
      "<th>RMS before (mm)</th><th>RMS after (mm)</th></tr>";
  for (const json& c : j["tree"]["chains"]) {
    html +=
        fmt::format("<tr><td>{}</td><td>{}</td><td style='text-align:left'>{}</td><td>{}</td><td>{:.4g}</td><td>{:.4g}</td></tr>",
                    html_escape(c["name"].get<std::string>()), html_escape(c["link"].get<std::string>()),
                    html_escape(c["way"].get<std::string>()), c["rows"].get<std::size_t>(), 1e3 * c["rms_before"].get<double>(),
                    1e3 * c["rms_after"].get<double>());
  }
  html += "</table><h3>Frames several chains share (identified once from all their rows)</h3><ul>";
  for (const json& f : j["tree"]["shared_frames"]) html += "<li>" + html_escape(f.get<std::string>()) + "</li>";
  return html + "</ul>";
}

std::string html_mounts_and_points(const json& j) {
  std::string html;
  for (const json& m : j["mounts"]) {
    html += fmt::format(
        "<h2>The instrument's frame</h2><p>Its pose in {}'s frame (m) and its standard deviations: rotation "
        "vector {:.3g}, {:.3g}, {:.3g} rad; translation {:.3g}, {:.3g}, {:.3g} m.</p><table>",
        html_escape(m["parent"].get<std::string>()), m["stddev_rotation_rad"][0].get<double>(),
        m["stddev_rotation_rad"][1].get<double>(), m["stddev_rotation_rad"][2].get<double>(),
        m["stddev_translation"][0].get<double>(), m["stddev_translation"][1].get<double>(),
        m["stddev_translation"][2].get<double>());
    for (const json& row : m["matrix"]) {
      html += "<tr>";
      for (const json& v : row) html += fmt::format("<td>{:.6f}</td>", v.get<double>());
      html += "</tr>";
    }
    html += "</table>";
  }
  html +=
      "<h2>The points</h2><table><tr><th>point</th><th>in the frame of</th><th>x</th><th>y</th><th>z</th><th>std. dev. "
      "x, y, z (mm)</th><th>rows</th></tr>";
  for (const json& p : j["points"]) {
    html += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{:.5f}</td><td>{:.5f}</td><td>{:.5f}</td><td>{:.3g}, {:.3g}, {:.3g}</td>"
        "<td>{}</td></tr>",
        html_escape(p["name"].get<std::string>()), html_escape(p["parent"].get<std::string>()), p["position"][0].get<double>(),
        p["position"][1].get<double>(), p["position"][2].get<double>(), 1e3 * p["stddev"][0].get<double>(),
        1e3 * p["stddev"][1].get<double>(), 1e3 * p["stddev"][2].get<double>(), p["rows"].get<std::size_t>());
  }
  return html + "</table><p>Positions in m.</p>";
}

std::string html_page(const TreeRun& run, const json& j, const std::vector<std::string>& notes, bool plotted, bool correlated) {
  const bool contacts = run.frame == TreeFrame::FixedPoints;
  std::string html = html_head("kinegen tree calibration report");
  html += fmt::format(
      "<h1>Calibration of {}: {} chains from {} together</h1><p>{} rows from {}: {}. Lengths in m, angles in rad.</p>",
      html_escape(run.tree.robot_name), run.chains.size(), html_escape(j["tree"]["base"].get<std::string>()),
      j["measurements"].get<std::size_t>(), html_escape(run.source),
      contacts                         ? "the tools of several branches held at fixed points of unknown position"
      : run.frame == TreeFrame::Sensor ? "points on several links seen by one instrument in its own frame"
                                       : "points on several links seen in the base link's frame");
  html +=
      fmt::format("<p>{} RMS {:.4g} mm (the nominal tree, {}) &rarr; <b>{:.4g} mm</b> calibrated; {} identifiable parameters.",
                  contacts ? "Contact spread" : "Position residual", 1e3 * j["residuals"]["rms_before"].get<double>(),
                  contacts ? "each point at the mean of its tools" : "its points and frame fitted alone",
                  1e3 * j["residuals"]["rms_after"].get<double>(), j["identifiable"].get<int>());
  html += html_prior_and_solve(j, "rows", notes);
  html += html_chains(j);
  html +=
      "<h2>Residuals per row</h2><p>The distance from each measured point to the model's (contacts: from its fixed point), "
      "before (the nominal tree) and after calibration, chain by chain in the order of the table above.</p>";
  if (plotted) html += "<p><img src='rows.png' alt='residuals per row'></p>";
  html += html_parameters(j["parameters"], j["eliminated"]) + html_mounts_and_points(j);
  html += "<h2>Correlation of the identified parameters</h2>";
  if (correlated) html += "<p><img src='correlation.png' alt='correlation'></p>";
  if (j.contains("view")) {
    html += html_view(
        "The whole tree (grey) at the first chain's first row, that chain's way over it (the calibrated chain "
        "blue, the nominal grey), and its measured points with their residual arrows");
  }
  return html + "</body></html>\n";
}

// The first chain's rows in the base link's frame (through the instrument's frame, or at their fixed point).
Measurements first_chain_rows(const TreeRun& run) {
  for (const ChainRows& r : run.rows) {
    if (r.chain != 0) continue;
    if (run.frame == TreeFrame::Sensor) return to_world(r.rows, run.result.world_from_sensor);
    Measurements m = r.rows;
    if (run.frame == TreeFrame::FixedPoints) m.position.assign(m.size(), run.result.points[r.point]);
    return m;
  }
  return {};
}

std::string view_page(const TreeRun& run) {
  const Measurements rows = first_chain_rows(run);
  view::Scene scene = view::loop_scene_of(run.tree, run.chains[0], rows.size() ? rows.q.front() : Eigen::VectorXd());
  view::set_calibration(scene, run.result.errors[0], {});
  view::add_points(scene, rows, *numeric_robot(run.chains[0].chain), run.source);
  return view::page_html(scene);
}

}  // namespace

std::vector<std::string> write_tree_report(const std::string& dir_text, const TreeRun& run) {
  StagedDirectory staged(dir_text);  // every file or none
  const fs::path dir(staged.path());
  json j = tree_calibration_json(run);
  const Eigen::MatrixXd corr = kept_correlation(run);
  j["correlation"] = matrix_json(corr);
  j["per_row"] = per_row_json(run);
  std::vector<std::vector<double>> series(2);
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    for (double d : run.result.residuals_before[i]) series[0].push_back(1e3 * d);
    for (double d : run.result.residuals_after[i]) series[1].push_back(1e3 * d);
  }
  const bool plotted = draw_per_posture(dir, "rows", "Residual per row", "mm", series, {"nominal", "calibrated"}, "row");
  std::vector<int> kept;
  for (std::size_t u = 0; u < run.result.unknowns.size(); ++u) {
    if (run.result.unknowns[u].kept) kept.push_back(static_cast<int>(u));
  }
  write_correlation_data(dir, corr);
  const bool correlated = draw_correlation(dir, kept);
  std::vector<std::string> drawn, missing;
  if (plotted) drawn.push_back("rows");
  if (correlated) drawn.push_back("correlation");
  for (const char* figure : {"rows", "correlation"}) {
    if (std::find(drawn.begin(), drawn.end(), figure) == drawn.end())
      missing.push_back(std::string("figure '") + figure + "' was not drawn: gnuplot failed or is not installed");
  }
  j["plots"] = drawn;
  std::vector<std::string> notes = run.notes;
  notes.insert(notes.end(), missing.begin(), missing.end());
  finish_report(
      staged, j, notes, [&] { return view_page(run); },
      [&](const json& final) { return html_page(run, final, notes, plotted, correlated); });
  return missing;
}

}  // namespace kinegen::report
