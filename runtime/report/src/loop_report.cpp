#include "kinegen/report/loop_report.hpp"

#include <fmt/format.h>

#include <fstream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/scene.hpp"
#include "report_parts.hpp"

namespace kinegen::report {

namespace {

using namespace parts;

// Each posture's residuals of the three models, in the order of kModels.
constexpr const char* kModels[] = {"nominal", "registration", "calibrated"};

std::vector<LoopResiduals> residuals(const LoopRun& run) {
  const auto robot = numeric_robot(run.loop.chain);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(run.result.chain.errors.size());
  return {loop_residuals(*robot, zero, run.poses), loop_residuals(*robot, run.result.registration, run.poses),
          loop_residuals(*robot, run.result.chain.errors, run.poses, run.result.chain.joint_terms)};
}

json per_posture_json(const std::vector<LoopResiduals>& r) {
  json out;
  for (std::size_t m = 0; m < r.size(); ++m) out[kModels[m]] = {{"position", r[m].position}, {"rotation", r[m].rotation}};
  return out;
}

// The two mounts as the registration and the calibration give them: {frame, what, registration, calibrated} per frame.
json mounts_json(const LoopRun& run) {
  json out = json::array();
  for (int frame : {0, run.loop.chain.dof()}) {
    json registration = json::object(), calibrated = json::object();
    for (int c = 0; c < kErrorsPerFrame; ++c) {
      const int k = kErrorsPerFrame * frame + c;
      registration[error_parameter_name(k)] = run.result.registration[k];
      calibrated[error_parameter_name(k)] = run.result.chain.errors[k];
    }
    out.push_back({{"frame", frame},
                   {"what", describe_gap(run.tree, run.loop, frame)},
                   {"registration", registration},
                   {"calibrated", calibrated}});
  }
  return out;
}

// One quantity per posture for the three models.
bool draw_postures(const fs::path& dir, const std::string& name, const std::string& title, const std::string& unit, double scale,
                   const std::vector<LoopResiduals>& r, bool rotation) {
  std::vector<std::vector<double>> series;
  for (const LoopResiduals& m : r) {
    series.push_back(rotation ? m.rotation : m.position);
    for (double& v : series.back()) v *= scale;
  }
  return draw_per_posture(dir, name, title, unit, series, {"nominal", "registration (mounts alone)", "calibrated"});
}

std::string html_fits(const json& j) {
  std::string html = "<table><tr><th>target-pose RMS on the fitted poses</th><th>position (mm)</th><th>rotation (mrad)</th></tr>";
  const char* labels[] = {"nominal loop", "registration: the two mounts alone fitted", "calibrated loop"};
  for (std::size_t m = 0; m < 3; ++m) {
    const json& f = j["loop"]["fit"][kModels[m]];
    html += fmt::format("<tr><td style='text-align:left'>{}</td><td>{:.4g}</td><td>{:.4g}</td></tr>", labels[m],
                        1e3 * f["position_rms"].get<double>(), 1e3 * f["rotation_rms"].get<double>());
  }
  return html + "</table>";
}

std::string html_mounts(const json& mounts) {
  std::string html =
      "<h2>The registration baseline</h2><p>What a user without this calibration would do: the nominal loop with "
      "its two mounts (the camera on its link, the target on its link) fitted alone to the same poses. It is "
      "stored in the calibrated URDF, so that <code>kinegen validate --loop</code> compares the calibration with "
      "it on held-out poses.</p><table><tr><th>frame</th><th style='text-align:left'>what it is</th><th></th>";
  for (int c = 0; c < kErrorsPerFrame; ++c) html += "<th>" + std::string(error_parameter_name(c)).substr(0, 1) + "</th>";
  html += "</tr>";
  for (const json& m : mounts) {
    for (const char* which : {"registration", "calibrated"}) {
      html += fmt::format("<tr><td>E_{}</td><td style='text-align:left'>{}</td><td>{}</td>", m["frame"].get<int>(),
                          html_escape(m["what"].get<std::string>()), which);
      for (const auto& [name, value] : m[which].items()) html += fmt::format("<td>{:.4g}</td>", value.get<double>());
      html += "</tr>";
    }
  }
  return html + "</table><p>x, y, z in m; p, r, s (rotations about x, z, y) in rad.</p>";
}

std::string html_loop(const LoopRun& run, const json& j) {
  std::string html = fmt::format(
      "<h2>The loop</h2><p>{}: from link {} (the camera) up to their common ancestor {}, down to link {} "
      "(the target).</p>",
      html_escape(describe_way(run.tree, run.loop)), html_escape(j["loop"]["a"].get<std::string>()),
      html_escape(j["loop"]["common_ancestor"].get<std::string>()), html_escape(j["loop"]["b"].get<std::string>()));
  html += "<h3>What the loop cannot see, and why</h3><ul>";
  for (const std::string& u : unseen_by_loop(run.tree, run.loop)) html += "<li>" + html_escape(u) + "</li>";
  html +=
      "<li>Within the loop, the identifiability analysis of its chain eliminates what the measurements cannot tell apart "
      "(below: each parameter's rule and what absorbs it).</li></ul><h3>What each error frame is in the tree</h3>"
      "<table><tr><th>frame</th><th style='text-align:left'>what it is</th><th>identified parameters</th></tr>";
  for (int k = 0; k <= run.loop.chain.dof(); ++k) {
    int kept = 0;
    for (int p : run.result.chain.identifiability.kept) kept += error_frame(p) == k;
    html += fmt::format("<tr><td>E_{}</td><td style='text-align:left'>{}</td><td>{}</td></tr>", k,
                        html_escape(describe_gap(run.tree, run.loop, k)), kept);
  }
  return html + "</table>";
}

std::string html_page(const LoopRun& run, const json& j, const std::vector<std::string>& notes,
                      const std::vector<std::string>& drawn) {
  auto image = [&](const std::string& name) {
    return std::find(drawn.begin(), drawn.end(), name) == drawn.end() ? ""
                                                                      : "<p><img src='" + name + ".png' alt='" + name + "'></p>";
  };
  std::string html = html_head("kinegen loop calibration report");
  html += fmt::format(
      "<h1>Calibration of {} through the loop {} &rarr; {}</h1><p>{} target poses from {}: the pose of link {} (the "
      "target) seen in the frame of link {} (the camera). Lengths in m, angles in rad.</p>",
      html_escape(run.tree.robot_name), html_escape(run.loop.chain.urdf_base), html_escape(run.loop.chain.urdf_tip),
      run.poses.size(), html_escape(run.source), html_escape(run.loop.chain.urdf_tip), html_escape(run.loop.chain.urdf_base));
  html += html_fits(j);
  html += fmt::format(
      "<p>{} identifiable parameters; pose rows weighted by their estimated levels ({:.4g} m and {:.4g} rad per "
      "coordinate).",
      j["identifiable"].get<int>(), j["pose_weights"].value("position_sigma", 0.0), j["pose_weights"].value("rotation_sigma", 0.0));
  html += html_prior_and_solve(j, "poses", notes);
  html +=
      "<h2>Residuals per posture</h2><p>The distance from each measured target position to the model's, and the angle between "
      "the rotations, before (nominal), with the registration and after calibration.</p>" +
      image("posture_position") + image("posture_rotation");
  html += html_loop(run, j) + html_parameters(j["parameters"], j["eliminated"]) + html_mounts(j["registered_mounts"]);
  html += "<h2>Correlation of the identified parameters</h2>" + image("correlation");
  if (j.contains("view")) {
    html += html_view(
        "The whole tree (grey) at the first posture, the loop's way over it (the calibrated loop blue, the nominal grey), "
        "the camera and target frames, and each pose's measured target position in the camera's frame with its "
        "residual arrow");
  }
  return html + "</body></html>\n";
}

std::string view_page(const LoopRun& run) {
  view::Scene scene = view::loop_scene_of(run.tree, run.loop, run.poses.size() ? run.poses.q.front() : Eigen::VectorXd());
  view::set_calibration(scene, run.result.chain.errors, run.result.chain.joint_terms);
  view::add_points(scene, run.poses, *numeric_robot(run.loop.chain), run.source);
  return view::page_html(scene);
}

}  // namespace

std::vector<std::string> write_loop_report(const std::string& dir_text, const LoopRun& run) {
  StagedDirectory staged(dir_text);  // every file or none
  const fs::path dir(staged.path());
  const std::vector<LoopResiduals> r = residuals(run);
  const Eigen::MatrixXd corr = correlation(run.result.chain.covariance);
  json j = loop_calibration_json(run);
  j["correlation"] = parameters_json(*numeric_robot(run.loop.chain), run.result.chain, corr)["correlation"];
  j["registered_mounts"] = mounts_json(run);
  j["unseen"] = unseen_by_loop(run.tree, run.loop);
  j["per_posture"] = per_posture_json(r);
  write_correlation_data(dir, corr);
  std::vector<std::string> drawn, missing;
  if (draw_postures(dir, "posture_position", "Target position error per posture", "mm", 1e3, r, false))
    drawn.push_back("posture_position");
  if (draw_postures(dir, "posture_rotation", "Target rotation error per posture", "mrad", 1e3, r, true))
    drawn.push_back("posture_rotation");
  if (draw_correlation(dir, run.result.chain.identifiability.kept)) drawn.push_back("correlation");
  for (const char* figure : {"posture_position", "posture_rotation", "correlation"}) {
    if (std::find(drawn.begin(), drawn.end(), figure) == drawn.end()) {
      missing.push_back(std::string("figure '") + figure + "' was not drawn: gnuplot failed or is not installed");
    }
  }
  j["plots"] = drawn;
  std::vector<std::string> notes = run.warnings;
  notes.insert(notes.end(), missing.begin(), missing.end());
  finish_report(
      staged, j, notes, [&] { return view_page(run); }, [&](const json& final) { return html_page(run, final, notes, drawn); });
  return missing;
}

}  // namespace kinegen::report
