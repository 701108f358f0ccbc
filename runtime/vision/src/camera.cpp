#include "kinegen/vision/camera.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/internal/input_file.hpp"
#include "kinegen/core/limits.hpp"
#include "kinegen/core/internal/yaml_reader.hpp"

namespace kinegen::vision {

cv::Mat Camera::distortion_mat() const {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = distortion(i);
  return d;
}

Camera Camera::from_opencv(cv::Size size, const cv::Mat& k, const cv::Mat& d) {
  Camera c;
  c.size = size;
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  for (int i = 0; i < std::min<int>(5, static_cast<int>(d.total())); ++i) c.distortion(i) = d.at<double>(i);
  return c;
}

std::vector<Eigen::Vector2d> normalized(const Camera& c, const std::vector<Eigen::Vector2d>& pixels) {
  // Newton's method on the distortion map (cv::undistortPoints iterates a
  // fixed point, which needs ~100 iterations for 1e-12 and made rendering 10x
  // slower); starts at the distorted coordinates, converges in 3-5 steps.
  const auto& k = c.distortion;
  std::vector<Eigen::Vector2d> result(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector2d target((pixels[i].x() - c.cx) / c.fx, (pixels[i].y() - c.cy) / c.fy);
    Eigen::Vector2d p = target;
    for (int it = 0; it < 20; ++it) {
      const double x = p.x(), y = p.y(), r2 = x * x + y * y;
      const double radial = 1 + r2 * (k(0) + r2 * (k(1) + r2 * k(4)));
      const double dradial = k(0) + r2 * (2 * k(1) + 3 * r2 * k(4));  // d radial / d r2
      const Eigen::Vector2d f(x * radial + 2 * k(2) * x * y + k(3) * (r2 + 2 * x * x) - target.x(),
                              y * radial + k(2) * (r2 + 2 * y * y) + 2 * k(3) * x * y - target.y());
      Eigen::Matrix2d j;
      j(0, 0) = radial + 2 * x * x * dradial + 2 * k(2) * y + 6 * k(3) * x;
      j(0, 1) = 2 * x * y * dradial + 2 * k(2) * x + 2 * k(3) * y;
      j(1, 0) = 2 * x * y * dradial + 2 * k(2) * x + 2 * k(3) * y;
      j(1, 1) = radial + 2 * y * y * dradial + 6 * k(2) * y + 2 * k(3) * x;
      const Eigen::Vector2d step = j.inverse() * f;
      p -= step;
      if (step.squaredNorm() < 1e-30) break;
    }
    result[i] = p;
  }
  return result;
}

Eigen::Isometry3d isometry_from_opencv(const cv::Mat& rotation, const cv::Mat& translation) {
  cv::Mat r;
  if (rotation.total() == 3) {
    cv::Rodrigues(rotation, r);
  } else {
    rotation.convertTo(r, CV_64F);
  }
  cv::Mat t;
  translation.convertTo(t, CV_64F);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.linear()(i, j) = r.at<double>(i, j);
    pose.translation()(i) = t.at<double>(i);
  }
  return pose;
}

namespace {

using Reader = YamlReader<CameraFileError>;

Camera read_camera(const Reader& r, const YAML::Node& node, const std::string& key) {
  r.expect_map(node, key, {"image_size", "focal", "principal_point", "distortion", "rms_px"});
  Camera c;
  const auto size = r.numbers(r.required(node, key, "image_size"), key + ".image_size", 2);
  if (size[0] < 1 || size[1] < 1 || size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]) ||
      size[0] > limits::kMaxImageSide || size[1] > limits::kMaxImageSide) {
    r.fail(node["image_size"], key + ".image_size",
           "must be two positive integers of at most " + std::to_string(limits::kMaxImageSide) + " pixels");
  }
  c.size = {static_cast<int>(size[0]), static_cast<int>(size[1])};
  const auto focal = r.numbers(r.required(node, key, "focal"), key + ".focal", 2);
  if (focal[0] <= 0 || focal[1] <= 0 || focal[0] > 1e6 || focal[1] > 1e6) {
    r.fail(node["focal"], key + ".focal", "focal lengths must be positive, at most 1e6 pixels");
  }
  c.fx = focal[0];
  c.fy = focal[1];
  const auto pp = r.numbers(r.required(node, key, "principal_point"), key + ".principal_point", 2);
  if (pp[0] < 0 || pp[1] < 0 || pp[0] > c.size.width || pp[1] > c.size.height) {
    r.fail(node["principal_point"], key + ".principal_point", "lies outside the image");
  }
  c.cx = pp[0];
  c.cy = pp[1];
  const auto d = r.numbers(r.required(node, key, "distortion"), key + ".distortion", 5);
  for (int i = 0; i < 5; ++i) {
    if (std::abs(d[i]) > 1e6) r.fail(node["distortion"], key + ".distortion", "coefficients must be at most 1e6 in magnitude");
    c.distortion(i) = d[i];
  }
  return c;
}

Eigen::Isometry3d read_pose(const Reader& r, const YAML::Node& node, const std::string& key) {
  r.expect_map(node, key, {"rotation", "translation"});
  const auto rot = r.numbers(r.required(node, key, "rotation"), key + ".rotation", 9);
  const auto t = r.numbers(r.required(node, key, "translation"), key + ".translation", 3);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 9; ++i) pose.linear()(i / 3, i % 3) = rot[i];
  const Eigen::Matrix3d rr = pose.linear();
  if ((rr.transpose() * rr - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rr.determinant() < 0) {
    r.fail(node["rotation"], key + ".rotation", "is not a rotation matrix (row by row, orthonormal, det +1)");
  }
  for (int i = 0; i < 3; ++i) {
    // Camera files are in mm or m; the larger bound (mm) applies here, the unit is checked with the file's units.
    if (std::abs(t[i]) > limits::max_length(1e-3))
      r.fail(node["translation"], key + ".translation", "is out of range (at most 1e6)");
  }
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return pose;
}

YAML::Node pose_yaml(const Eigen::Isometry3d& pose) {
  YAML::Node node;
  YAML::Node r, t;
  for (int i = 0; i < 9; ++i) r.push_back(pose.linear()(i / 3, i % 3));
  for (int i = 0; i < 3; ++i) t.push_back(pose.translation()(i));
  r.SetStyle(YAML::EmitterStyle::Flow);
  t.SetStyle(YAML::EmitterStyle::Flow);
  node["rotation"] = r;
  node["translation"] = t;
  return node;
}

YAML::Node camera_yaml(const Camera& c) {
  YAML::Node node;
  auto flow = [](std::initializer_list<double> values) {
    YAML::Node n;
    for (double v : values) n.push_back(v);
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  };
  node["image_size"] = flow({double(c.size.width), double(c.size.height)});
  node["focal"] = flow({c.fx, c.fy});
  node["principal_point"] = flow({c.cx, c.cy});
  const auto& d = c.distortion;
  node["distortion"] = flow({d(0), d(1), d(2), d(3), d(4)});
  return node;
}

}  // namespace

StereoRig in_length_unit(StereoRig rig, const std::string& unit) {
  if (unit != "mm" && unit != "m") throw std::invalid_argument("length unit must be mm or m, got '" + unit + "'");
  if (unit == rig.length_unit) return rig;
  const double scale = unit == "mm" ? 1e3 : 1e-3;
  rig.right_from_left.translation() *= scale;
  rig.tool_from_left.translation() *= scale;
  rig.length_unit = unit;
  return rig;
}

void check_image_size(const Camera& camera, const cv::Mat& image, const std::string& what) {
  if (image.cols != camera.size.width || image.rows != camera.size.height) {
    throw std::invalid_argument(fmt::format("{} is {}x{} pixels, but the camera was calibrated for {}x{} (its image_size)", what,
                                            image.cols, image.rows, camera.size.width, camera.size.height));
  }
}

StereoRig read_camera_file(const std::string& path) {
  const Reader reader(path);
  const YAML::Node root = reader.load(read_input_file<CameraFileError>(path, limits::kMaxCameraFileBytes, "camera file"));
  reader.expect_map(root, "", {"units", "left", "right", "right_from_left", "tool_from_left", "calibration"});
  StereoRig rig;
  const YAML::Node units = reader.required(root, "", "units");
  reader.expect_map(units, "units", {"length"});
  rig.length_unit = reader.text(reader.required(units, "units", "length"), "units.length");
  if (rig.length_unit != "mm" && rig.length_unit != "m") reader.fail(units["length"], "units.length", "must be mm or m");
  rig.left = read_camera(reader, reader.required(root, "", "left"), "left");
  rig.right = read_camera(reader, reader.required(root, "", "right"), "right");
  rig.right_from_left = read_pose(reader, reader.required(root, "", "right_from_left"), "right_from_left");
  if (rig.baseline() <= 0) reader.fail(root["right_from_left"], "right_from_left.translation", "baseline is zero");
  if (root["tool_from_left"]) {
    rig.has_tool_from_left = true;
    rig.tool_from_left = read_pose(reader, root["tool_from_left"], "tool_from_left");
  }
  return rig;
}

void write_camera_file(const std::string& path, const StereoRig& rig) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  YAML::Node root;
  root["units"]["length"] = rig.length_unit;
  root["left"] = camera_yaml(rig.left);
  root["right"] = camera_yaml(rig.right);
  root["right_from_left"] = pose_yaml(rig.right_from_left);
  if (rig.has_tool_from_left) root["tool_from_left"] = pose_yaml(rig.tool_from_left);
  out << root;
  write_file_atomically(path,
                        "# kinegen camera file: pinhole + OpenCV distortion (k1, k2, p1, p2, k3); poses as\n"
                        "# rotation (row by row) and translation, x_right = R x_left + t, x_tool = R x_left + t.\n" +
                            std::string(out.c_str()) + "\n");
}

}  // namespace kinegen::vision
