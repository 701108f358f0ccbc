// The demo's report: the marked target image, the plots (gnuplot, as the
// seed's figures), report.json and report.html, written atomically.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/report/parameter_table.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/scene.hpp"
#include "stages.hpp"

namespace kinegen::demo {

namespace {

namespace fs = std::filesystem;

bool gnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  return report::gnuplot_png(dir, name, script);
}

void draw_target(const fs::path& out, const World& world, const StereoPair& pair, const TargetAndIk& t, const Execution& e) {
  cv::Mat marked = pair.left.image.clone();
  cv::drawMarker(marked, cv::Point2d(t.pick.x(), t.pick.y()), cv::Scalar(0, 255, 0), cv::MARKER_CROSS, 40, 2, cv::LINE_AA);
  const Eigen::Vector2d reached_px = vision::project(world.rig_true.left, Eigen::Vector3d(pair.true_left.inverse() * e.reached));
  cv::drawMarker(marked, cv::Point2d(reached_px.x(), reached_px.y()), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS, 24, 2,
                 cv::LINE_AA);
  cv::putText(marked, "target (green) / true tool (red)", {20, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(255, 255, 255), 2,
              cv::LINE_AA);
  cv::imwrite((out / "target.png").string(), marked);
}

struct Plots {
  bool calibration = false, points = false;
};

Plots plot(const fs::path& out) {
  Plots p;
  p.calibration =
      gnuplot(out, "calibration_errors",
              "set title 'Tool position error on held-out poses (true arm vs model)'\n"
              "set xlabel 'pose'\nset ylabel 'error (mm)'\nset logscale y\nset grid\n"
              "set style fill solid 0.6\nset boxwidth 0.4\n"
              "plot 'calibration_errors.dat' using ($1-0.2):2 with boxes title 'nominal model', '' using ($1+0.2):3 with boxes "
              "title 'calibrated model'\n");
  p.points = gnuplot(out, "points",
                     "set title 'Triangulated panel points against ground truth'\n"
                     "set xlabel 'depth from the left camera (mm)'\nset ylabel 'error (mm)'\nset logscale y\n"
                     "set grid\nplot 'points.dat' using 2:3 with points pt 7 ps 0.5 title 'stereo pair: error', "
                     "'' using 2:4 with points pt 1 ps 0.5 title 'stereo pair: 3 sigma (largest axis)', "
                     "'' using 2:5 with points pt 7 ps 0.5 title 'multi-view: error', "
                     "'' using 2:6 with points pt 1 ps 0.5 title 'multi-view: 3 sigma'\n");
  return p;
}

std::string html_head(const Run& run, const Execution& e) {
  std::string html = R"(<!doctype html><html><head><meta charset="utf-8"><title>kinegen: TA-40 calibrated vision pipeline</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}img{max-width:100%;border:1px solid #ccc}
table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{background:#eee}.pair img{width:49%}h2{border-bottom:2px solid #468;margin-top:1.6em}.big{font-size:130%}</style></head><body>
)";
  html += fmt::format(
      "<h1>TA-40: from an image point to the tool on the target</h1><p>Simulated subsea work site, seed {}; the "
      "arm's kinematic errors, the cameras and their mount are hidden from every estimation step. Lengths in mm. "
      "Total run time {:.1f} s.</p>",
      run.options.seed, run.total.seconds());
  html += fmt::format(
      "<p class='big'>The true tool lands <b>{:.2f} mm</b> from the operator's target; the nominal pipeline "
      "(no calibration, stereo only) misses by <b>{:.1f} mm</b> ({:.0f}x worse).</p>",
      e.calibrated_miss, e.nominal_miss, e.nominal_miss / e.calibrated_miss);
  html += "<table><tr><th>stage</th><th>time (s)</th><th style='text-align:left'>result</th></tr>";
  for (const auto& s : run.stages) {
    html += fmt::format("<tr><td style='text-align:left'>{}</td><td>{:.1f}</td><td style='text-align:left'>{}</td></tr>", s.name,
                        s.seconds, s.figure);
  }
  return html + "</table>";
}

// The hidden arm sags (joint compliance under gravity): which joint terms the
// cross-validation kept, and the identified compliance against the truth.
std::string html_sag(const World& world, const JointCalibration& j) {
  std::string html =
      "<p>The hidden arm also sags under gravity, as a hydraulic arm does; no geometric error explains "
      "that. Cross-validated position RMS of the candidate joint terms (5 folds of the campaign):";
  for (const auto& t : j.identified.term_selection) {
    html += fmt::format(" {} {:.3f} mm{};", t.name, t.cv_rms, t.chosen ? " (kept)" : "");
  }
  html.back() = '.';
  const JointTerms& found = j.identified.joint_terms;
  if (found.compliance.size() == 6) {
    html += " Compliance per joint, identified (true), 1e-7 rad per unit mass and mm:";
    for (int i = 0; i < 6; ++i) {
      html += fmt::format(" {:.2f} ({:.2f}){}", found.compliance[i] * 1e7, world.sag_true.compliance[i] * 1e7, i < 5 ? "," : ".");
    }
  }
  return html + "</p>";
}

// Stages 1 and 2 from the arm's own cameras: the lab, then the site's board.
std::string html_self_calibration(const World& world, const JointCalibration& j, const CameraCalibration& c, const Plots& plots) {
  std::string html = fmt::format(
      "<h2>1. The cameras in the lab</h2><p>Zhang's method on {} board views per camera: left RMS {:.3f} px, "
      "right {:.3f} px; focal {:.1f} px (true {:.1f}); baseline {:.3f} mm (true {:.3f}).</p><img src='board_left.png' "
      "style='width:45%'><h2>2. The joints from the arm's own cameras (no tracker)</h2><p>A 9x6 board stands on the site "
      "in front of the arm. Both cameras see it from {} arm poses, planned on the nominal arm to keep it in view and in focus "
      "(D-optimal with the board and the mount unknown); the tool point touches three of its corners, twice each ({} "
      "touches). The arm's errors, its sag (joint compliance), the camera mount (A_C) and the board's pose are identified "
      "together "
      "from {} camera views: corner reprojection RMS {:.3f} px with the nominal arm and its best mount and board, {:.3f} px "
      "calibrated. On {} held-out poses the true tool is {:.2f} mm RMS from the nominal model and <b>{:.3f} mm</b> "
      "(max {:.3f}) from the calibrated one, in the calibrated model's frame (the board's unknown pose absorbs the base "
      "error, so the model's frame is the board's). A_C puts the calibrated camera within {:.3f} mm and {:.4f} deg of the "
      "true one; the bracket's drawing value is off by {:.2f} mm and {:.2f} deg.</p>",
      c.cameras.left.view_rms_px.size(), c.cameras.left.rms_px, c.cameras.right.rms_px, c.rig_hat.left.fx, world.rig_true.left.fx,
      c.rig_hat.baseline(), world.rig_true.baseline(), j.poses, j.touches, j.views, j.reprojection_before_px,
      j.reprojection_after_px, j.held_out, j.nominal.rms, j.calibrated.rms, j.calibrated.max, c.mount_error_mm, c.mount_error_deg,
      c.design_error_mm, c.design_error_deg);
  if (plots.calibration)
    html += "<img src='site_board_left.png' style='width:45%'> <img src='calibration_errors.png' style='width:50%'>";
  const JointTerms& found = j.identified.joint_terms;
  const JointTerms& sd = j.identified.joint_terms_stddev;
  if (found.compliance.size() == 6 && sd.compliance.size() == 6) {
    html +=
        "<p>Compliance per joint, identified (true), 1e-7 rad per unit mass and mm (a joint whose sag moves nothing the "
        "views see, e.g. about a vertical axis, is not identifiable):";
    for (int i = 0; i < 6; ++i) {
      const std::string value = sd.compliance[i] > 0 ? fmt::format("{:.2f}", found.compliance[i] * 1e7) : "not identifiable";
      html += fmt::format(" {} ({:.2f}){}", value, world.sag_true.compliance[i] * 1e7, i < 5 ? "," : ".");
    }
    html += "</p>";
  }
  html += fmt::format(
      "<details><summary>Identified parameters against the hidden truth, and what the cameras cannot identify, "
      "and why ({} of {} parameters are identifiable)</summary>",
      j.identified.identifiability.kept.size(), j.eps_hat.size());
  return html + report::parameter_tables_html(*world.robot, j.identified, &world.eps_true) + "</details>";
}

std::string html_calibration(const World& world, const JointCalibration& j, const CameraCalibration& c, const Plots& plots) {
  if (j.instrument == "cameras") return html_self_calibration(world, j, c, plots);
  std::string html = fmt::format(
      "<h2>1. Joint calibration</h2><p>{} planned poses (observability O1), tool poses measured "
      "(laser tracker with a 6-DOF probe, {:.2f} mm noise); {} of {} error parameters identifiable and estimated. On {} held-out "
      "poses the tool "
      "position error drops from {:.2f} mm to {:.3f} mm RMS (max {:.2f} -> {:.3f}).</p>",
      j.poses, j.noise, j.identified.identifiability.kept.size(), j.eps_hat.size(), j.held_out, j.nominal.rms, j.calibrated.rms,
      j.nominal.max, j.calibrated.max);
  html += html_sag(world, j);
  if (plots.calibration) html += "<img src='calibration_errors.png' alt='calibration errors'>";
  html += "<details><summary>Identified parameters against the hidden truth</summary>" +
          report::parameter_tables_html(*world.robot, j.identified, &world.eps_true) +
          "<p>The eliminated parameters are not identifiable from pose measurements; their effect is absorbed by "
          "the identified ones (see <code>kinegen model ta40 --measure pose</code>), so an identified value differs from its "
          "true one by what it absorbs, well beyond its standard deviation: the figure that matters is the held-out "
          "tool error above.</p></details>";
  html += fmt::format(
      "<h2>2. Cameras and hand-eye</h2><p>Zhang's method on {} board views per camera: left RMS "
      "{:.3f} px, right {:.3f} px; focal {:.1f} px (true {:.1f}); baseline {:.3f} mm (true {:.3f}). Hand-eye from "
      "{} arm poses (poses from the calibrated kinematics): A_C within {:.3f} mm and {:.4f} deg of the truth; "
      "the bracket's drawing value is off by {:.2f} mm and {:.2f} deg.</p><img src='board_left.png' style='width:45%'>",
      c.cameras.left.view_rms_px.size(), c.cameras.left.rms_px, c.cameras.right.rms_px, c.rig_hat.left.fx, world.rig_true.left.fx,
      c.rig_hat.baseline(), world.rig_true.baseline(), c.hand_eye.views, c.mount_error_mm, c.mount_error_deg, c.design_error_mm,
      c.design_error_deg);
  return html;
}

std::string html_vision(const StereoPair& s, const BaseFramePoints& b, const Plots& plots) {
  std::string html =
      "<h2>3. The stereo pair at the work site</h2><div class='pair'><img src='left.png'> <img src='right.png'></div>";
  html += fmt::format(
      "<p>SIFT: {} and {} keypoints:</p><div class='pair'><img src='keypoints_left.png'> "
      "<img src='keypoints_right.png'></div><p>{} tentative matches (ratio test), {} in Hough clusters, {} "
      "consistent with the calibrated epipolar geometry (RMS {:.2f} px); numbered match lines:</p>"
      "<img src='matches.png'>",
      s.stereo.keypoints_first, s.stereo.keypoints_second, s.stereo.tentative, s.stereo.clustered, s.stereo.inliers.size(),
      s.stereo.rms_error_px);
  html += fmt::format(
      "<h2>4. Points in the base frame and the multi-view refinement</h2><p>{} points. With the "
      "stereo pair alone (20 mm baseline) the error is {:.1f} mm RMS; with {} arm poses ({:.1f} views per point on "
      "average, camera poses from the calibrated kinematics, Ceres bundle adjustment of the points) it is {:.2f} "
      "mm. Within their predicted 3-sigma bounds: stereo {:.1f} %, multi-view {:.1f} %.</p>",
      b.count, b.stereo_rms, b.used_poses + 1, static_cast<double>(b.views_sum) / b.count, b.multi_rms,
      100.0 * b.stereo_within / b.count, 100.0 * b.multi_within / b.count);
  if (plots.points) html += "<img src='points.png' alt='point errors'>";
  return html;
}

std::string html_reach(const TargetAndIk& t, const Execution& e) {
  std::string html = fmt::format(
      "<h2>5-6. The operator's target, IK and execution</h2><p>Target: {} at pixel ({:.0f}, {:.0f}); estimated "
      "point {:.2f} mm from the true surface point. IK ({}): {} solutions on the calibrated arm, the chosen one "
      "(the robot file's preferences, within the joint limits, nearest to the work pose) commands q = [{:.3f}] deg.</p>"
      "<p class='big'>On the true arm the tool lands {:.2f} mm from the target; nominal pipeline: {:.1f} mm "
      "({}).</p><img src='target.png'>",
      t.target_name, t.pick.x(), t.pick.y(), (t.target_point - t.truth_point).norm(), to_string(t.ik.method),
      t.ik.solutions.size(), fmt::join(std::vector<double>(t.q_command.data(), t.q_command.data() + t.q_command.size()), ", "),
      e.calibrated_miss, e.nominal_miss, e.nominal_status);
  html +=
      "<h2>From the demo to a real arm</h2><p>Provide the robot file (DH table), a measurement campaign "
      "(<code>kinegen calibrate</code>), board images for <code>kinegen calibrate-cameras</code>, and use "
      "<code>kinegen reach</code> with a real stereo pair.</p></body></html>\n";
  return html;
}

// The 3D page (kinegen view) of the arm at its work pose: the calibrated arm
// over the nominal one, the operator's target and every IK solution of it.
bool write_view(const Run& run, const World& world, const Results& r) {
  if (!view::page_available()) return false;
  view::Scene scene = view::scene_of(world.robot->model());
  view::set_calibration(scene, r.joints.eps_hat, r.joints.identified.joint_terms);
  scene.q = world.q_work;
  if (r.target.chosen >= 0) {
    view::set_solutions(scene, r.joints.arm->fk_errors(r.target.q_command, r.joints.eps_hat), r.target.ik, r.target.chosen);
  }
  write_file_atomically((run.out / "view.html").string(), view::page_html(scene));
  return true;
}

std::string html_view() {
  return "<h2>The arm in 3D</h2><p>The calibrated arm (blue) over the nominal one (grey) at the work pose, the target "
         "and every IK solution as a ghost (green the chosen one); drag to turn (<a href='view.html'>full page</a>).</p>"
         "<iframe src='view.html' title='kinegen view' style='width:100%;height:640px;border:1px solid #ccc'></iframe>";
}

}  // namespace

void write_report(Run& run, const World& world, const Results& r) {
  draw_target(run.out, world, r.pair, r.target, r.execution);
  const Plots plots = plot(run.out);
  json stage_list = json::array();
  for (const auto& s : run.stages) stage_list.push_back({{"stage", s.name}, {"seconds", s.seconds}, {"figure", s.figure}});
  run.report["stages"] = stage_list;
  run.report["total_seconds"] = run.total.seconds();
  run.report["images"] = {"left.png",    "right.png",  "keypoints_left.png", "keypoints_right.png",
                          "matches.png", "target.png", "board_left.png"};
  if (plots.calibration) run.report["images"].push_back("calibration_errors.png");
  if (r.joints.instrument == "cameras") run.report["images"].push_back("site_board_left.png");
  if (plots.points) run.report["images"].push_back("points.png");
  const bool view = write_view(run, world, r);
  if (view) run.report["view"] = "view.html";
  write_file_atomically((run.out / "report.json").string(), run.report.dump(2) + "\n");
  std::string reach = html_reach(r.target, r.execution);
  if (view) reach.insert(reach.find("<h2>From the demo"), html_view());
  write_file_atomically((run.out / "report.html").string(), html_head(run, r.execution) +
                                                                html_calibration(world, r.joints, r.cameras, plots) +
                                                                html_vision(r.pair, r.points, plots) + reach);
}

}  // namespace kinegen::demo
