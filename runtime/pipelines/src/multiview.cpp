#include "kinegen/pipelines/multiview.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace kinegen::pipelines {

namespace kv = kinegen::vision;

MultiViewPoints refine_over_views(const std::vector<kv::View>& pair, const kv::Features& left_features, cv::Size left_size,
                                  const std::vector<PairObservation>& observations, const std::vector<FurtherImage>& further,
                                  const kv::MatchOptions& match, double pixel_sigma) {
  // Each point's observations (view index -> pixel); views 0 and 1 are the pair.
  std::vector<std::map<int, Eigen::Vector2d>> observed;
  std::map<int, int> point_of_keypoint;
  for (const auto& o : observations) {
    point_of_keypoint[o.left_keypoint] = static_cast<int>(observed.size());
    observed.push_back({{0, o.left_px}, {1, o.right_px}});
  }
  std::vector<kv::View> views = pair;
  for (const FurtherImage& f : further) {
    const int index = static_cast<int>(views.size());
    views.push_back(f.view);
    kv::MatchOptions track = match;
    track.second_camera = f.view.camera;
    track.second_from_first = f.view.world_from_camera.inverse() * pair[0].world_from_camera;
    try {
      const auto matched = kv::match_features(left_features, kv::detect_sift(f.image), left_size, track);
      for (const auto& m : matched.inliers) {
        auto it = point_of_keypoint.find(m.first);
        if (it != point_of_keypoint.end()) observed[it->second][index] = m.second_px;
      }
    } catch (const kv::VisionError&) {
      // This view sees too little of the scene; the others still count.
    }
  }
  MultiViewPoints out;
  out.tracks.resize(observed.size());
  for (std::size_t p = 0; p < observed.size(); ++p) {
    for (const auto& [v, px] : observed[p]) {
      out.tracks[p].views.push_back(v);
      out.tracks[p].pixels.push_back(px);
    }
  }
  out.residual_sigma = pixel_sigma;
  out.points = kv::bundle_adjust_points(views, out.tracks, pixel_sigma, &out.residual_sigma);
  // The camera poses (kinematics + A_C) are not exact: the residuals say how
  // much noise the observations really carry; scale the covariances to it.
  const double variance_factor = std::max(1.0, std::pow(out.residual_sigma / pixel_sigma, 2));
  for (auto& m : out.points) m.covariance *= variance_factor;
  return out;
}

Eigen::Matrix3d shared_view_covariance(const Eigen::Isometry3d& base_from_tool, const kv::StereoRig& rig,
                                       const Eigen::Matrix<double, 6, 6>& mount, const Eigen::Vector4d& s,
                                       const Eigen::Vector3d& point) {
  Eigen::Matrix<double, 6, 6> shared = mount;
  const Eigen::Matrix3d pp_rotation =
      Eigen::Vector3d(std::pow(s(3) / rig.left.fy, 2), std::pow(s(2) / rig.left.fx, 2), 0).asDiagonal();
  shared.topLeftCorner<3, 3>() += rig.tool_from_left.linear() * pp_rotation * rig.tool_from_left.linear().transpose();
  return kv::mount_covariance(base_from_tool, rig.tool_from_left, shared, point);
}

}  // namespace kinegen::pipelines
