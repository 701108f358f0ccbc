#include "kinegen/report/camera_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/scene.hpp"
#include "report_parts.hpp"

namespace kinegen::report {

namespace {

using namespace parts;

json report_json(const Robot& robot, const CameraArmCalibration& c, const CameraReport& info, const Eigen::MatrixXd& corr) {
  json views = json::array();
  for (std::size_t k = 0; k < c.view_rms_px.size(); ++k) {
    views.push_back({{"image", k < info.views.size() ? info.views[k] : ""}, {"rms_px", c.view_rms_px[k]}});
  }
  json j = {{"robot", robot.model().name},
            {"units", {{"length", to_string(robot.model().length_unit)}, {"angle", "rad"}, {"pixels", "px"}}},
            {"instrument", "cameras"},
            {"target", info.features ? "natural features" : "board"},
            {"images", info.images},
            {info.features ? "features" : "board", info.board},
            {"views", views},
            {info.features ? "unmatched_images" : "board_not_found", info.board_missing},
            {"touches", info.touches},
            {"reprojection_rms_before_px", c.rms_before_px},
            {"reprojection_rms_after_px", c.rms_after_px},
            {"touch_rms", c.touch_rms},
            {"sigma", c.arm.sigma},
            {"termination", to_string(c.arm.termination)},
            {"tool_from_camera", pose_json(c.tool_from_camera, c.tool_from_camera_stddev)},
            {"parameters", parameters_json(robot, c.arm, corr)},
            {"joint_terms", joint_terms_json(c.arm)}};
  if (info.features) {
    j["observations"] = c.observations, j["rejected_observations"] = c.rejected;
  } else {
    j["world_from_board"] = pose_json(c.world_from_target, c.world_from_target_stddev);
  }
  return j;
}

// Each view's reprojection RMS, calibrated: bars, or points beyond 200 views.
bool draw_views(const fs::path& dir, const std::vector<double>& rms) {
  std::ofstream data(dir / "views.dat");
  for (std::size_t k = 0; k < rms.size(); ++k) data << k + 1 << " " << rms[k] << "\n";
  data.close();
  const std::string style = rms.size() > 200 ? "with points pt 7 ps 0.4" : "with boxes";
  return gnuplot_png(
      dir, "views",
      "set title 'Reprojection RMS per camera view, calibrated arm'\nset xlabel 'view'\nset ylabel 'RMS (px)'\n"
      "set grid\nset style fill solid 0.6\nset boxwidth 0.6\nset yrange [0:*]\nunset key\nplot 'views.dat' using 1:2 " +
          style + "\n");
}

std::string html_pose(const char* name, const json& pose, const std::string& unit) {
  const auto& m = pose["matrix"];
  const auto& t = pose["stddev_translation"];
  const auto& r = pose["stddev_rotation_rad"];
  return fmt::format(
      "<tr><td style='text-align:left'>{}</td><td>{:.5g}</td><td>{:.5g}</td><td>{:.5g}</td><td>{:.2g}, {:.2g}, {:.2g} {}</td>"
      "<td>{:.2g}, {:.2g}, {:.2g}</td></tr>",
      name, m[0][3].get<double>(), m[1][3].get<double>(), m[2][3].get<double>(), t[0].get<double>(), t[1].get<double>(),
      t[2].get<double>(), unit, r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
}

std::string html_page(const Robot& robot, const CameraReport& info, const json& j, bool views_drawn, bool correlation_drawn) {
  const std::string unit = to_string(robot.model().length_unit);
  std::string html = html_head("kinegen calibration report (cameras)");
  const char* target = info.features ? "natural features" : "a board";
  html += fmt::format(
      "<h1>Calibration of {} from its own cameras</h1><p>{} camera views of {} ({}) from {}{}. Lengths in {}, "
      "angles in rad, image coordinates in px.</p>",
      html_escape(robot.model().name), j["views"].size(), target, html_escape(info.board), html_escape(info.images),
      info.touches ? fmt::format(", and {} touches of board corners by the tool point", info.touches) : "", unit);
  html += fmt::format(
      "<table><tr><th></th><th>reprojection RMS (px)</th></tr><tr><td style='text-align:left'>nominal arm, best mount "
      "and {}</td><td>{:.4g}</td></tr><tr><td style='text-align:left'>calibrated arm</td><td>{:.4g}</td></tr></table>",
      info.features ? "features" : "board", j["reprojection_rms_before_px"].get<double>(),
      j["reprojection_rms_after_px"].get<double>());
  if (info.touches)
    html +=
        fmt::format("<p>Touches: the tool point {:.4g} {} RMS from the board's corners.</p>", j["touch_rms"].get<double>(), unit);
  if (!info.board_missing.empty()) {
    html += info.features ? "<p>These images matched too little of the first one and were left out:</p><ul>"
                          : "<p>No board was found in these images, which were left out:</p><ul>";
    for (const auto& f : info.board_missing) html += "<li>" + html_escape(f) + "</li>";
    html += "</ul>";
  }
  if (!info.notes.empty()) {
    html += "<ul>";
    for (const auto& n : info.notes) html += "<li>" + html_escape(n) + "</li>";
    html += "</ul>";
  }
  if (views_drawn) html += "<h2>Reprojection per view</h2><p><img src='views.png' alt='views'></p>";
  html += std::string(info.features ? "<h2>The camera mount</h2>" : "<h2>The camera mount and the board</h2>") +
          "<table><tr><th></th><th>x</th><th>y</th><th>z</th><th>std. dev. (translation)</th><th>std. dev. (rotation, "
          "rad)</th></tr>" +
          html_pose("tool_from_camera (the camera mount, A_C)", j["tool_from_camera"], unit) +
          (info.features ? "" : html_pose("world_from_board", j["world_from_board"], unit)) + "</table>";
  html += html_parameters(j["parameters"]["identified"], j["parameters"]["eliminated"],
                          j["parameters"].value("choice", std::string()));
  html += html_terms(j["joint_terms"], unit);
  if (correlation_drawn)
    html += "<h2>Correlation of the identified parameters</h2><p><img src='correlation.png' alt='correlation'></p>";
  if (j.contains("view")) html += html_view("The calibrated arm (blue) over the nominal one (grey)");
  return html + "</body></html>\n";
}

}  // namespace

json pose_json(const Eigen::Isometry3d& T, const Eigen::Matrix<double, 6, 1>& sd) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return {{"matrix", rows}, {"stddev_rotation_rad", {sd[0], sd[1], sd[2]}}, {"stddev_translation", {sd[3], sd[4], sd[5]}}};
}

std::vector<std::string> write_camera_calibration_report(const std::string& dir_text, const Robot& robot,
                                                         const CameraArmCalibration& c, const CameraReport& info) {
  StagedDirectory staged(dir_text);  // every file or none
  const fs::path dir(staged.path());
  const Eigen::MatrixXd corr = correlation(c.arm.covariance);
  json j = report_json(robot, c, info, corr);
  write_correlation_data(dir, corr);
  const bool views_drawn = draw_views(dir, c.view_rms_px), correlation_drawn = draw_correlation(dir, c.arm.identifiability.kept);
  std::vector<std::string> missing;
  if (!views_drawn) missing.push_back("figure 'views' was not drawn: gnuplot failed or is not installed");
  if (!correlation_drawn) missing.push_back("figure 'correlation' was not drawn: gnuplot failed or is not installed");
  CameraReport shown = info;
  shown.notes.insert(shown.notes.end(), missing.begin(), missing.end());
  auto view_page = [&] {
    view::Scene scene = view::scene_of(robot.model());
    view::set_calibration(scene, c.arm.errors, c.arm.joint_terms);
    return view::page_html(scene);
  };
  finish_report(staged, j, shown.notes, view_page,
                [&](const json& final) { return html_page(robot, shown, final, views_drawn, correlation_drawn); });
  return missing;
}

}  // namespace kinegen::report
