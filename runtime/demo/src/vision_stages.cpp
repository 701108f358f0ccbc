// Stages 3 and 4: the stereo pair at the work pose (SIFT, Hough, calibrated
// epipolar geometry), then base-frame points, refined over further arm poses.
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "kinegen/pipelines/multiview.hpp"
#include "kinegen/pipelines/stereo_arm.hpp"
#include "stages.hpp"

namespace kinegen::demo {

StereoPair match_stereo_pair(Run& run, const World& world, const CameraCalibration& cameras) {
  Stopwatch watch;
  StereoPair s;
  s.true_left = world.true_left_pose(world.q_work);
  const Eigen::Isometry3d true_right = s.true_left * world.rig_true.right_from_left.inverse();
  sim::RenderOptions look = world.look;
  look.seed = 11;
  s.left = sim::render(world.site, world.rig_true.left, s.true_left, look);
  look.seed = 12;
  s.right = sim::render(world.site, world.rig_true.right, true_right, look);
  cv::imwrite((run.out / "left.png").string(), s.left.image);
  cv::imwrite((run.out / "right.png").string(), s.right.image);
  s.left_features = vision::detect_sift(s.left.image);
  s.right_features = vision::detect_sift(s.right.image);
  cv::imwrite((run.out / "keypoints_left.png").string(), vision::draw_keypoints(s.left.image, s.left_features.keypoints));
  cv::imwrite((run.out / "keypoints_right.png").string(), vision::draw_keypoints(s.right.image, s.right_features.keypoints));
  s.match.model = vision::MatchModel::Epipolar;
  s.match.first_camera = cameras.rig_hat.left;
  s.match.second_camera = cameras.rig_hat.right;
  s.match.second_from_first = cameras.rig_hat.right_from_left;
  s.stereo = vision::match_features(s.left_features, s.right_features, s.left.image.size(), s.match);
  cv::imwrite((run.out / "matches.png").string(), vision::draw_matches(s.left.image, s.right.image, s.stereo.inliers, 60));
  s.pixel_sigma = std::max(0.1, s.stereo.rms_error_px);
  const auto& m = s.stereo;
  run.finish("stereo correspondence", "stereo correspondence", watch,
             fmt::format("{} + {} SIFT keypoints, {} tentative, {} in Hough clusters, {} epipolar inliers", m.keypoints_first,
                         m.keypoints_second, m.tentative, m.clustered, m.inliers.size()));
  run.report["correspondence"] = {{"keypoints_left", m.keypoints_first},
                                  {"keypoints_right", m.keypoints_second},
                                  {"tentative", m.tentative},
                                  {"hough_clusters", m.clusters},
                                  {"clustered", m.clustered},
                                  {"inliers", m.inliers.size()},
                                  {"epipolar_rms_px", m.rms_error_px}};
  return s;
}

bool BaseFramePoints::consistent(std::size_t p) const {
  return multi[p].valid && tracks[p].views.size() >= 3 && multi[p].rms_reprojection_px <= 3 * residual_sigma_cut;
}

namespace {

// The camera moved 150 mm sideways or 100 mm up and down, still aimed at the
// panel centre: the further images, rendered on the true arm, with the views
// the calibrated kinematics predict.
std::vector<pipelines::FurtherImage> further_images(const World& world, const JointCalibration& joints,
                                                    const CameraCalibration& cameras, int count, int* used_poses) {
  const double offsets[][2] = {{150, 0}, {-150, 0}, {0, 100}, {0, -100}, {150, 100}, {-150, -100}};
  std::vector<pipelines::FurtherImage> out;
  *used_poses = 0;
  for (int k = 0; k < std::min(count, 6); ++k) {
    const Eigen::Vector3d eye = world.camera_work * Eigen::Vector3d(offsets[k][0], offsets[k][1], 0);
    const auto q = world.joints_for_camera(sim::look_at(eye, world.world_from_site.translation(), Eigen::Vector3d::UnitZ()));
    if (!q) continue;
    const Eigen::Isometry3d tl = world.true_left_pose(*q);
    sim::RenderOptions look = world.look;
    look.seed = 200 + 2 * k;
    const auto l = sim::render(world.site, world.rig_true.left, tl, look);
    look.seed = 201 + 2 * k;
    const auto r = sim::render(world.site, world.rig_true.right, tl * world.rig_true.right_from_left.inverse(), look);
    const auto views = pipelines::rig_views(*joints.arm, *q, joints.eps_hat, cameras.rig_hat);
    out.push_back({views[0], l.image});
    out.push_back({views[1], r.image});
    ++*used_poses;
  }
  return out;
}

bool within_3_sigma(const Eigen::Vector3d& e, const Eigen::Matrix3d& c) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  return (eig.eigenvectors().transpose() * e).cwiseQuotient(eig.eigenvalues().cwiseSqrt()).cwiseAbs().maxCoeff() <= 3;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Accuracy against the hidden ground truth; tracks the views disagree on (a
// match on an occluding edge, or a wrong match along the epipolar line) are
// rejected. Writes points.dat for the plot.
void score_points(Run& run, BaseFramePoints& b) {
  std::ofstream data(run.out / "points.dat");
  data << "# index depth_mm stereo_error_mm stereo_3sigma_mm multiview_error_mm multiview_3sigma_mm\n";
  double stereo_sq = 0, multi_sq = 0;
  std::vector<double> stereo_abs, multi_abs;
  for (std::size_t p = 0; p < b.stereo_points.size(); ++p) {
    if (!b.consistent(p)) {
      ++b.rejected;
      continue;
    }
    const Eigen::Vector3d es = b.stereo_points[p] - b.truths[p], em = b.multi[p].point - b.truths[p];
    stereo_sq += es.squaredNorm();
    multi_sq += em.squaredNorm();
    stereo_abs.push_back(es.norm());
    multi_abs.push_back(em.norm());
    b.stereo_within += within_3_sigma(es, b.stereo[p].covariance);
    b.multi_within += within_3_sigma(em, b.multi[p].covariance);
    const double s3 = 3 * std::sqrt(b.stereo[p].covariance.eigenvalues().real().maxCoeff());
    const double m3 = 3 * std::sqrt(b.multi[p].covariance.eigenvalues().real().maxCoeff());
    b.stereo_mean_sigma += s3 / 3;
    b.views_sum += static_cast<int>(b.tracks[p].views.size());
    const double depth = (b.pair_views[0].world_from_camera.inverse() * b.truths[p]).z();
    data << b.count + 1 << " " << depth << " " << es.norm() << " " << s3 << " " << em.norm() << " " << m3 << "\n";
    ++b.count;
  }
  if (b.count == 0) throw std::runtime_error("no point could be triangulated at the work pose");
  b.stereo_rms = std::sqrt(stereo_sq / b.count);
  b.multi_rms = std::sqrt(multi_sq / b.count);
  b.stereo_median = median(stereo_abs);
  b.multi_median = median(multi_abs);
  b.stereo_mean_sigma /= b.count;
}

}  // namespace

BaseFramePoints locate_base_frame_points(Run& run, const World& world, const JointCalibration& joints,
                                         const CameraCalibration& cameras, const StereoPair& pair) {
  Stopwatch watch;
  BaseFramePoints b;
  b.residual_sigma_cut = pair.pixel_sigma;
  b.pair_views = pipelines::rig_views(*joints.arm, world.q_work, joints.eps_hat, cameras.rig_hat);
  std::vector<pipelines::PairObservation> observations;
  for (const auto& m : pair.stereo.inliers) {
    const auto t = vision::triangulate(b.pair_views, {m.first_px, m.second_px}, pair.pixel_sigma);
    const auto gt = sim::ray_hit(world.site, world.rig_true.left, pair.true_left, m.first_px);
    if (!t.valid || !gt) continue;
    observations.push_back({m.first, m.first_px, m.second_px});
    b.pixels.push_back(m.first_px);
    b.stereo_points.push_back(t.point);
    b.stereo.push_back(t);
    b.truths.push_back(joints.model_from_world * *gt);  // in the calibrated model's frame
  }
  const auto further = further_images(world, joints, cameras, run.options.extra_poses, &b.used_poses);
  pipelines::MultiViewPoints multi = pipelines::refine_over_views(b.pair_views, pair.left_features, pair.left.image.size(),
                                                                  observations, further, pair.match, pair.pixel_sigma);
  b.tracks = std::move(multi.tracks);
  b.multi = std::move(multi.points);
  b.residual_sigma = multi.residual_sigma;
  const Eigen::Isometry3d tool_at_work = joints.arm->fk_errors(world.q_work, joints.eps_hat);
  auto shared = [&](const Eigen::Vector3d& point) {
    return pipelines::shared_view_covariance(tool_at_work, cameras.rig_hat, cameras.hand_eye.tool_from_camera_covariance,
                                             cameras.cameras.left.intrinsics_sigma, point);
  };
  for (auto& m : b.multi) {
    if (m.valid) m.covariance += shared(m.point);
  }
  for (auto& t : b.stereo) t.covariance += shared(t.point);
  score_points(run, b);
  run.finish("base-frame points", "base-frame points", watch,
             fmt::format("{} points: stereo {:.1f} mm RMS, {} poses {:.2f} mm RMS ({} inconsistent tracks rejected)", b.count,
                         b.stereo_rms, b.used_poses + 1, b.multi_rms, b.rejected));
  run.report["points"] = {{"count", b.count},
                          {"pixel_sigma_px", pair.pixel_sigma},
                          {"rejected_tracks", b.rejected},
                          {"stereo_rms_error_mm", b.stereo_rms},
                          {"stereo_median_error_mm", b.stereo_median},
                          {"multiview_median_error_mm", b.multi_median},
                          {"stereo_within_3_sigma", static_cast<double>(b.stereo_within) / b.count},
                          {"stereo_mean_largest_sigma_mm", b.stereo_mean_sigma},
                          {"multiview_residual_sigma_px", b.residual_sigma},
                          {"multiview_poses", b.used_poses + 1},
                          {"multiview_mean_views_per_point", static_cast<double>(b.views_sum) / b.count},
                          {"multiview_rms_error_mm", b.multi_rms},
                          {"multiview_within_3_sigma", static_cast<double>(b.multi_within) / b.count},
                          {"camera_pose_at_work", pose_json(b.pair_views[0].world_from_camera)}};
  return b;
}

}  // namespace kinegen::demo
