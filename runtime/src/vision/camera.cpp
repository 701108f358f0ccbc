#include "kinegen/vision/camera.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <set>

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

StereoRig seed_rig(int width, const std::string& unit) {
  const double scale = unit == "m" ? 1e-3 : 1.0;  // the figures below are in millimetres
  const int height = width * 2 / 3;
  const double f = 100.0 / 36.0 * width;  // 100 mm lens on a 36 mm wide frame
  StereoRig rig;
  rig.length_unit = unit;
  rig.left.size = {width, height};
  rig.left.fx = f;
  rig.left.fy = f * 1.0005;
  rig.left.cx = (width - 1) / 2.0 + 3.2;
  rig.left.cy = (height - 1) / 2.0 - 2.1;
  rig.left.distortion << -0.08, 0.25, 0.0002, -0.0001, 0;
  rig.right = rig.left;
  rig.right.fx = f * 0.997;
  rig.right.fy = f * 0.9968;
  rig.right.cx = (width - 1) / 2.0 - 4.4;
  rig.right.cy = (height - 1) / 2.0 + 1.7;
  rig.right.distortion << -0.06, 0.18, -0.0001, 0.0002, 0;
  // Right camera 20 mm to the right (+x of the left camera), toed in by 0.4 deg.
  rig.right_from_left = Eigen::Isometry3d::Identity();
  rig.right_from_left.linear() =
      (Eigen::AngleAxisd(-0.4 * M_PI / 180, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(0.1 * M_PI / 180, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  rig.right_from_left.translation() = rig.right_from_left.linear() * Eigen::Vector3d(-20, 0.3, 0.2) * scale;
  // Left camera on a bracket beside the tool (on the tool frame's -y side), looking along the tool z axis.
  rig.has_tool_from_left = true;
  rig.tool_from_left = Eigen::Isometry3d::Identity();
  rig.tool_from_left.linear() = (Eigen::AngleAxisd(0.8 * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(-0.5 * M_PI / 180, Eigen::Vector3d::UnitY()))
                                    .toRotationMatrix();
  rig.tool_from_left.translation() = Eigen::Vector3d(-25, -85, -150) * scale;
  return rig;
}

namespace {

// Reading with positions: every complaint names file, line, column and key.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& reason) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null() || mark.line < 0) throw CameraFileError(fmt::format("{}: {}: {}", path_, key, reason));
    throw CameraFileError(fmt::format("{}:{}:{}: {}: {}", path_, mark.line + 1, mark.column + 1, key, reason));
  }

  void only_keys(const YAML::Node& map, const std::string& key, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, key, "expected a mapping");
    for (const auto& item : map) {
      const std::string name = item.first.as<std::string>();
      if (!allowed.count(name)) fail(item.first, key.empty() ? name : key + "." + name, "unknown key");
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& name) const {
    const YAML::Node node = map[name];
    if (!node) fail(map, key.empty() ? name : key + "." + name, "missing");
    return node;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t count) const {
    if (!node.IsSequence() || node.size() != count) fail(node, key, fmt::format("expected a list of {} numbers", count));
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) {
      double v = 0;
      try {
        v = node[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(node[i], fmt::format("{}[{}]", key, i), "not a number");
      }
      if (!std::isfinite(v)) fail(node[i], fmt::format("{}[{}]", key, i), "not finite");
      values.push_back(v);
    }
    return values;
  }

  Camera camera(const YAML::Node& node, const std::string& key) const {
    only_keys(node, key, {"image_size", "focal", "principal_point", "distortion", "rms_px"});
    Camera c;
    const auto size = numbers(required(node, key, "image_size"), key + ".image_size", 2);
    if (size[0] < 1 || size[1] < 1 || size[0] != std::floor(size[0]) || size[1] != std::floor(size[1])) {
      fail(node["image_size"], key + ".image_size", "must be two positive integers");
    }
    c.size = {static_cast<int>(size[0]), static_cast<int>(size[1])};
    const auto focal = numbers(required(node, key, "focal"), key + ".focal", 2);
    if (focal[0] <= 0 || focal[1] <= 0) fail(node["focal"], key + ".focal", "focal lengths must be positive");
    c.fx = focal[0];
    c.fy = focal[1];
    const auto pp = numbers(required(node, key, "principal_point"), key + ".principal_point", 2);
    if (pp[0] < 0 || pp[1] < 0 || pp[0] > c.size.width || pp[1] > c.size.height) {
      fail(node["principal_point"], key + ".principal_point", "lies outside the image");
    }
    c.cx = pp[0];
    c.cy = pp[1];
    const auto d = numbers(required(node, key, "distortion"), key + ".distortion", 5);
    for (int i = 0; i < 5; ++i) c.distortion(i) = d[i];
    return c;
  }

  Eigen::Isometry3d pose(const YAML::Node& node, const std::string& key) const {
    only_keys(node, key, {"rotation", "translation"});
    const auto r = numbers(required(node, key, "rotation"), key + ".rotation", 9);
    const auto t = numbers(required(node, key, "translation"), key + ".translation", 3);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 9; ++i) pose.linear()(i / 3, i % 3) = r[i];
    const Eigen::Matrix3d rr = pose.linear();
    if ((rr.transpose() * rr - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rr.determinant() < 0) {
      fail(node["rotation"], key + ".rotation", "is not a rotation matrix (row by row, orthonormal, det +1)");
    }
    pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    return pose;
  }

 private:
  std::string path_;
};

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

StereoRig read_camera_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CameraFileError(path + ": cannot open the camera file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw CameraFileError(fmt::format("{}:{}:{}: malformed YAML: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  Reader reader(path);
  if (!root || root.IsNull()) throw CameraFileError(path + ":1:1: the file is empty");
  reader.only_keys(root, "", {"units", "left", "right", "right_from_left", "tool_from_left", "calibration"});
  StereoRig rig;
  const YAML::Node units = reader.required(root, "", "units");
  reader.only_keys(units, "units", {"length"});
  rig.length_unit = reader.required(units, "units", "length").as<std::string>();
  if (rig.length_unit != "mm" && rig.length_unit != "m") reader.fail(units["length"], "units.length", "must be mm or m");
  rig.left = reader.camera(reader.required(root, "", "left"), "left");
  rig.right = reader.camera(reader.required(root, "", "right"), "right");
  rig.right_from_left = reader.pose(reader.required(root, "", "right_from_left"), "right_from_left");
  if (rig.baseline() <= 0) reader.fail(root["right_from_left"], "right_from_left.translation", "baseline is zero");
  if (root["tool_from_left"]) {
    rig.has_tool_from_left = true;
    rig.tool_from_left = reader.pose(root["tool_from_left"], "tool_from_left");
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
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    if (!file) throw CameraFileError(path + ": cannot write");
    file << "# kinegen camera file: pinhole + OpenCV distortion (k1, k2, p1, p2, k3); poses as\n"
            "# rotation (row by row) and translation, x_right = R x_left + t, x_tool = R x_left + t.\n"
         << out.c_str() << "\n";
    if (!file) throw CameraFileError(path + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace kinegen::vision
