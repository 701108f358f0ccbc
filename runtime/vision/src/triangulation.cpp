#include "kinegen/vision/triangulation.hpp"

#include <ceres/ceres.h>
#include <ceres/jet.h>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include "kinegen/codegen/linalg.hpp"

namespace kinegen::vision {

namespace {

// Reprojection of a world point in one view; the residual of both the
// Gauss-Newton refinement and the bundle adjustment.
struct Reprojection {
  const Camera* camera;
  Eigen::Isometry3d camera_from_world;
  Eigen::Vector2d observed;

  template <typename T>
  bool operator()(const T* point, T* residual) const {
    Eigen::Matrix<T, 3, 1> p;
    for (int i = 0; i < 3; ++i) {
      p(i) = T(camera_from_world.translation()(i));
      for (int j = 0; j < 3; ++j) p(i) += T(camera_from_world.linear()(i, j)) * point[j];
    }
    const Eigen::Matrix<T, 2, 1> px = project(*camera, p);
    residual[0] = px(0) - T(observed.x());
    residual[1] = px(1) - T(observed.y());
    return true;
  }
};

// Residuals and Jacobian of all views at a point.
void linearize(const std::vector<Reprojection>& costs, const Eigen::Vector3d& x, Eigen::VectorXd& r, Eigen::MatrixXd& j) {
  using Jet = ceres::Jet<double, 3>;
  const Jet p[3] = {Jet(x(0), 0), Jet(x(1), 1), Jet(x(2), 2)};
  r.resize(2 * costs.size());
  j.resize(2 * costs.size(), 3);
  for (std::size_t k = 0; k < costs.size(); ++k) {
    Jet res[2];
    costs[k](p, res);
    for (int a = 0; a < 2; ++a) {
      r(2 * k + a) = res[a].a;
      j.row(2 * k + a) = res[a].v.transpose();
    }
  }
}

TriangulatedPoint finish(const std::vector<Reprojection>& costs, const std::vector<View>& views, const Eigen::Vector3d& x,
                         double sigma) {
  TriangulatedPoint out;
  out.point = x;
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  linearize(costs, x, r, j);
  out.rms_reprojection_px = std::sqrt(r.squaredNorm() / costs.size());
  const Eigen::Matrix3d info = j.transpose() * j;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(info);
  out.valid = eig.eigenvalues()(0) > 1e-12 * eig.eigenvalues()(2) && eig.eigenvalues()(0) > 0;
  for (const auto& v : views) {
    if ((v.world_from_camera.inverse() * x).z() <= 0) out.valid = false;
  }
  if (out.valid) out.covariance = sigma * sigma * info.inverse();
  return out;
}

std::vector<Reprojection> costs_of(const std::vector<View>& views, const std::vector<int>& which,
                                   const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Reprojection> costs;
  for (std::size_t k = 0; k < which.size(); ++k) {
    const View& v = views[which[k]];
    costs.push_back({&v.camera, v.world_from_camera.inverse(), pixels[k]});
  }
  return costs;
}

Eigen::Vector3d linear_triangulation(const std::vector<View>& views, const std::vector<int>& which,
                                     const std::vector<Eigen::Vector2d>& pixels) {
  Eigen::MatrixXd a(2 * which.size(), 4);
  for (std::size_t k = 0; k < which.size(); ++k) {
    const View& v = views[which[k]];
    const Eigen::Vector2d n = normalized(v.camera, {pixels[k]})[0];
    const Eigen::Matrix<double, 3, 4> p = v.world_from_camera.inverse().matrix().topRows<3>();
    a.row(2 * k) = n.x() * p.row(2) - p.row(0);
    a.row(2 * k + 1) = n.y() * p.row(2) - p.row(1);
  }
  const Eigen::Vector4d h = linalg::smallest_right_singular_vector(a);
  return h.head<3>() / h(3);
}

}  // namespace

TriangulatedPoint triangulate(const std::vector<View>& views, const std::vector<Eigen::Vector2d>& pixels, double pixel_sigma) {
  if (views.size() < 2 || views.size() != pixels.size()) return {};
  std::vector<int> all(views.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  Eigen::Vector3d x = linear_triangulation(views, all, pixels);
  if (!x.allFinite()) return {};
  const auto costs = costs_of(views, all, pixels);
  for (int it = 0; it < 20; ++it) {
    Eigen::VectorXd r;
    Eigen::MatrixXd j;
    linearize(costs, x, r, j);
    const Eigen::Vector3d step = (j.transpose() * j).ldlt().solve(-j.transpose() * r);
    if (!step.allFinite()) return {};
    x += step;
    if (step.norm() < 1e-12 * (1 + x.norm())) break;
  }
  return finish(costs, views, x, pixel_sigma);
}

std::vector<TriangulatedPoint> bundle_adjust_points(const std::vector<View>& views, const std::vector<Track>& tracks,
                                                    double pixel_sigma, double* residual_sigma) {
  std::vector<Eigen::Vector3d> points(tracks.size());
  std::vector<std::vector<Reprojection>> costs(tracks.size());
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    points[t] = linear_triangulation(views, tracks[t].views, tracks[t].pixels);
    costs[t] = costs_of(views, tracks[t].views, tracks[t].pixels);
    if (tracks[t].views.size() < 2 || !points[t].allFinite()) continue;
    for (const auto& c : costs[t]) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 3>(new Reprojection(c)),
                               new ceres::HuberLoss(3 * pixel_sigma), points[t].data());
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;
  options.max_num_iterations = 50;
  options.num_threads = 2;
  options.logging_type = ceres::SILENT;  // the outcome is judged by the caller; no glog lines on the terminal
  ceres::Solver::Summary summary;
  if (problem.NumResidualBlocks() > 0) ceres::Solve(options, &problem, &summary);
  std::vector<TriangulatedPoint> out(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (tracks[t].views.size() < 2 || !points[t].allFinite()) continue;
    std::vector<View> used;
    for (int v : tracks[t].views) used.push_back(views[v]);
    out[t] = finish(costs[t], used, points[t], pixel_sigma);
  }
  if (residual_sigma) {
    double sum = 0;
    int observations = 0, points_used = 0;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      if (!out[t].valid || out[t].rms_reprojection_px > 3 * pixel_sigma || tracks[t].views.size() < 3) continue;
      sum += out[t].rms_reprojection_px * out[t].rms_reprojection_px * tracks[t].views.size();
      observations += static_cast<int>(tracks[t].views.size());
      ++points_used;
    }
    const int dof = 2 * observations - 3 * points_used;
    *residual_sigma = dof > 0 ? std::sqrt(sum / dof) : pixel_sigma;
  }
  return out;
}

Eigen::Matrix3d mount_covariance(const Eigen::Isometry3d& base_from_tool, const Eigen::Isometry3d& tool_from_camera,
                                 const Eigen::Matrix<double, 6, 6>& mount, const Eigen::Vector3d& point) {
  // In the tool frame p = R_AC p_c + t_AC; a small rotation d(theta) of A_C
  // moves it by d(theta) x (p - t_AC), a translation dt by dt.
  const Eigen::Vector3d arm = base_from_tool.inverse() * point - tool_from_camera.translation();
  Eigen::Matrix<double, 3, 6> j;
  Eigen::Matrix3d skew;
  skew << 0, -arm.z(), arm.y(), arm.z(), 0, -arm.x(), -arm.y(), arm.x(), 0;
  j.leftCols<3>() = -skew;
  j.rightCols<3>().setIdentity();
  const Eigen::Matrix<double, 3, 6> in_base = base_from_tool.linear() * j;
  return in_base * mount * in_base.transpose();
}

// A plane through points near an image point (least squares, then one pass
// without points farther than 3 x RMS), and the pixel's ray through it.
std::optional<SurfacePoint> surface_point_at_pixel(const std::vector<Eigen::Vector2d>& pixels,
                                                   const std::vector<Eigen::Vector3d>& points, const Eigen::Vector2d& pick,
                                                   const View& view, double radius, std::string* why) {
  std::vector<std::pair<double, int>> by_distance;
  for (std::size_t i = 0; i < pixels.size(); ++i) by_distance.emplace_back((pixels[i] - pick).norm(), static_cast<int>(i));
  std::sort(by_distance.begin(), by_distance.end());
  if (by_distance.empty() || by_distance[0].first > radius) {
    *why = fmt::format("no depth there: no triangulated point within {:.0f} px of the picked pixel", radius);
    return std::nullopt;
  }
  // The surface of the nearest point: neighbours (up to 2 x radius) at its
  // depth (within 10 length units); a valve plate stands in front of the panel.
  const Eigen::Isometry3d camera_from_world = view.world_from_camera.inverse();
  const double depth0 = (camera_from_world * points[by_distance[0].second]).z();
  std::vector<Eigen::Vector3d> near;
  for (const auto& [d, i] : by_distance) {
    if (d > 2 * radius || near.size() >= 16) break;
    if (std::abs((camera_from_world * points[i]).z() - depth0) < 10) near.push_back(points[i]);
  }
  if (near.size() < 4) {
    *why = fmt::format("no depth there: only {} triangulated points on the surface at the picked pixel", near.size());
    return std::nullopt;
  }
  auto fit = [](const std::vector<Eigen::Vector3d>& p, Eigen::Vector3d& centre, Eigen::Vector3d& normal) {
    centre.setZero();
    for (const auto& x : p) centre += x;
    centre /= static_cast<double>(p.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& x : p) scatter += (x - centre) * (x - centre).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    normal = eig.eigenvectors().col(0);
    return std::sqrt(eig.eigenvalues()(0) / p.size());
  };
  Eigen::Vector3d centre, normal;
  const double rms = fit(near, centre, normal);
  std::vector<Eigen::Vector3d> kept;
  for (const auto& x : near) {
    if (std::abs((x - centre).dot(normal)) <= 3 * rms + 1e-9) kept.push_back(x);
  }
  if (kept.size() >= 4) fit(kept, centre, normal);
  const Eigen::Vector2d n = normalized(view.camera, {pick})[0];
  const Eigen::Vector3d dir = view.world_from_camera.linear() * Eigen::Vector3d(n.x(), n.y(), 1).normalized();
  const Eigen::Vector3d origin = view.world_from_camera.translation();
  const double denominator = normal.dot(dir);
  if (std::abs(denominator) < 1e-6) {
    *why = "the surface at the picked pixel is seen edge-on";
    return std::nullopt;
  }
  SurfacePoint out;
  out.point = origin + normal.dot(centre - origin) / denominator * dir;
  out.normal = denominator > 0 ? normal : Eigen::Vector3d(-normal);  // pointing away from the camera
  out.support = static_cast<int>(kept.size() >= 4 ? kept.size() : near.size());
  out.rms = rms;
  return out;
}

}  // namespace kinegen::vision
