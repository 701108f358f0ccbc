// calibrate_arm_from_features (arm_cameras.hpp): the arm calibrated from its
// own cameras' images of whatever stands in front of it.
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "camera_checks.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/triangulation.hpp"

namespace kinegen::pipelines {

namespace kv = kinegen::vision;

namespace {

constexpr int kKeypoints = 1500;  // the strongest SIFT keypoints of each image

// Image i of the campaign: 2k is pose k's left image, 2k + 1 its right one.
const cv::Mat& image_of(const std::vector<ArmImages>& poses, std::size_t i) {
  return i % 2 == 0 ? poses[i / 2].left : poses[i / 2].right;
}

// Where the nominal arm and the rig's mount put camera `camera` at q (world from camera).
kv::View nominal_view(const Robot& robot, const kv::StereoRig& rig, const Eigen::VectorXd& q, int camera) {
  const Eigen::Isometry3d left = robot.fk(q) * rig.tool_from_left;
  return camera == 0 ? kv::View{rig.left, left} : kv::View{rig.right, left * rig.right_from_left.inverse()};
}

using Observations = std::vector<std::pair<std::size_t, Eigen::Vector2d>>;  // (image, pixel)

// Every reference keypoint's observations: its own, and its match in each
// image that matches the reference (the others go to `unmatched`).
std::vector<Observations> match_to_reference(const std::vector<ArmImages>& poses, std::vector<std::size_t>& unmatched) {
  const kv::Features reference = kv::detect_sift(poses[0].left, kKeypoints);
  if (reference.keypoints.size() < 20) {
    throw std::invalid_argument(
        fmt::format("the first pose's left image has {} SIFT keypoints (a uniform or empty image?): the "
                    "features are taken from it",
                    reference.keypoints.size()));
  }
  std::vector<Observations> tracks(reference.keypoints.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    tracks[k].push_back({0, Eigen::Vector2d(reference.keypoints[k].pt.x, reference.keypoints[k].pt.y)});
  }
  kv::MatchOptions match;
  match.model = kv::MatchModel::Fundamental;
  for (std::size_t i = 1; i < 2 * poses.size(); ++i) {
    try {
      const kv::MatchResult m =
          kv::match_features(reference, kv::detect_sift(image_of(poses, i), kKeypoints), poses[0].left.size(), match);
      for (const kv::PointMatch& p : m.inliers) tracks[p.first].push_back({i, p.second_px});
    } catch (const kv::VisionError&) {
      unmatched.push_back(i);
    }
  }
  return tracks;
}

// Refuses, before any matching, what natural features cannot calibrate: no starting mount, a pose without
// both images, too few poses, a rig of another scale, right images that repeat the left ones.
void check_feature_inputs(const Robot& robot, const kv::StereoRig& rig, const std::vector<ArmImages>& poses, int minimum_poses) {
  if (!rig.has_tool_from_left) {
    throw std::invalid_argument(
        "natural features need a starting mount: the camera file has no tool_from_left (the camera mount); give the "
        "design's value or run hand-eye");
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (poses[k].left.empty() || poses[k].right.empty()) {
      throw std::invalid_argument(fmt::format("natural features need both cameras' images at every pose; pose {} has {}", k + 1,
                                              poses[k].left.empty() ? "no left image" : "no right image"));
    }
  }
  if (static_cast<int>(poses.size()) < minimum_poses) {
    throw std::invalid_argument(fmt::format("{} arm poses, fewer than the {} needed", poses.size(), minimum_poses));
  }
  detail::check_rig_scale(robot.model(), rig);
  detail::check_distinct_stereo_images(poses);
}

}  // namespace

ArmFeatureResult calibrate_arm_from_features(const Robot& robot, const kv::StereoRig& rig, const std::vector<ArmImages>& poses,
                                             const CalibrationOptions& options, int min_views, int minimum_poses,
                                             const CameraNoise& noise) {
  check_feature_inputs(robot, rig, poses, minimum_poses);
  ArmFeatureResult out;
  const std::vector<Observations> tracks = match_to_reference(poses, out.unmatched);
  std::vector<char> seen(poses.size(), 0);  // a pose counts when an image of it other than the reference matched
  for (std::size_t i = 1; i < 2 * poses.size(); ++i)
    seen[i / 2] |= std::find(out.unmatched.begin(), out.unmatched.end(), i) == out.unmatched.end();
  const int matched = static_cast<int>(std::count(seen.begin(), seen.end(), 1));
  if (matched < minimum_poses) {
    throw std::invalid_argument(
        fmt::format("the images of {} of {} arm poses match the first pose's left image, fewer than the {} "
                    "needed: do the poses look at the same place?",
                    matched, poses.size(), minimum_poses));
  }
  CameraViews views;
  views.cameras = rig_cameras(rig);
  views.unknown_points = true;
  views.tool_from_camera = rig.tool_from_left;
  std::size_t untriangulated = 0;  // matched tracks whose rays the nominal poses do not cross in front of the cameras
  std::vector<TargetView> per_image(2 * poses.size());
  for (std::size_t i = 0; i < per_image.size(); ++i) per_image[i] = {poses[i / 2].q, static_cast<int>(i % 2), {}, {}};
  for (const Observations& track : tracks) {
    if (static_cast<int>(track.size()) < min_views) continue;
    std::vector<kv::View> cameras;
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& [image, pixel] : track) {
      cameras.push_back(nominal_view(robot, rig, poses[image / 2].q, static_cast<int>(image % 2)));
      pixels.push_back(pixel);
    }
    const kv::TriangulatedPoint start = kv::triangulate(cameras, pixels, 1.0);
    if (!start.valid) {
      ++untriangulated;
      continue;
    }
    const int feature = static_cast<int>(views.target.size());
    views.target.push_back(start.point);
    for (const auto& [image, pixel] : track) per_image[image].points.push_back(feature), per_image[image].pixels.push_back(pixel);
  }
  if (views.target.size() < 20 && untriangulated > views.target.size()) {
    throw std::invalid_argument(
        fmt::format("{} features are matched in {} images or more, but the nominal arm poses triangulate only "
                    "{} of them: are --poses, the left and right images and the camera file's "
                    "tool_from_left right?",
                    untriangulated + views.target.size(), min_views, views.target.size()));
  }
  if (views.target.size() < 20) {
    throw std::invalid_argument(
        fmt::format("only {} features of the first pose's left image are matched in {} images or more: "
                    "the scene needs texture the cameras see from every pose",
                    views.target.size(), min_views));
  }
  for (std::size_t i = 0; i < per_image.size(); ++i) {
    if (per_image[i].points.empty()) continue;
    views.views.push_back(std::move(per_image[i]));
    out.view_images.push_back(i);
  }
  out.views = views.views.size();
  out.features = views.target.size();
  views.pixel_sigma = noise.pixel_sigma;
  out.calibration = calibrate_with_cameras(robot, views, options);
  if (out.calibration.fit_check.far_outside) {
    throw std::invalid_argument("the fit is far outside its noise model: " + out.calibration.fit_check.why +
                                ". Check that the poses give each image's joint values in sorted file order and that the camera "
                                "file is this rig's");
  }
  return out;
}

}  // namespace kinegen::pipelines
