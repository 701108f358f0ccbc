#include "kinegen/vision/camera_calibration.hpp"

#include <algorithm>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "kinegen/vision/correspondence.hpp"
#include "kinegen/codegen/so3.hpp"

namespace kinegen::vision {

std::vector<Eigen::Vector3d> Board::corners() const {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < inner_rows; ++i) {
    for (int j = 0; j < inner_cols; ++j) out.emplace_back(j * square, i * square, 0);
  }
  return out;
}

namespace {

cv::Mat grey_of(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  return grey;
}

double intensity(const cv::Mat& grey, const cv::Point2f& p) {
  cv::Mat patch;
  cv::getRectSubPix(grey, {3, 3}, p, patch, CV_32F);
  return cv::mean(patch)[0];
}

std::vector<cv::Point3f> object_points(const Board& board) {
  std::vector<cv::Point3f> out;
  for (const auto& c : board.corners()) out.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), 0.f);
  return out;
}

std::vector<cv::Point2f> to_cv(const std::vector<Eigen::Vector2d>& px) {
  std::vector<cv::Point2f> out;
  for (const auto& p : px) out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  return out;
}

}  // namespace

std::optional<std::vector<Eigen::Vector2d>> find_board(const cv::Mat& image, const Board& board) {
  if (image.empty()) throw VisionError("the image is empty or unreadable");
  const cv::Mat grey = grey_of(image);
  const cv::Size pattern(board.inner_cols, board.inner_rows);
  std::vector<cv::Point2f> corners;
  // Detection by the sector-based detector (Duda and Frese 2018): a
  // predictable run time, where the classic detector can spend seconds on a
  // board seen at a slant; then the classic saddle-point refinement, which
  // measured 3x more accurate on rendered boards (0.03 px against 0.1 px).
  if (!cv::findChessboardCornersSB(grey, pattern, corners, cv::CALIB_CB_NORMALIZE_IMAGE)) return std::nullopt;
  // Refinement window: a third of the smallest corner spacing, between 2 and 11 pixels.
  double spacing = 1e9;
  for (int i = 0; i < board.inner_rows; ++i) {
    for (int j = 0; j + 1 < board.inner_cols; ++j) {
      spacing = std::min<double>(spacing, cv::norm(corners[i * board.inner_cols + j + 1] - corners[i * board.inner_cols + j]));
    }
  }
  const int half = std::clamp(static_cast<int>(spacing / 3), 2, 11);
  cv::cornerSubPix(grey, corners, {half, half}, {-1, -1},
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
  // A board with an odd number of squares along one side only looks different
  // when turned by 180 degrees: put the black square outside corner 0.
  if ((board.inner_cols + board.inner_rows) % 2 == 1) {
    const cv::Point2f c0 = corners[0];
    const cv::Point2f along = corners[1] - c0, across = corners[board.inner_cols] - c0;
    const double outside = intensity(grey, c0 - 0.5f * along - 0.5f * across);
    const double beside = intensity(grey, c0 + 0.5f * along - 0.5f * across);
    if (outside > beside) std::reverse(corners.begin(), corners.end());
  }
  std::vector<Eigen::Vector2d> out;
  for (const auto& c : corners) out.emplace_back(c.x, c.y);
  return out;
}

namespace {

// Two views whose corners lie within half a pixel of each other carry the same
// information (the same image twice, or a board that did not move).
void expect_distinct_views(const std::vector<std::vector<Eigen::Vector2d>>& views) {
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t j = i + 1; j < views.size(); ++j) {
      double sum = 0;
      for (std::size_t k = 0; k < views[i].size(); ++k) sum += (views[i][k] - views[j][k]).squaredNorm();
      if (std::sqrt(sum / views[i].size()) < 0.5) {
        throw VisionError(
            fmt::format("board views {} and {} are the same image (corners within 0.5 px): move or tilt the "
                        "board between views",
                        i + 1, j + 1));
      }
    }
  }
}

// Zhang's method needs the board at different tilts: with every board plane
// parallel the focal length trades against the distance.
void expect_tilted_views(const std::vector<Eigen::Isometry3d>& camera_from_board) {
  double largest = 0;
  for (const auto& a : camera_from_board) {
    for (const auto& b : camera_from_board) {
      const double cosine = std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0);
      largest = std::max(largest, std::acos(cosine) * 180 / M_PI);
    }
  }
  if (largest < 5) {
    throw VisionError(
        fmt::format("the board planes of all views are within {:.1f} degrees of each other; tilt the board by "
                    "at least 5 degrees between views so that the focal length is observable",
                    largest));
  }
}

}  // namespace

CameraCalibration calibrate_camera(const Board& board, const std::vector<std::vector<Eigen::Vector2d>>& views,
                                   cv::Size image_size, bool estimate_k3) {
  if (views.size() < 3) {
    throw VisionError(
        fmt::format("camera calibration needs at least 3 board views (8 or more give good intrinsics), got {}", views.size()));
  }
  expect_distinct_views(views);
  std::vector<std::vector<cv::Point3f>> objects(views.size(), object_points(board));
  std::vector<std::vector<cv::Point2f>> images;
  for (const auto& v : views) images.push_back(to_cv(v));
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  CameraCalibration out;
  cv::Mat sigma_intrinsics, sigma_extrinsics, view_errors;
  out.rms_px = cv::calibrateCamera(objects, images, image_size, k, d, rvecs, tvecs, sigma_intrinsics, sigma_extrinsics,
                                   view_errors, estimate_k3 ? 0 : cv::CALIB_FIX_K3);
  for (int i = 0; i < 4; ++i) out.intrinsics_sigma(i) = sigma_intrinsics.at<double>(i);
  out.camera = Camera::from_opencv(image_size, k, d);
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(objects[i], rvecs[i], tvecs[i], k, d, projected);
    double sum = 0;
    for (std::size_t j = 0; j < projected.size(); ++j) sum += std::pow(cv::norm(projected[j] - images[i][j]), 2);
    out.view_rms_px.push_back(std::sqrt(sum / projected.size()));
    out.camera_from_board.push_back(isometry_from_opencv(rvecs[i], tvecs[i]));
  }
  expect_tilted_views(out.camera_from_board);
  return out;
}

StereoCalibration calibrate_stereo(const Board& board, const std::vector<std::optional<std::vector<Eigen::Vector2d>>>& left,
                                   const std::vector<std::optional<std::vector<Eigen::Vector2d>>>& right, cv::Size left_size,
                                   cv::Size right_size, bool estimate_k3) {
  if (left.size() != right.size()) {
    throw VisionError(fmt::format("stereo calibration needs image pairs: {} left and {} right images", left.size(), right.size()));
  }
  std::vector<std::vector<Eigen::Vector2d>> lv, rv;
  std::vector<std::vector<cv::Point2f>> lp, rp;
  for (std::size_t i = 0; i < left.size(); ++i) {
    if (left[i]) lv.push_back(*left[i]);
    if (right[i]) rv.push_back(*right[i]);
    if (left[i] && right[i]) {
      lp.push_back(to_cv(*left[i]));
      rp.push_back(to_cv(*right[i]));
    }
  }
  StereoCalibration out;
  out.left = calibrate_camera(board, lv, left_size, estimate_k3);
  out.right = calibrate_camera(board, rv, right_size, estimate_k3);
  if (lp.size() < 3)
    throw VisionError(fmt::format("stereo calibration needs at least 3 pairs that both see the board, got {}", lp.size()));
  std::vector<std::vector<cv::Point3f>> objects(lp.size(), object_points(board));
  cv::Mat k1(out.left.camera.camera_matrix()), d1 = out.left.camera.distortion_mat();
  cv::Mat k2(out.right.camera.camera_matrix()), d2 = out.right.camera.distortion_mat();
  cv::Mat r, t, e, f;
  out.stereo_rms_px = cv::stereoCalibrate(objects, lp, rp, k1, d1, k2, d2, left_size, r, t, e, f, cv::CALIB_FIX_INTRINSIC);
  out.pairs = static_cast<int>(lp.size());
  out.rig.left = out.left.camera;
  out.rig.right = out.right.camera;
  out.rig.right_from_left = isometry_from_opencv(r, t);
  const double distance = out.left.camera_from_board.front().translation().norm();
  if (out.rig.right_from_left.translation().norm() < 1e-3 * distance) {
    throw VisionError("the stereo baseline is zero: the left and right images show the board from the same place");
  }
  return out;
}

Eigen::Isometry3d camera_from_board(const Camera& camera, const Board& board, const std::vector<Eigen::Vector2d>& corners) {
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object_points(board), to_cv(corners), cv::Mat(camera.camera_matrix()), camera.distortion_mat(), rvec, tvec)) {
    throw VisionError("solvePnP failed on the board corners");
  }
  return isometry_from_opencv(rvec, tvec);
}

namespace {

// Corner reprojection for the joint hand-eye refinement.
struct HandEyeCornerCost {
  const Camera* camera;
  Eigen::Isometry3d tool_from_base;
  Eigen::Vector3d corner;
  Eigen::Vector2d observed;

  template <typename T>
  bool operator()(const T* tool_cam, const T* base_board, T* residual) const {
    const T x[3] = {T(corner.x()), T(corner.y()), T(corner.z())};
    T base[3];
    ceres::AngleAxisRotatePoint(base_board, x, base);
    for (int i = 0; i < 3; ++i) base[i] += base_board[3 + i];
    Eigen::Matrix<T, 3, 1> tool;
    for (int i = 0; i < 3; ++i) {
      tool(i) = T(tool_from_base.translation()(i));
      for (int j = 0; j < 3; ++j) tool(i) += T(tool_from_base.linear()(i, j)) * base[j];
    }
    const T rel[3] = {tool(0) - tool_cam[3], tool(1) - tool_cam[4], tool(2) - tool_cam[5]};
    const T inverse_rotation[3] = {-tool_cam[0], -tool_cam[1], -tool_cam[2]};
    T cam[3];
    ceres::AngleAxisRotatePoint(inverse_rotation, rel, cam);
    const Eigen::Matrix<T, 2, 1> px = project(*camera, Eigen::Matrix<T, 3, 1>(cam[0], cam[1], cam[2]));
    residual[0] = px(0) - T(observed.x());
    residual[1] = px(1) - T(observed.y());
    return true;
  }
};

void to_params(const Eigen::Isometry3d& pose, double* p) {
  const Eigen::Vector3d v = so3::log(pose.linear());
  for (int i = 0; i < 3; ++i) {
    p[i] = v(i);
    p[3 + i] = pose.translation()(i);
  }
}

Eigen::Isometry3d from_params(const double* p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d v(p[0], p[1], p[2]);
  pose.linear() = so3::exp(v);
  pose.translation() = Eigen::Vector3d(p[3], p[4], p[5]);
  return pose;
}

// The poses must make A_C observable and belong to the images: relative
// rotations about at least two axes, and each turning the camera by the angle
// it turns the tool (AX = XB).
void check_hand_eye_views(const std::vector<Eigen::Isometry3d>& base_from_tool,
                          const std::vector<Eigen::Isometry3d>& cam_from_board) {
  double spread = 0;
  for (std::size_t i = 1; i < base_from_tool.size(); ++i) {
    const Eigen::AngleAxisd a((base_from_tool[0].linear().transpose() * base_from_tool[i].linear()));
    for (std::size_t j = 1; j < i; ++j) {
      const Eigen::AngleAxisd b((base_from_tool[0].linear().transpose() * base_from_tool[j].linear()));
      if (a.angle() > 1e-3 && b.angle() > 1e-3) spread = std::max(spread, a.axis().cross(b.axis()).norm());
    }
  }
  if (spread < 0.05) {
    throw VisionError(
        "hand-eye calibration: the arm poses rotate about (nearly) one axis; the camera mount is not observable "
        "(use poses that rotate about at least two different axes)");
  }
  for (std::size_t i = 1; i < base_from_tool.size(); ++i) {
    const double arm = Eigen::AngleAxisd(base_from_tool[0].linear().transpose() * base_from_tool[i].linear()).angle();
    const double cam = Eigen::AngleAxisd(cam_from_board[0].linear() * cam_from_board[i].linear().transpose()).angle();
    if (std::abs(arm - cam) > 5 * M_PI / 180) {
      throw VisionError(
          fmt::format("hand-eye calibration: between views 1 and {} the arm turns {:.1f} degrees but the "
                      "camera's view of the board {:.1f}: the images and the poses do not belong together",
                      i + 1, arm * 180 / M_PI, cam * 180 / M_PI));
    }
  }
}

// OpenCV's five closed-form solutions of AX = XB, by method name.
std::map<std::string, Eigen::Isometry3d> hand_eye_closed_forms(const std::vector<Eigen::Isometry3d>& base_from_tool,
                                                               const std::vector<Eigen::Isometry3d>& cam_from_board) {
  auto mat = [](const auto& m) {
    cv::Mat out(m.rows(), m.cols(), CV_64F);
    for (int i = 0; i < m.rows(); ++i) {
      for (int j = 0; j < m.cols(); ++j) out.at<double>(i, j) = m(i, j);
    }
    return out;
  };
  std::vector<cv::Mat> r_g2b, t_g2b, r_t2c, t_t2c;
  for (std::size_t i = 0; i < base_from_tool.size(); ++i) {
    r_g2b.push_back(mat(base_from_tool[i].linear()));
    t_g2b.push_back(mat(base_from_tool[i].translation()));
    r_t2c.push_back(mat(cam_from_board[i].linear()));
    t_t2c.push_back(mat(cam_from_board[i].translation()));
  }
  const std::pair<const char*, cv::HandEyeCalibrationMethod> methods[] = {{"tsai", cv::CALIB_HAND_EYE_TSAI},
                                                                          {"park", cv::CALIB_HAND_EYE_PARK},
                                                                          {"horaud", cv::CALIB_HAND_EYE_HORAUD},
                                                                          {"andreff", cv::CALIB_HAND_EYE_ANDREFF},
                                                                          {"daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
  std::map<std::string, Eigen::Isometry3d> out;
  for (const auto& [name, method] : methods) {
    cv::Mat r, t;
    try {
      cv::calibrateHandEye(r_g2b, t_g2b, r_t2c, t_t2c, r, t, method);
    } catch (const cv::Exception& e) {
      throw VisionError(fmt::format("hand-eye calibration ({}) failed: {}", name, e.err));
    }
    out[name] = isometry_from_opencv(r, t);
  }
  return out;
}

// Both unknowns (tool_from_camera, base_from_board) refined on every corner's
// reprojection, from Tsai's solution; the mount's covariance.
void refine_hand_eye(const Camera& camera, const Board& board, const std::vector<Eigen::Isometry3d>& base_from_tool,
                     const std::vector<Eigen::Isometry3d>& cam_from_board,
                     const std::vector<std::vector<Eigen::Vector2d>>& corners, HandEyeResult& out) {
  double tool_cam[6], base_board[6];
  to_params(out.by_method["tsai"], tool_cam);
  to_params(base_from_tool[0] * out.by_method["tsai"] * cam_from_board[0], base_board);
  ceres::Problem problem;
  const auto points = board.corners();
  int residuals = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    for (std::size_t j = 0; j < points.size(); ++j) {
      auto* cost = new ceres::AutoDiffCostFunction<HandEyeCornerCost, 2, 6, 6>(
          new HandEyeCornerCost{&camera, base_from_tool[i].inverse(), points[j], corners[i][j]});
      problem.AddResidualBlock(cost, nullptr, tool_cam, base_board);
      ++residuals;
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;  // the outcome is judged by the caller; no glog lines on the terminal
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.tool_from_camera = from_params(tool_cam);
  out.base_from_board = from_params(base_board);
  out.rms_px = std::sqrt(2 * summary.final_cost / residuals);
  ceres::Covariance::Options covariance_options;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks{{tool_cam, tool_cam}};
  if (covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> c;
    covariance.GetCovarianceBlock(tool_cam, tool_cam, c.data());
    const double variance = 2 * summary.final_cost / std::max(1, 2 * residuals - 12);
    out.tool_from_camera_covariance = c * variance;
  }
}

// A square size the arm's motion contradicts: the scale more than 5 of its standard deviations from 1.
void check_board_scale(const BoardScale& s, const Board& board) {
  if (!(std::abs(s.scale - 1) > kFarOutsideScale * s.stddev)) return;
  throw VisionError(
      fmt::format("the square size is likely wrong: the board's scale fits {:.4g} better than {:.4g} (the arm's "
                  "motion shows the board at {:.4f} +- {:.2g} times the given size; expected 1 within {:.0f} "
                  "standard deviations)",
                  s.scale * board.square, board.square, s.scale, s.stddev, kFarOutsideScale));
}

}  // namespace

HandEyeResult calibrate_hand_eye(const Camera& camera, const Board& board, const std::vector<Eigen::Isometry3d>& base_from_tool,
                                 const std::vector<std::vector<Eigen::Vector2d>>& corners) {
  if (base_from_tool.size() != corners.size()) {
    throw VisionError(fmt::format("hand-eye calibration: {} arm poses but {} board views", base_from_tool.size(), corners.size()));
  }
  if (corners.size() < 3) throw VisionError(fmt::format("hand-eye calibration needs at least 3 views, got {}", corners.size()));
  expect_distinct_views(corners);
  std::vector<Eigen::Isometry3d> cam_from_board;
  for (const auto& c : corners) cam_from_board.push_back(camera_from_board(camera, board, c));
  check_hand_eye_views(base_from_tool, cam_from_board);
  HandEyeResult out;
  out.views = static_cast<int>(corners.size());
  for (const auto& [name, pose] : hand_eye_closed_forms(base_from_tool, cam_from_board)) out.by_method[name] = pose;
  refine_hand_eye(camera, board, base_from_tool, cam_from_board, corners, out);
  out.board_scale = board_scale_from_motion(base_from_tool, cam_from_board, out.tool_from_camera.linear());
  check_board_scale(out.board_scale, board);
  return out;
}

BoardScale board_scale_from_motion(const std::vector<Eigen::Isometry3d>& base_from_tool,
                                   const std::vector<Eigen::Isometry3d>& camera_from_board,
                                   const Eigen::Matrix3d& tool_from_camera_rotation) {
  // Unknowns [board position (3), mount translation (3), s]: p - R_k t - s R_k R_X c_k = t_k per view.
  const int n = static_cast<int>(base_from_tool.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, 7);
  Eigen::VectorXd b(3 * n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d& R = base_from_tool[k].linear();
    A.block<3, 3>(3 * k, 0).setIdentity();
    A.block<3, 3>(3 * k, 3) = -R;
    A.block<3, 1>(3 * k, 6) = -R * tool_from_camera_rotation * camera_from_board[k].translation();
    b.segment<3>(3 * k) = base_from_tool[k].translation();
  }
  BoardScale out;
  if (n < 3) return out;
  const Eigen::MatrixXd normal = A.transpose() * A;
  const Eigen::VectorXd x = normal.ldlt().solve(A.transpose() * b);
  const double variance = (A * x - b).squaredNorm() / std::max(1, 3 * n - 7);
  out.scale = x[6];
  out.stddev = std::sqrt(variance * normal.inverse()(6, 6));
  return out;
}

}  // namespace kinegen::vision
