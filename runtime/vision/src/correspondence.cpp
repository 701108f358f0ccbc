#include "kinegen/vision/correspondence.hpp"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "kinegen/codegen/enum_words.hpp"

namespace kinegen::vision {

namespace {

constexpr EnumWords<MatchModel, 4> kMatchModels = {{{MatchModel::Epipolar, "epipolar"},
                                                    {MatchModel::Fundamental, "fundamental"},
                                                    {MatchModel::Homography, "homography"},
                                                    {MatchModel::Affine, "affine"}}};

}  // namespace

const char* to_string(MatchModel model) { return word_of(kMatchModels, model); }
std::optional<MatchModel> match_model_from_string(const std::string& word) { return value_of(kMatchModels, word); }

Features detect_sift(const cv::Mat& image, int max_features) {
  if (image.empty()) throw VisionError("the image is empty");
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  Features f;
  cv::SIFT::create(max_features)->detectAndCompute(grey, cv::noArray(), f.keypoints, f.descriptors);
  return f;
}

std::vector<cv::DMatch> ratio_matches(const Features& first, const Features& second, double ratio) {
  if (first.keypoints.empty() || second.keypoints.size() < 2) return {};
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(first.descriptors, second.descriptors, knn, 2);
  // Mutual nearest neighbours only: repeated texture (letters, bolts,
  // stripes) otherwise yields matches that satisfy the epipolar constraint
  // at the wrong place along the line.
  std::vector<cv::DMatch> back;
  cv::BFMatcher(cv::NORM_L2).match(second.descriptors, first.descriptors, back);
  std::vector<cv::DMatch> kept;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance && back[m[0].trainIdx].trainIdx == m[0].queryIdx) {
      kept.push_back(m[0]);
    }
  }
  return kept;
}

std::vector<std::vector<int>> hough_clusters(const std::vector<cv::KeyPoint>& first, const std::vector<cv::KeyPoint>& second,
                                             const std::vector<cv::DMatch>& matches, cv::Size first_size,
                                             const HoughOptions& options) {
  const int orientation_bins = static_cast<int>(std::lround(360.0 / options.orientation_bin_deg));
  const Eigen::Vector2d centre((first_size.width - 1) / 2.0, (first_size.height - 1) / 2.0);
  const double extent = std::max(first_size.width, first_size.height);
  std::map<std::array<int, 4>, std::vector<int>> bins;
  for (int m = 0; m < static_cast<int>(matches.size()); ++m) {
    const cv::KeyPoint& a = first[matches[m].queryIdx];
    const cv::KeyPoint& b = second[matches[m].trainIdx];
    // The similarity transform this match implies: scale, rotation, and where
    // it puts the first image's centre in the second image. OpenCV's SIFT
    // angle grows clockwise on screen, which is the positive sense of a
    // rotation in y-down pixel coordinates.
    const double scale = b.size / a.size;
    const double rotation_deg = std::fmod(static_cast<double>(b.angle) - a.angle + 720.0, 360.0);
    const double r = rotation_deg * M_PI / 180;
    const Eigen::Vector2d pa(a.pt.x, a.pt.y), pb(b.pt.x, b.pt.y);
    const Eigen::Vector2d origin = pb - scale * (Eigen::Rotation2Dd(r) * (pa - centre));
    const double location_bin = options.location_bin_fraction * extent * scale;
    const double coords[4] = {rotation_deg / options.orientation_bin_deg, std::log(scale) / std::log(options.scale_bin_factor),
                              origin.x() / location_bin, origin.y() / location_bin};
    int low[4];
    for (int d = 0; d < 4; ++d) low[d] = static_cast<int>(std::floor(coords[d] - 0.5));
    for (int corner = 0; corner < 16; ++corner) {
      std::array<int, 4> key;
      for (int d = 0; d < 4; ++d) key[d] = low[d] + ((corner >> d) & 1);
      key[0] = ((key[0] % orientation_bins) + orientation_bins) % orientation_bins;
      bins[key].push_back(m);
    }
  }
  std::vector<std::vector<int>> clusters;
  for (auto& [key, members] : bins) {
    if (static_cast<int>(members.size()) >= options.min_votes) clusters.push_back(std::move(members));
  }
  return clusters;
}

Eigen::Matrix3d fundamental_from_pose(const Camera& first, const Camera& second, const Eigen::Isometry3d& second_from_first) {
  const Eigen::Vector3d t = second_from_first.translation();
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  const Eigen::Matrix3d e = tx * second_from_first.linear();
  Eigen::Matrix3d k1, k2;
  k1 << first.fx, 0, first.cx, 0, first.fy, first.cy, 0, 0, 1;
  k2 << second.fx, 0, second.cx, 0, second.fy, second.cy, 0, 0, 1;
  return k2.inverse().transpose() * e * k1.inverse();
}

namespace {

// Sampson distance of a correspondence to x2^T F x1 = 0 (pixels when F acts on pixels).
double sampson(const Eigen::Matrix3d& f, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector3d x1(a.x(), a.y(), 1), x2(b.x(), b.y(), 1);
  const Eigen::Vector3d fx1 = f * x1, ftx2 = f.transpose() * x2;
  const double num = x2.dot(fx1);
  return std::abs(num) / std::sqrt(fx1.x() * fx1.x() + fx1.y() * fx1.y() + ftx2.x() * ftx2.x() + ftx2.y() * ftx2.y());
}

// Pixels of the ideal (undistorted) camera with the same intrinsics.
std::vector<Eigen::Vector2d> undistorted_pixels(const Camera& c, const std::vector<Eigen::Vector2d>& px) {
  auto xy = normalized(c, px);
  for (auto& p : xy) p = Eigen::Vector2d(c.fx * p.x() + c.cx, c.fy * p.y() + c.cy);
  return xy;
}

struct WeightedTransfer {
  Eigen::Vector2d a, b;
  double weight;
  template <typename T>
  bool operator()(const T* h, T* r) const {
    const T x = h[0] * a.x() + h[1] * a.y() + h[2], y = h[3] * a.x() + h[4] * a.y() + h[5];
    const T z = h[6] * a.x() + h[7] * a.y() + T(1);
    r[0] = (x / z - b.x()) * weight;
    r[1] = (y / z - b.y()) * weight;
    return true;
  }
};

// Weighted least-squares transfer error (Ceres), h33 = 1.
Eigen::Matrix3d refine_homography(const Eigen::Matrix3d& start, const std::vector<Eigen::Vector2d>& a,
                                  const std::vector<Eigen::Vector2d>& b, const std::vector<double>& w) {
  const Eigen::Matrix3d h0 = start / start(2, 2);
  double h[8];
  for (int i = 0; i < 8; ++i) h[i] = h0(i / 3, i % 3);
  ceres::Problem problem;
  for (std::size_t i = 0; i < a.size(); ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<WeightedTransfer, 2, 8>(new WeightedTransfer{a[i], b[i], w[i]}),
                             nullptr, h);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = 100;
  options.logging_type = ceres::SILENT;  // the outcome is judged by the caller; no glog lines on the terminal
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  Eigen::Matrix3d out;
  for (int i = 0; i < 8; ++i) out(i / 3, i % 3) = h[i];
  out(2, 2) = 1;
  return out.allFinite() ? out : start;
}

Eigen::Matrix3d to_eigen(const cv::Mat& m) {
  Eigen::Matrix3d out = Eigen::Matrix3d::Identity();
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m.at<double>(i, j);
  }
  return out;
}

}  // namespace

namespace {

// The clustered tentative matches, the clusters (as indices into them) and the
// points in model space (undistorted pixels when both cameras are known).
struct Candidates {
  std::vector<PointMatch> matches;
  std::vector<std::vector<int>> clusters;  // candidate indices
  std::vector<Eigen::Vector2d> p1, p2;
  std::vector<cv::Point2d> c1, c2;
};

Candidates clustered_candidates(const Features& first, const Features& second, cv::Size first_size, const MatchOptions& options,
                                MatchResult& result) {
  const auto tentative = ratio_matches(first, second, options.ratio);
  result.tentative = tentative.size();
  const auto clusters = hough_clusters(first.keypoints, second.keypoints, tentative, first_size, options.hough);
  result.clusters = clusters.size();
  std::set<int> clustered;
  for (const auto& c : clusters) clustered.insert(c.begin(), c.end());
  result.clustered = clustered.size();
  Candidates out;
  std::map<int, int> candidate_of;  // tentative match -> candidate
  for (int m : clustered) {
    candidate_of[m] = static_cast<int>(out.matches.size());
    const auto& d = tentative[m];
    const auto& a = first.keypoints[d.queryIdx].pt;
    const auto& b = second.keypoints[d.trainIdx].pt;
    out.matches.push_back({d.queryIdx, d.trainIdx, {a.x, a.y}, {b.x, b.y}});
    out.p1.push_back({a.x, a.y});
    out.p2.push_back({b.x, b.y});
  }
  for (const auto& c : clusters) {
    out.clusters.emplace_back();
    for (int m : c) out.clusters.back().push_back(candidate_of[m]);
  }
  if (options.first_camera && options.second_camera) {
    out.p1 = undistorted_pixels(*options.first_camera, out.p1);
    out.p2 = undistorted_pixels(*options.second_camera, out.p2);
  }
  for (std::size_t i = 0; i < out.p1.size(); ++i) {
    out.c1.emplace_back(out.p1[i].x(), out.p1[i].y());
    out.c2.emplace_back(out.p2[i].x(), out.p2[i].y());
  }
  return out;
}

// Each candidate's error under the model and whether it is within the threshold.
struct Fit {
  std::vector<double> errors;
  std::vector<uchar> mask;
};

double transfer_error(const Eigen::Matrix3d& H, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return ((H * a.homogeneous()).hnormalized() - b).norm();
}

void fit_epipolar(const Candidates& c, const MatchOptions& options, double threshold, MatchResult& result, Fit& fit) {
  if (!options.first_camera || !options.second_camera || !options.second_from_first) {
    throw VisionError("the epipolar model needs both calibrated cameras and their relative pose (--cameras)");
  }
  result.matrix = fundamental_from_pose(*options.first_camera, *options.second_camera, *options.second_from_first);
  for (std::size_t i = 0; i < c.p1.size(); ++i) {
    fit.errors[i] = sampson(result.matrix, c.p1[i], c.p2[i]);
    fit.mask[i] = fit.errors[i] < threshold;
  }
}

void fit_fundamental(const Candidates& c, double threshold, MatchResult& result, Fit& fit) {
  const cv::Mat f = cv::findFundamentalMat(c.c1, c.c2, cv::FM_RANSAC, threshold, 0.999, fit.mask);
  if (f.empty() || f.rows != 3) throw VisionError("RANSAC found no fundamental matrix (degenerate matches)");
  result.matrix = to_eigen(f);
  for (std::size_t i = 0; i < c.p1.size(); ++i) fit.errors[i] = sampson(result.matrix, c.p1[i], c.p2[i]);
}

// Final fit weighted by keypoint scale: a SIFT location's error grows with its
// scale, so large blobs should count less.
void refine_weighted(const Features& first, const Features& second, const Candidates& c, double threshold, MatchResult& result,
                     Fit& fit) {
  std::vector<Eigen::Vector2d> a, b;
  std::vector<double> w;
  for (std::size_t i = 0; i < c.p1.size(); ++i) {
    if (!fit.mask[i]) continue;
    a.push_back(c.p1[i]);
    b.push_back(c.p2[i]);
    w.push_back(1.0 / std::sqrt(first.keypoints[c.matches[i].first].size * second.keypoints[c.matches[i].second].size));
  }
  result.matrix = refine_homography(result.matrix, a, b, w);
  for (std::size_t i = 0; i < c.p1.size(); ++i) {
    fit.errors[i] = transfer_error(result.matrix, c.p1[i], c.p2[i]);
    fit.mask[i] = fit.errors[i] < threshold;
  }
}

// One plane (or one object under an affine map): as in Lowe's verification,
// the model comes from the strongest Hough cluster (RANSAC within it), then is
// refitted on every clustered match it explains. RANSAC over the union of all
// clusters can settle on a compromise between two surfaces.
void fit_planar(const Features& first, const Features& second, const Candidates& c, const MatchOptions& options, double threshold,
                MatchResult& result, Fit& fit) {
  const auto& peak =
      *std::max_element(c.clusters.begin(), c.clusters.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  std::vector<cv::Point2d> s1, s2;
  for (int m : peak) s1.push_back(c.c1[m]), s2.push_back(c.c2[m]);
  auto estimate = [&](const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b, int method) {
    std::vector<uchar> ignored;
    if (static_cast<int>(a.size()) < (options.model == MatchModel::Homography ? 4 : 3)) return cv::Mat();
    return options.model == MatchModel::Homography
               ? cv::findHomography(a, b, method, threshold, ignored, 4000, 0.999)
               : cv::estimateAffine2D(a, b, ignored, method == 0 ? cv::LMEDS : cv::RANSAC, threshold, 4000, 0.999);
  };
  cv::Mat m = estimate(s1, s2, cv::RANSAC);
  for (int round = 0; round < 4 && !m.empty(); ++round) {
    result.matrix = to_eigen(m);
    std::vector<cv::Point2d> a, b;
    for (std::size_t i = 0; i < c.p1.size(); ++i) {
      fit.errors[i] = transfer_error(result.matrix, c.p1[i], c.p2[i]);
      fit.mask[i] = fit.errors[i] < threshold;
      if (fit.mask[i]) a.push_back(c.c1[i]), b.push_back(c.c2[i]);
    }
    if (round == 3) break;
    const cv::Mat refit = estimate(a, b, 0);
    if (refit.empty()) break;
    m = refit;
  }
  if (m.empty()) throw VisionError(fmt::format("RANSAC found no {} (degenerate matches)", to_string(options.model)));
  if (options.model == MatchModel::Homography) refine_weighted(first, second, c, threshold, result, fit);
}

}  // namespace

MatchResult match_features(const Features& first, const Features& second, cv::Size first_size, const MatchOptions& options) {
  MatchResult result;
  result.model = options.model;
  result.keypoints_first = first.keypoints.size();
  result.keypoints_second = second.keypoints.size();
  if (first.keypoints.empty()) throw VisionError("the first image has no SIFT features (uniform or empty image?)");
  if (second.keypoints.empty()) throw VisionError("the second image has no SIFT features (uniform or empty image?)");
  const Candidates c = clustered_candidates(first, second, first_size, options, result);
  const int need = std::max(options.min_inliers, options.model == MatchModel::Fundamental ? 8 : 4);
  if (static_cast<int>(c.matches.size()) < need) {
    throw VisionError(fmt::format("too few matches: {} tentative, {} in Hough clusters, need at least {} for the {} model",
                                  result.tentative, c.matches.size(), need, to_string(options.model)));
  }
  const double threshold = options.threshold_px > 0 ? options.threshold_px : 1.5;
  Fit fit{std::vector<double>(c.p1.size(), 0), std::vector<uchar>(c.p1.size(), 0)};
  switch (options.model) {
    case MatchModel::Epipolar: fit_epipolar(c, options, threshold, result, fit); break;
    case MatchModel::Fundamental: fit_fundamental(c, threshold, result, fit); break;
    case MatchModel::Homography:
    case MatchModel::Affine: fit_planar(first, second, c, options, threshold, result, fit); break;
  }
  double sum = 0;
  for (std::size_t i = 0; i < c.matches.size(); ++i) {
    if (!fit.mask[i]) continue;
    result.inliers.push_back(c.matches[i]);
    sum += fit.errors[i] * fit.errors[i];
  }
  if (static_cast<int>(result.inliers.size()) < need) {
    throw VisionError(
        fmt::format("too few matches: {} tentative, {} in Hough clusters, {} consistent with the {} model "
                    "(need {})",
                    result.tentative, c.matches.size(), result.inliers.size(), to_string(options.model), need));
  }
  result.rms_error_px = std::sqrt(sum / result.inliers.size());
  return result;
}

MatchResult match_images(const cv::Mat& first, const cv::Mat& second, const MatchOptions& options) {
  if (first.empty()) throw VisionError("the first image is empty or unreadable");
  if (second.empty()) throw VisionError("the second image is empty or unreadable");
  return match_features(detect_sift(first), detect_sift(second), first.size(), options);
}

cv::Mat draw_matches(const cv::Mat& first, const cv::Mat& second, const std::vector<PointMatch>& matches, int max_lines) {
  auto colour_of = [](const cv::Mat& m) {
    cv::Mat c;
    if (m.channels() == 1) {
      cv::cvtColor(m, c, cv::COLOR_GRAY2BGR);
    } else {
      c = m.clone();
    }
    return c;
  };
  cv::Mat a = colour_of(first), b = colour_of(second);
  const int height = std::max(a.rows, b.rows);
  cv::Mat canvas(height, a.cols + b.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  a.copyTo(canvas(cv::Rect(0, 0, a.cols, a.rows)));
  b.copyTo(canvas(cv::Rect(a.cols, 0, b.cols, b.rows)));
  const int step = std::max<int>(1, static_cast<int>(matches.size()) / std::max(1, max_lines));
  cv::RNG rng(7);
  int number = 1;
  for (std::size_t i = 0; i < matches.size(); i += step, ++number) {
    const cv::Scalar colour(rng.uniform(60, 255), rng.uniform(60, 255), rng.uniform(60, 255));
    const cv::Point2d p(matches[i].first_px.x(), matches[i].first_px.y());
    const cv::Point2d q(matches[i].second_px.x() + a.cols, matches[i].second_px.y());
    cv::line(canvas, p, q, colour, 1, cv::LINE_AA);
    cv::circle(canvas, p, 4, colour, 1, cv::LINE_AA);
    cv::circle(canvas, q, 4, colour, 1, cv::LINE_AA);
    cv::putText(canvas, std::to_string(number), p + cv::Point2d(5, -5), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    cv::putText(canvas, std::to_string(number), q + cv::Point2d(5, -5), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  }
  return canvas;
}

cv::Mat draw_keypoints(const cv::Mat& image, const std::vector<cv::KeyPoint>& keypoints) {
  cv::Mat out;
  cv::drawKeypoints(image, keypoints, out, cv::Scalar(0, 255, 255), cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS);
  return out;
}

}  // namespace kinegen::vision
