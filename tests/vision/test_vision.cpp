// Vision: rendered scenes with ground truth, camera and hand-eye calibration,
// correspondence (SIFT + Hough + RANSAC), triangulation with uncertainty, and
// the real OpenCV sample images (opencv-doc).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <regex>

#include <sys/wait.h>

#include "process.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/sim/scene.hpp"
#include "kinegen/vision/triangulation.hpp"
#include "hand_eye_views.hpp"

namespace kv = kinegen::vision;
namespace ksim = kinegen::sim;

namespace {

using kinegen::testing::HandEyeViews;

const std::string kOpenCvData = "/usr/share/doc/opencv-doc/examples/data/";

using ksim::look_at;

// The panel site at the origin, seen by a camera 1300 mm in front of it.
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
Eigen::Isometry3d panel_camera(double dy = 0, double dz = 0, double distance = 1300) {
  return look_at({-distance, dy, dz}, {0, 0, 0}, kUp);
}

std::vector<std::optional<std::vector<Eigen::Vector2d>>> board_views(const kv::Camera& camera, const kv::Board& board,
                                                                     const std::vector<Eigen::Isometry3d>& cameras,
                                                                     const Eigen::Isometry3d& world_from_board) {
  ksim::Scene scene;
  scene.planes.push_back(ksim::chessboard(board.inner_cols, board.inner_rows, board.square, world_from_board));
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> out;
  for (const auto& c : cameras) {
    ksim::RenderOptions options;
    options.noise_sigma = 1.5;
    options.seed = out.size() + 1;
    out.push_back(kv::find_board(ksim::render(scene, camera, c, options).image, board));
  }
  return out;
}

}  // namespace

TEST(Vision, CameraModelRoundTripsThroughNormalizedCoordinates) {
  const kv::Camera c = ksim::seed_rig().left;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, c.size.width - 1), v(0, c.size.height - 1);
  std::vector<Eigen::Vector2d> px;
  for (int i = 0; i < 1000; ++i) px.emplace_back(u(rng), v(rng));
  const auto n = kv::normalized(c, px);
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d back = kv::project(c, Eigen::Vector3d(n[i].x(), n[i].y(), 1));
    ASSERT_LT((back - px[i]).norm(), 1e-9);
  }
}

TEST(Vision, RenderingIsDeterministicWithExactGroundTruth) {
  const auto rig = ksim::seed_rig();
  const ksim::Scene scene = ksim::subsea_site(Eigen::Isometry3d::Identity(), 5);
  const Eigen::Isometry3d cam = panel_camera();
  ksim::RenderOptions options;
  options.noise_sigma = 2;
  options.haze_per_unit = 3e-4;
  const auto a = ksim::render(scene, rig.left, cam, options);
  const auto b = ksim::render(scene, rig.left, cam, options);
  ASSERT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0);
  // Not blank: the panel fills the view with texture.
  cv::Mat grey;
  cv::cvtColor(a.image, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 20);
  // The ground-truth point of each pixel projects back onto the pixel.
  int checked = 0;
  for (int v = 0; v < a.points.rows; v += 37) {
    for (int u = 0; u < a.points.cols; u += 41) {
      const cv::Vec3d p = a.points.at<cv::Vec3d>(v, u);
      if (std::isnan(p[0])) continue;
      const Eigen::Vector3d in_camera = cam.inverse() * Eigen::Vector3d(p[0], p[1], p[2]);
      ASSERT_LT((kv::project(rig.left, in_camera) - Eigen::Vector2d(u, v)).norm(), 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(Vision, CameraFileRoundTripAndErrors) {
  const auto rig = ksim::seed_rig();
  const std::string path = testing::TempDir() + "/cameras.yaml";
  kv::write_camera_file(path, rig);
  const auto back = kv::read_camera_file(path);
  EXPECT_NEAR(back.left.fx, rig.left.fx, 1e-9);
  EXPECT_NEAR(back.right.distortion(1), rig.right.distortion(1), 1e-12);
  EXPECT_LT((back.right_from_left.matrix() - rig.right_from_left.matrix()).norm(), 1e-9);
  EXPECT_TRUE(back.has_tool_from_left);
  auto expect_error = [&](const std::string& text, const std::string& fragment) {
    const std::string bad = testing::TempDir() + "/bad_cameras.yaml";
    std::ofstream(bad) << text;
    try {
      kv::read_camera_file(bad);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const kv::CameraFileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  };
  const std::string good = test_support::text_of(path);
  expect_error(
      std::regex_replace(good, std::regex("focal: \\[[^\\]]*\\]"), "focal: [-1, 2]", std::regex_constants::format_first_only),
      "left.focal");
  expect_error(
      std::regex_replace(good, std::regex("rotation: \\[[0-9.e-]+"), "rotation: [3", std::regex_constants::format_first_only),
      "rotation matrix");
  expect_error(good + "\nlens: 3\n", "lens: unknown key");
  expect_error("units: {length: mm}\n", "left: missing");
  expect_error("left: [1, 2\n", "malformed YAML");
}

// A camera file in metres meets a mm robot in mm (baseline and A_C scaled,
// intrinsics untouched); an image of another size than the camera's is refused.
TEST(Vision, RigLengthUnitAndImageSize) {
  const auto rig = ksim::seed_rig();  // mm
  const kv::StereoRig m = kv::in_length_unit(rig, "m");
  EXPECT_EQ(m.length_unit, "m");
  EXPECT_NEAR(m.baseline() * 1e3, rig.baseline(), 1e-12);
  EXPECT_LT((m.tool_from_left.translation() * 1e3 - rig.tool_from_left.translation()).norm(), 1e-12);
  EXPECT_EQ(m.tool_from_left.linear(), rig.tool_from_left.linear());
  EXPECT_EQ(m.left.fx, rig.left.fx);
  const kv::StereoRig back = kv::in_length_unit(m, "mm");
  EXPECT_LT((back.right_from_left.matrix() - rig.right_from_left.matrix()).norm(), 1e-12);
  EXPECT_THROW(kv::in_length_unit(rig, "inch"), std::invalid_argument);
  const cv::Mat right_size(rig.left.size, CV_8UC3), other(cv::Size(rig.left.size.width * 2, rig.left.size.height * 2), CV_8UC3);
  EXPECT_NO_THROW(kv::check_image_size(rig.left, right_size, "a.png"));
  try {
    kv::check_image_size(rig.left, other, "b.png");
    ADD_FAILURE() << "an image of twice the size was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("b.png is"), std::string::npos) << e.what();
  }
}

TEST(Vision, CalibrationRecoversRenderedIntrinsicsAndBaseline) {
  const auto rig = ksim::seed_rig();
  const kv::Board board{9, 6, 20.0};
  const Eigen::Isometry3d world_from_board = Eigen::Isometry3d::Identity();
  // The rig moves as one: the right camera's pose follows the left's.
  const auto left_poses = ksim::board_viewpoints(world_from_board, board.inner_cols, board.inner_rows, board.square, 10, 11);
  std::vector<Eigen::Isometry3d> right_poses;
  for (const auto& p : left_poses) right_poses.push_back(p * rig.right_from_left.inverse());
  const auto left = board_views(rig.left, board, left_poses, world_from_board);
  const auto right = board_views(rig.right, board, right_poses, world_from_board);
  int found = 0;
  for (std::size_t i = 0; i < left.size(); ++i) found += left[i] && right[i];
  ASSERT_GE(found, 8);
  const auto result = kv::calibrate_stereo(board, left, right, rig.left.size, rig.right.size);
  // Focal length to 0.5 %. The principal point of a 100 mm lens on a 36 mm
  // frame (20 degree field) is weakly observable: OpenCV's own standard
  // deviation is 1-2 px at 0.03 px corner noise, so the check is against it.
  const std::pair<const kv::CameraCalibration*, kv::Camera> cameras[] = {{&result.left, rig.left}, {&result.right, rig.right}};
  for (const auto& [calibration, truth] : cameras) {
    const kv::Camera& est = calibration->camera;
    EXPECT_LT(std::abs(est.fx / truth.fx - 1), 0.005);
    EXPECT_LT(std::abs(est.fy / truth.fy - 1), 0.005);
    const Eigen::Vector4d& sigma = calibration->intrinsics_sigma;
    EXPECT_LT(std::abs(est.cx - truth.cx), std::min(3.0, 3 * sigma(2))) << "sigma " << sigma(2);
    EXPECT_LT(std::abs(est.cy - truth.cy), std::min(3.0, 3 * sigma(3))) << "sigma " << sigma(3);
    std::printf("focal %.2f (true %.2f), principal point error (%.2f, %.2f) px, sigma (%.2f, %.2f)\n", est.fx, truth.fx,
                est.cx - truth.cx, est.cy - truth.cy, sigma(2), sigma(3));
  }
  EXPECT_LT(result.left.rms_px, 0.3);
  EXPECT_NEAR(result.rig.baseline(), rig.baseline(), 0.01 * rig.baseline());
}

TEST(Vision, OpenCvSampleStereoPairsCalibrate) {
  const kv::Board board{9, 6, 1.0};  // lengths in squares
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> left, right;
  cv::Size size;
  for (int i = 1; i <= 14; ++i) {
    const std::string l = kOpenCvData + cv::format("left%02d.jpg", i), r = kOpenCvData + cv::format("right%02d.jpg", i);
    if (!std::filesystem::exists(l) || !std::filesystem::exists(r)) continue;  // pair 10 is not shipped
    const cv::Mat a = cv::imread(l, cv::IMREAD_GRAYSCALE), b = cv::imread(r, cv::IMREAD_GRAYSCALE);
    size = a.size();
    left.push_back(kv::find_board(a, board));
    right.push_back(kv::find_board(b, board));
  }
  ASSERT_EQ(left.size(), 13u) << "opencv-doc sample images missing";
  const auto result = kv::calibrate_stereo(board, left, right, size, size);
  EXPECT_LT(result.left.rms_px, 0.3);
  EXPECT_LT(result.right.rms_px, 0.3);
  EXPECT_NEAR(result.rig.baseline(), 3.33, 0.05);
}

TEST(Vision, GrafHomographyMatchesGroundTruth) {
  const cv::Mat a = cv::imread(kOpenCvData + "graf1.png"), b = cv::imread(kOpenCvData + "graf3.png");
  ASSERT_FALSE(a.empty());
  // H1to3p.xml is an OpenCV 2 era file 4.6's FileStorage cannot parse: read its 9 numbers.
  const std::string text = test_support::text_of(kOpenCvData + "H1to3p.xml");
  const std::string data = text.substr(text.find("<data>") + 6);
  std::istringstream numbers(data);
  Eigen::Matrix3d truth;
  for (int i = 0; i < 9; ++i) numbers >> truth(i / 3, i % 3);
  kv::MatchOptions options;
  options.model = kv::MatchModel::Homography;
  const auto result = kv::match_images(a, b, options);
  EXPECT_GT(result.inliers.size(), 50u);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(a.cols - 1, 0), Eigen::Vector2d(0, a.rows - 1),
                                        Eigen::Vector2d(a.cols - 1, a.rows - 1)}) {
    const Eigen::Vector2d est = (result.matrix * corner.homogeneous()).hnormalized();
    const Eigen::Vector2d gt = (truth * corner.homogeneous()).hnormalized();
    EXPECT_LT((est - gt).norm(), 2.0) << corner.transpose();
  }
}

TEST(Vision, HoughClustersKeepAConsistentSimilarity) {
  // Keypoints of one image moved by a known similarity, plus unrelated matches.
  // As in OpenCV, a keypoint angle grows with the rotation's sense in y-down pixels.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<float> x(0, 600), y(0, 400), s(2, 10), a(0, 360);
  std::vector<cv::KeyPoint> first, second;
  std::vector<cv::DMatch> matches;
  const double scale = 1.4, rot = 35;
  for (int i = 0; i < 40; ++i) {
    cv::KeyPoint k(x(rng), y(rng), s(rng), a(rng));
    const double r = rot * M_PI / 180;
    const Eigen::Vector2d p = scale * (Eigen::Rotation2Dd(r) * Eigen::Vector2d(k.pt.x, k.pt.y)) + Eigen::Vector2d(50, 20);
    cv::KeyPoint m(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(k.size * scale),
                   static_cast<float>(std::fmod(k.angle + rot, 360.0)));
    first.push_back(k);
    second.push_back(m);
    matches.emplace_back(i, i, 0.f);
  }
  for (int i = 40; i < 80; ++i) {
    first.emplace_back(x(rng), y(rng), s(rng), a(rng));
    second.emplace_back(x(rng), y(rng), s(rng), a(rng));
    matches.emplace_back(i, i, 0.f);
  }
  const auto clusters = kv::hough_clusters(first, second, matches, {600, 400}, {});
  std::size_t largest = 0;
  int true_in_largest = 0;
  for (const auto& c : clusters) {
    if (c.size() > largest) {
      largest = c.size();
      true_in_largest = static_cast<int>(std::count_if(c.begin(), c.end(), [](int m) { return m < 40; }));
    }
  }
  EXPECT_GE(true_in_largest, 30);  // the 40 consistent matches spread over at most 16 neighbouring bins
  EXPECT_GE(static_cast<double>(true_in_largest) / largest, 0.9);
}

TEST(Vision, BadImagesGiveClearErrors) {
  kv::MatchOptions options;
  EXPECT_THROW(kv::match_images(cv::Mat(), cv::Mat(10, 10, CV_8U), options), kv::VisionError);
  const cv::Mat flat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  try {
    kv::match_images(flat, flat, options);
    ADD_FAILURE() << "featureless images accepted";
  } catch (const kv::VisionError& e) {
    EXPECT_NE(std::string(e.what()).find("no SIFT features"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(kv::find_board(flat, kv::Board{9, 6, 1}).has_value());
  options.model = kv::MatchModel::Epipolar;
  const cv::Mat graf = cv::imread(kOpenCvData + "graf1.png");
  EXPECT_THROW(kv::match_images(graf, graf, options), kv::VisionError);  // no cameras for the epipolar model
}

namespace {

// A stereo pair observing random points: 0.5 px noise, the seed rig.
struct SyntheticStereo {
  kv::StereoRig rig = ksim::seed_rig();
  std::vector<kv::View> views;
  SyntheticStereo() {
    views.push_back({rig.left, Eigen::Isometry3d::Identity()});
    views.push_back({rig.right, rig.right_from_left.inverse()});
  }
};

// Error components along the covariance's principal axes, in sigmas.
Eigen::Vector3d whitened(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  return (eig.eigenvectors().transpose() * error).cwiseQuotient(eig.eigenvalues().cwiseSqrt());
}

}  // namespace

TEST(Vision, StereoTriangulationUncertaintyIsHonest) {
  const SyntheticStereo s;
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_real_distribution<double> depth(700, 1500), lateral(-0.08, 0.08);
  const int n = 5000;
  int within = 0;
  double depth_error_sq = 0;
  int at_one_metre = 0;
  for (int i = 0; i < n; ++i) {
    const double z = depth(rng);
    const Eigen::Vector3d p(lateral(rng) * z, lateral(rng) * z / 1.5, z);
    std::vector<Eigen::Vector2d> px;
    for (const auto& v : s.views) {
      px.push_back(kv::project(v.camera, Eigen::Vector3d(v.world_from_camera.inverse() * p)) +
                   Eigen::Vector2d(noise(rng), noise(rng)));
    }
    const auto t = kv::triangulate(s.views, px, 0.5);
    ASSERT_TRUE(t.valid);
    within += whitened(t.point - p, t.covariance).cwiseAbs().maxCoeff() <= 3;
    if (std::abs(z - 1000) < 100) {
      depth_error_sq += std::pow(t.point.z() - p.z(), 2);
      ++at_one_metre;
    }
  }
  const double rms_depth = std::sqrt(depth_error_sq / at_one_metre);
  std::printf("stereo, 20 mm baseline, 0.5 px: depth error at 1 m %.1f mm RMS; %.2f %% within 3 sigma on every axis\n", rms_depth,
              100.0 * within / n);
  EXPECT_GE(within, 0.99 * n);
  EXPECT_GT(rms_depth, 5.0);  // the seed's set-up: centimetre-scale depth error at 1 m
}

TEST(Vision, MultiViewBundleAdjustmentBeatsTheStereoPair) {
  // The rig at 9 arm poses spread over +-150 mm, all looking at points 1 m away.
  const kv::StereoRig rig = ksim::seed_rig();
  std::vector<kv::View> views;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      const Eigen::Isometry3d left = look_at({150.0 * i, 100.0 * j, 0}, {0, 0, 1000}, -Eigen::Vector3d::UnitY());
      views.push_back({rig.left, left});
      views.push_back({rig.right, left * rig.right_from_left.inverse()});
    }
  }
  const int centre_left = 8;  // i = j = 0
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_real_distribution<double> lateral(-60, 60), depth(950, 1050);
  std::vector<kv::Track> tracks;
  std::vector<Eigen::Vector3d> truth;
  std::vector<double> stereo_errors;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p(lateral(rng), lateral(rng), depth(rng));
    kv::Track track;
    for (int v = 0; v < static_cast<int>(views.size()); ++v) {
      track.views.push_back(v);
      track.pixels.push_back(kv::project(views[v].camera, Eigen::Vector3d(views[v].world_from_camera.inverse() * p)) +
                             Eigen::Vector2d(noise(rng), noise(rng)));
    }
    const auto stereo = kv::triangulate({views[centre_left], views[centre_left + 1]},
                                        {track.pixels[centre_left], track.pixels[centre_left + 1]}, 0.5);
    stereo_errors.push_back((stereo.point - p).norm());
    tracks.push_back(track);
    truth.push_back(p);
  }
  const auto points = kv::bundle_adjust_points(views, tracks, 0.5);
  double multi = 0, stereo = 0;
  int within = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_TRUE(points[k].valid);
    multi += (points[k].point - truth[k]).squaredNorm();
    stereo += stereo_errors[k] * stereo_errors[k];
    within += whitened(points[k].point - truth[k], points[k].covariance).cwiseAbs().maxCoeff() <= 3;
  }
  multi = std::sqrt(multi / points.size());
  stereo = std::sqrt(stereo / points.size());
  std::printf("point error at 1 m, 0.5 px: stereo pair %.2f mm RMS, 9 poses (18 views) %.3f mm RMS\n", stereo, multi);
  EXPECT_LT(multi, 1.0);
  EXPECT_GT(stereo / multi, 10.0);
  EXPECT_GE(within, 0.97 * points.size());
}

TEST(Vision, RenderedStereoMatchesAreCorrectAndTriangulateWithinTheirUncertainty) {
  const auto rig = ksim::seed_rig();
  const ksim::Scene scene = ksim::subsea_site(Eigen::Isometry3d::Identity(), 8);
  const Eigen::Isometry3d left_pose = panel_camera(30, 20, 1150);
  ksim::RenderOptions options;
  options.noise_sigma = 1.0;
  options.haze_per_unit = 2e-4;
  const auto left = ksim::render(scene, rig.left, left_pose, options);
  options.seed = 2;
  const auto right = ksim::render(scene, rig.right, left_pose * rig.right_from_left.inverse(), options);
  kv::MatchOptions match;
  match.model = kv::MatchModel::Epipolar;
  match.first_camera = rig.left;
  match.second_camera = rig.right;
  match.second_from_first = rig.right_from_left;
  const auto result = kv::match_images(left.image, right.image, match);
  ASSERT_GT(result.inliers.size(), 150u);
  const std::vector<kv::View> views{{rig.left, left_pose}, {rig.right, left_pose * rig.right_from_left.inverse()}};
  // Pixel noise of SIFT locations, estimated from the data (epipolar residuals).
  const double sigma = std::max(0.1, result.rms_error_px);
  int correct = 0, within = 0, checked = 0;
  for (const auto& m : result.inliers) {
    const auto gt = ksim::ray_hit(scene, rig.left, left_pose, m.first_px);
    ASSERT_TRUE(gt.has_value());
    // Correct: the right pixel is where the surface at the left pixel, or
    // within 2 px of it (a keypoint on an occluding edge), projects.
    bool near_truth = false;
    for (int du = -2; du <= 2 && !near_truth; ++du) {
      for (int dv = -2; dv <= 2 && !near_truth; ++dv) {
        const auto p = ksim::ray_hit(scene, rig.left, left_pose, m.first_px + Eigen::Vector2d(du, dv));
        if (!p) continue;
        const Eigen::Vector2d expected = kv::project(rig.right, Eigen::Vector3d(views[1].world_from_camera.inverse() * *p));
        near_truth = (expected - (m.second_px + Eigen::Vector2d(du, dv))).norm() < 2.0;
      }
    }
    correct += near_truth;
    const auto t = kv::triangulate(views, {m.first_px, m.second_px}, sigma);
    if (!t.valid) continue;
    ++checked;
    within += whitened(t.point - *gt, t.covariance).cwiseAbs().maxCoeff() <= 3;
  }
  std::printf("rendered pair: %zu inliers, %d correct within 2 px, %d of %d triangulated within 3 sigma (sigma %.2f px)\n",
              result.inliers.size(), correct, within, checked, sigma);
  // The rest (~3.5 %) are keypoints straddling a valve plate's edge (the right
  // camera sees the edge elsewhere) and matches onto the wrong period of a
  // repeated pattern (hazard stripes, bolts) along the epipolar line: two
  // views cannot reject them; the multi-view tracks of the demo do.
  EXPECT_GE(correct, 0.95 * result.inliers.size());
  EXPECT_GE(within, 0.95 * checked);
}

TEST(Vision, HandEyeCalibrationRecoversTheCameraMount) {
  const HandEyeViews views(12);
  const kv::StereoRig& rig = views.rig;
  const double deg = M_PI / 180;
  std::vector<Eigen::Isometry3d> tool_poses;
  std::vector<std::vector<Eigen::Vector2d>> corners;
  for (std::size_t i = 0; i < views.images.size() && corners.size() < 10; ++i) {
    const auto found = kv::find_board(views.images[i], views.board);
    if (!found) continue;
    tool_poses.push_back(views.robot->fk(views.q[i]));
    corners.push_back(*found);
  }
  ASSERT_GE(corners.size(), 8u);
  const auto result = kv::calibrate_hand_eye(rig.left, views.board, tool_poses, corners);
  const Eigen::Isometry3d error = rig.tool_from_left.inverse() * result.tool_from_camera;
  const double angle = Eigen::AngleAxisd(error.linear()).angle() / deg;
  std::printf("hand-eye: %d views, refined A_C error %.3f mm, %.4f deg, rms %.3f px; by method:", result.views,
              error.translation().norm(), angle, result.rms_px);
  for (const auto& [name, pose] : result.by_method) {
    std::printf(" %s %.2f mm", name.c_str(), (rig.tool_from_left.inverse() * pose).translation().norm());
  }
  std::printf("\n");
  EXPECT_LT(error.translation().norm(), 0.5);
  EXPECT_LT(angle, 0.05);
  EXPECT_LT(result.rms_px, 0.2);
}
