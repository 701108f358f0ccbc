// The simulated world the demo and the tests run in: the seed's stereo rig,
// and the built-in scene: textured planes (a subsea control panel with
// valve handles and markers at several depths, a calibration board) rendered
// by ray casting through the exact camera model, with ground-truth 3D for
// every pixel. Deterministic for a given seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "kinegen/vision/camera.hpp"

namespace kinegen::sim {

using vision::Camera;
using vision::StereoRig;

// The seed's set-up (section 4.7): 35 mm film format (36 x 24 mm) behind
// 100 mm lenses, 20 mm baseline, image `width` pixels wide (3:2), mild barrel
// distortion; both cameras look along the tool z axis, the left one offset in
// the tool frame as a camera bracket would put it. Lengths in `unit`
// ("mm" or "m").
StereoRig seed_rig(int width = 960, const std::string& unit = "mm");

// A rectangle in its own frame: x in [0, width], y in [0, height], z = 0, seen
// from its -z side (z points away from the viewer, as a camera's z does, so a
// texture reads left to right along x and top to bottom along y). Texture pixel
// (0, 0) is at the origin.
struct TexturedPlane {
  std::string name;
  Eigen::Isometry3d world_from_plane = Eigen::Isometry3d::Identity();
  double width = 0, height = 0;
  cv::Mat texture;  // CV_8UC3
};

// A named point of interest (a valve handle's hub, a marker centre) in the world.
struct ScenePoint {
  std::string name;
  Eigen::Vector3d world;
};

struct Scene {
  std::vector<TexturedPlane> planes;
  std::vector<ScenePoint> targets;
  cv::Vec3b background{40, 60, 30};  // BGR: dark green-blue water
};

struct RenderOptions {
  int supersampling = 3;     // samples per pixel along each axis (anti-aliasing)
  double noise_sigma = 0;    // Gaussian pixel noise, grey levels
  double blur_sigma = 0;     // Gaussian blur, pixels (defocus)
  double haze_per_unit = 0;  // underwater attenuation coefficient per length unit
  double light = 1.0;        // illumination gain (< 1: low light)
  std::uint64_t seed = 1;    // for the noise
};

struct Rendering {
  cv::Mat image;   // CV_8UC3
  cv::Mat points;  // CV_64FC3, world point seen at each pixel centre (NaN: background)
};

// Renders the scene seen by `camera` placed at world_from_camera.
Rendering render(const Scene& scene, const Camera& camera, const Eigen::Isometry3d& world_from_camera,
                 const RenderOptions& options = {});

// The world point seen at a (sub-pixel) pixel, if any: ground truth for features.
std::optional<Eigen::Vector3d> ray_hit(const Scene& scene, const Camera& camera, const Eigen::Isometry3d& world_from_camera,
                                       const Eigen::Vector2d& pixel);

// The subsea work site in the frame `world_from_site`: a control panel
// (labels, gauges, markers) in the site's y-z plane, centred on the origin and
// facing a viewer on the -x side (site z up); three valve-handle plates stand
// 60-120 (mm) in front of it; a rock wall 450 behind. Lengths in `unit`.
// Targets are the valve-handle hubs.
Scene subsea_site(const Eigen::Isometry3d& world_from_site, std::uint64_t seed, const std::string& unit = "mm");

// A site frame `distance` ahead of a camera (world_from_camera), upright: its
// x along the camera's view direction made horizontal (world z up), so that
// subsea_site's panel faces the camera.
Eigen::Isometry3d site_ahead(const Eigen::Isometry3d& world_from_camera, double distance);

// A chessboard with `inner_cols` x `inner_rows` inner corners and square size
// `square`, with a white margin of one square. Its frame is at the first inner
// corner (the corner order of cv::findChessboardCorners for this texture).
TexturedPlane chessboard(int inner_cols, int inner_rows, double square, const Eigen::Isometry3d& world_from_board);
// The inner corners in the board frame, row by row (z = 0).
std::vector<Eigen::Vector3d> chessboard_corners(int inner_cols, int inner_rows, double square);

// A camera pose at `eye` looking at `target`, the image's up along `up`
// (camera z forward, y down as in OpenCV).
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

// Camera poses for calibrating with a board: `n` views from 850-1150 mm
// (times `unit_scale`: 1e-3 for metres) at up to +-29 degrees of slant and
// random roll, aimed near the board centre, as a person calibrating would take.
std::vector<Eigen::Isometry3d> board_viewpoints(const Eigen::Isometry3d& world_from_board, int inner_cols, int inner_rows,
                                                double square, int n, std::uint64_t seed, double unit_scale = 1.0);

}  // namespace kinegen::sim
