#include "kinegen/sim/scene.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <random>
#include <tuple>

namespace kinegen::sim {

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
  rig.right_from_left.linear() = (Eigen::AngleAxisd(-0.4 * M_PI / 180, Eigen::Vector3d::UnitY()) *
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

// Smooth random texture in [0, 1]: octaves of bicubically enlarged white noise.
cv::Mat value_noise(cv::Size size, std::mt19937_64& rng, int octaves, double persistence) {
  cv::Mat sum(size, CV_32F, cv::Scalar(0));
  double amplitude = 1, total = 0;
  std::uniform_real_distribution<float> uniform(0, 1);
  for (int o = 0; o < octaves; ++o) {
    const int cells = 4 << o;
    cv::Mat coarse(std::max(2, cells * size.height / std::max(size.width, size.height)) + 1, cells + 1, CV_32F);
    for (int i = 0; i < coarse.rows; ++i) {
      for (int j = 0; j < coarse.cols; ++j) coarse.at<float>(i, j) = uniform(rng);
    }
    cv::Mat fine;
    cv::resize(coarse, fine, size, 0, 0, cv::INTER_CUBIC);
    sum += fine * amplitude;
    total += amplitude;
    amplitude *= persistence;
  }
  sum /= total;
  cv::Mat clipped;
  cv::min(cv::max(sum, 0.0), 1.0, clipped);
  return clipped;
}

// Paint with grime: base colour modulated by noise.
cv::Mat painted(cv::Size size, cv::Vec3f colour, double grime, std::mt19937_64& rng) {
  const cv::Mat noise = value_noise(size, rng, 6, 0.6);
  cv::Mat out(size, CV_8UC3);
  for (int i = 0; i < size.height; ++i) {
    for (int j = 0; j < size.width; ++j) {
      const float n = noise.at<float>(i, j);
      const float f = static_cast<float>(1 - grime + 2 * grime * n);
      out.at<cv::Vec3b>(i, j) = cv::Vec3b(cv::saturate_cast<uchar>(colour[0] * f), cv::saturate_cast<uchar>(colour[1] * f),
                                          cv::saturate_cast<uchar>(colour[2] * f));
    }
  }
  return out;
}

// A square binary marker (black border, random 5 x 5 interior), like an ArUco tag.
void draw_marker(cv::Mat& tex, cv::Rect where, std::mt19937_64& rng) {
  cv::rectangle(tex, where, cv::Scalar(255, 255, 255), cv::FILLED);
  const int cell = where.width / 9;
  const cv::Rect inner(where.x + cell, where.y + cell, cell * 7, cell * 7);
  cv::rectangle(tex, inner, cv::Scalar(0, 0, 0), cv::FILLED);
  std::bernoulli_distribution bit(0.5);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (bit(rng)) {
        cv::rectangle(tex, cv::Rect(inner.x + cell * (j + 1), inner.y + cell * (i + 1), cell, cell), cv::Scalar(255, 255, 255),
                      cv::FILLED);
      }
    }
  }
}

void draw_gauge(cv::Mat& tex, cv::Point c, int r, double needle, const std::string& label) {
  cv::circle(tex, c, r + 6, cv::Scalar(50, 50, 50), cv::FILLED, cv::LINE_AA);
  cv::circle(tex, c, r, cv::Scalar(235, 235, 230), cv::FILLED, cv::LINE_AA);
  for (int k = 0; k <= 10; ++k) {
    const double a = M_PI * (0.75 + 1.5 * k / 10.0);
    const cv::Point p1(c.x + static_cast<int>(r * 0.8 * std::cos(a)), c.y + static_cast<int>(r * 0.8 * std::sin(a)));
    const cv::Point p2(c.x + static_cast<int>(r * 0.95 * std::cos(a)), c.y + static_cast<int>(r * 0.95 * std::sin(a)));
    cv::line(tex, p1, p2, cv::Scalar(20, 20, 20), k % 5 == 0 ? 3 : 1, cv::LINE_AA);
  }
  const double a = M_PI * (0.75 + 1.5 * needle);
  cv::line(tex, c, {c.x + static_cast<int>(r * 0.75 * std::cos(a)), c.y + static_cast<int>(r * 0.75 * std::sin(a))},
           cv::Scalar(0, 0, 200), 3, cv::LINE_AA);
  cv::circle(tex, c, 5, cv::Scalar(20, 20, 20), cv::FILLED, cv::LINE_AA);
  cv::putText(tex, label, {c.x - r / 2, c.y + r / 2}, cv::FONT_HERSHEY_SIMPLEX, r / 90.0, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
}

void label(cv::Mat& tex, const std::string& text, cv::Point at, double scale, cv::Scalar colour, int thickness = 2) {
  cv::putText(tex, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

// The control panel: yellow paint, hazard stripes, gauges, labels, markers, bolts.
cv::Mat panel_texture(cv::Size size, std::mt19937_64& rng) {
  cv::Mat tex = painted(size, {30, 170, 215}, 0.18, rng);
  const int w = size.width, h = size.height;
  cv::rectangle(tex, {0, 0}, {w - 1, h - 1}, cv::Scalar(20, 20, 20), 14);
  for (int x = -h; x < w; x += 60) {  // hazard stripes along the bottom
    std::vector<cv::Point> stripe{{x, h - 14}, {x + 30, h - 14}, {x + 60, h - 60}, {x + 30, h - 60}};
    cv::fillConvexPoly(tex, stripe, cv::Scalar(15, 15, 15), cv::LINE_AA);
  }
  cv::rectangle(tex, {14, h - 62}, {w - 15, h - 60}, cv::Scalar(15, 15, 15), cv::FILLED);
  label(tex, "SUBSEA CONTROL PANEL  SCP-04", {40, 60}, 1.3, cv::Scalar(20, 20, 20), 3);
  label(tex, "ROV OPERABLE - TORQUE 40 Nm MAX", {40, 100}, 0.8, cv::Scalar(20, 20, 20));
  std::uniform_real_distribution<double> needle(0.1, 0.9);
  draw_gauge(tex, {w - 150, 170}, 70, needle(rng), "BAR");
  draw_gauge(tex, {w - 330, 170}, 55, needle(rng), "PSI");
  const char* tags[] = {"V-101", "V-102", "V-103", "HYD SUPPLY", "RETURN", "ISOL", "CHEM INJ", "A1", "B2", "C3"};
  // Tags on a grid of free slots (left of the gauges, above the stripes), in random order.
  std::vector<cv::Point> slots;
  for (int y = 170; y < h - 110; y += 70) {
    for (int x = 40; x < w - 440; x += 170) slots.emplace_back(x, y);
  }
  std::shuffle(slots.begin(), slots.end(), rng);
  std::uniform_int_distribution<int> wiggle(-12, 12);
  for (std::size_t k = 0; k < std::min<std::size_t>(10, slots.size()); ++k) {
    const cv::Point at = slots[k] + cv::Point(wiggle(rng), wiggle(rng));
    cv::rectangle(tex, {at.x - 6, at.y - 28}, {at.x + 16 * static_cast<int>(std::string(tags[k]).size()), at.y + 8},
                  cv::Scalar(230, 230, 230), cv::FILLED);
    label(tex, tags[k], at, 0.7, cv::Scalar(10, 10, 10));
  }
  draw_marker(tex, {24, h - 190, 108, 108}, rng);
  draw_marker(tex, {w - 140, h - 190, 108, 108}, rng);
  draw_marker(tex, {w / 2 - 54, 120, 108, 108}, rng);
  for (int x = 30; x < w; x += (w - 60) / 6) {  // bolts along the top and bottom
    for (int y : {28, h - 80}) {
      cv::circle(tex, {x, y}, 9, cv::Scalar(90, 90, 95), cv::FILLED, cv::LINE_AA);
      cv::line(tex, {x - 6, y}, {x + 6, y}, cv::Scalar(30, 30, 30), 2, cv::LINE_AA);
    }
  }
  return tex;
}

// A valve plate: dark plate with a handwheel (rim, spokes, hub) and a tag.
cv::Mat valve_texture(cv::Size size, const std::string& tag, std::mt19937_64& rng) {
  cv::Mat tex = painted(size, {60, 60, 70}, 0.25, rng);
  const cv::Point c(size.width / 2, size.height / 2);
  const int r = size.width * 3 / 8;
  cv::circle(tex, c, r, cv::Scalar(20, 30, 200), 16, cv::LINE_AA);
  std::uniform_real_distribution<double> phase(0, M_PI);
  const double a0 = phase(rng);
  for (int k = 0; k < 5; ++k) {
    const double a = a0 + 2 * M_PI * k / 5;
    cv::line(tex, c, {c.x + static_cast<int>(r * std::cos(a)), c.y + static_cast<int>(r * std::sin(a))}, cv::Scalar(30, 40, 210),
             9, cv::LINE_AA);
  }
  cv::circle(tex, c, r / 5, cv::Scalar(200, 200, 200), cv::FILLED, cv::LINE_AA);
  cv::circle(tex, c, r / 12, cv::Scalar(20, 20, 20), cv::FILLED, cv::LINE_AA);
  label(tex, tag, {12, size.height - 12}, 0.9, cv::Scalar(240, 240, 240));
  label(tex, "OPEN <", {size.width - 120, 30}, 0.6, cv::Scalar(240, 240, 240), 1);
  return tex;
}

// Rock and sediment.
cv::Mat rock_texture(cv::Size size, std::mt19937_64& rng) {
  const cv::Mat n1 = value_noise(size, rng, 7, 0.65);
  const cv::Mat n2 = value_noise(size, rng, 4, 0.5);
  cv::Mat tex(size, CV_8UC3);
  for (int i = 0; i < size.height; ++i) {
    for (int j = 0; j < size.width; ++j) {
      const float a = n1.at<float>(i, j), b = n2.at<float>(i, j);
      const float v = 40 + 170 * a * a;
      tex.at<cv::Vec3b>(i, j) = cv::Vec3b(cv::saturate_cast<uchar>(v * (0.8f + 0.3f * b)), cv::saturate_cast<uchar>(v * 0.95f),
                                          cv::saturate_cast<uchar>(v * (1.1f - 0.3f * b)));
    }
  }
  return tex;
}

cv::Vec3f sample(const cv::Mat& tex, double x, double y) {
  x = std::clamp(x, 0.0, tex.cols - 1.0);
  y = std::clamp(y, 0.0, tex.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), tex.cols - 2), y0 = std::min(static_cast<int>(y), tex.rows - 2);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const cv::Vec3b& a = tex.at<cv::Vec3b>(y0, x0);
  const cv::Vec3b& b = tex.at<cv::Vec3b>(y0, x0 + 1);
  const cv::Vec3b& c = tex.at<cv::Vec3b>(y0 + 1, x0);
  const cv::Vec3b& d = tex.at<cv::Vec3b>(y0 + 1, x0 + 1);
  cv::Vec3f out;
  for (int k = 0; k < 3; ++k) {
    out[k] = (1 - fy) * ((1 - fx) * a[k] + fx * b[k]) + fy * ((1 - fx) * c[k] + fx * d[k]);
  }
  return out;
}

struct Hit {
  double distance;
  int plane;
  Eigen::Vector2d local;
};

// Nearest plane seen from its front (-z) side along the ray o + t d (d unit).
std::optional<Hit> cast(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::optional<Hit> best;
  for (std::size_t k = 0; k < scene.planes.size(); ++k) {
    const auto& p = scene.planes[k];
    const Eigen::Vector3d n = p.world_from_plane.linear().col(2);
    const double nd = n.dot(d);
    if (nd <= 1e-12) continue;  // seen from behind
    const double t = n.dot(p.world_from_plane.translation() - o) / nd;
    if (t <= 0 || (best && t >= best->distance)) continue;
    const Eigen::Vector3d local = p.world_from_plane.linear().transpose() * (o + t * d - p.world_from_plane.translation());
    if (local.x() < 0 || local.y() < 0 || local.x() > p.width || local.y() > p.height) continue;
    best = Hit{t, static_cast<int>(k), local.head<2>()};
  }
  return best;
}

// Undistorted unit rays for the sample grid of a camera, cached: the inverse
// distortion is the costly part of rendering and the demo renders the same
// cameras many times.
std::shared_ptr<const std::vector<Eigen::Vector3f>> sample_rays(const Camera& camera, int s) {
  using Key = std::tuple<int, int, double, double, double, double, double, double, double, double, double, int>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const std::vector<Eigen::Vector3f>>> cache;
  const auto& k = camera.distortion;
  const Key key{
      camera.size.width, camera.size.height, camera.fx, camera.fy, camera.cx, camera.cy, k(0), k(1), k(2), k(3), k(4), s};
  {
    std::lock_guard lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  std::vector<Eigen::Vector2d> pixels;
  pixels.reserve(static_cast<std::size_t>(camera.size.area()) * s * s);
  for (int v = 0; v < camera.size.height; ++v) {
    for (int sv = 0; sv < s; ++sv) {
      for (int u = 0; u < camera.size.width; ++u) {
        for (int su = 0; su < s; ++su) pixels.emplace_back(u + (su + 0.5) / s - 0.5, v + (sv + 0.5) / s - 0.5);
      }
    }
  }
  const auto xy = normalized(camera, pixels);
  auto rays = std::make_shared<std::vector<Eigen::Vector3f>>(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i) (*rays)[i] = Eigen::Vector3d(xy[i].x(), xy[i].y(), 1).normalized().cast<float>();
  std::lock_guard lock(mutex);
  if (cache.size() > 8) cache.clear();
  cache[key] = rays;
  return rays;
}

}  // namespace

Rendering render(const Scene& scene, const Camera& camera, const Eigen::Isometry3d& world_from_camera,
                 const RenderOptions& options) {
  const int s = std::max(1, options.supersampling);
  const auto rays = sample_rays(camera, s);
  const int width = camera.size.width, height = camera.size.height;
  cv::Mat accum(camera.size, CV_32FC3);
  const Eigen::Matrix3d r = world_from_camera.linear();
  const Eigen::Vector3d o = world_from_camera.translation();
  const cv::Vec3f water(scene.background[0], scene.background[1], scene.background[2]);
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& range) {
    for (int v = range.start; v < range.end; ++v) {
      for (int u = 0; u < width; ++u) {
        cv::Vec3f colour(0, 0, 0);
        for (int sv = 0; sv < s; ++sv) {
          for (int su = 0; su < s; ++su) {
            const Eigen::Vector3d ray_c = (*rays)[((static_cast<std::size_t>(v) * s + sv) * width + u) * s + su].cast<double>();
            const Eigen::Vector3d d = r * ray_c;
            const auto hit = cast(scene, o, d);
            if (!hit) {
              colour += water * static_cast<float>(options.light);
              continue;
            }
            const auto& plane = scene.planes[hit->plane];
            cv::Vec3f c = sample(plane.texture, hit->local.x() / plane.width * plane.texture.cols - 0.5,
                                 hit->local.y() / plane.height * plane.texture.rows - 0.5);
            // Lights on the vehicle: brighter near the optical axis, falling off with range.
            const float spot = static_cast<float>(0.55 + 0.45 * std::pow(ray_c.z(), 40.0));
            c *= spot * static_cast<float>(options.light);
            const float transmit = static_cast<float>(std::exp(-options.haze_per_unit * hit->distance));
            colour += c * transmit + water * static_cast<float>(options.light) * (1 - transmit);
          }
        }
        accum.at<cv::Vec3f>(v, u) = colour / static_cast<float>(s * s);
      }
    }
  });
  if (options.blur_sigma > 0) cv::GaussianBlur(accum, accum, cv::Size(0, 0), options.blur_sigma);
  if (options.noise_sigma > 0) {
    cv::RNG rng(options.seed);
    cv::Mat noise(camera.size, CV_32FC3);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(options.noise_sigma));
    accum += noise;
  }
  Rendering out;
  accum.convertTo(out.image, CV_8UC3);
  // Ground truth at pixel centres.
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(camera.size.area());
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) centres.emplace_back(u, v);
  }
  const auto xy = normalized(camera, centres);
  out.points.create(camera.size, CV_64FC3);
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& range) {
    for (int v = range.start; v < range.end; ++v) {
      for (int u = 0; u < width; ++u) {
        const auto& n = xy[static_cast<std::size_t>(v) * width + u];
        const Eigen::Vector3d d = r * Eigen::Vector3d(n.x(), n.y(), 1).normalized();
        const auto hit = cast(scene, o, d);
        const Eigen::Vector3d p =
            hit ? Eigen::Vector3d(o + hit->distance * d) : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        out.points.at<cv::Vec3d>(v, u) = cv::Vec3d(p.x(), p.y(), p.z());
      }
    }
  });
  return out;
}

std::optional<Eigen::Vector3d> ray_hit(const Scene& scene, const Camera& camera, const Eigen::Isometry3d& world_from_camera,
                                       const Eigen::Vector2d& pixel) {
  const auto xy = normalized(camera, {pixel});
  const Eigen::Vector3d d = world_from_camera.linear() * Eigen::Vector3d(xy[0].x(), xy[0].y(), 1).normalized();
  const auto hit = cast(scene, world_from_camera.translation(), d);
  if (!hit) return std::nullopt;
  return Eigen::Vector3d(world_from_camera.translation() + hit->distance * d);
}

Eigen::Isometry3d site_ahead(const Eigen::Isometry3d& world_from_camera, double distance) {
  Eigen::Vector3d ahead = world_from_camera.linear().col(2);
  ahead.z() = 0;
  ahead.normalize();
  Eigen::Isometry3d site = Eigen::Isometry3d::Identity();
  site.linear() << ahead, Eigen::Vector3d::UnitZ().cross(ahead), Eigen::Vector3d::UnitZ();
  site.translation() = world_from_camera.translation() + distance * ahead;
  return site;
}

Scene subsea_site(const Eigen::Isometry3d& world_from_site, std::uint64_t seed, const std::string& unit) {
  const double mm = unit == "m" ? 1e-3 : 1.0;
  std::mt19937_64 rng(seed);
  Scene scene;
  // Plane frames: x and y span the plane, z is its normal. The site frame has
  // the panel in its y-z plane facing -x; the plane's x runs along site -y
  // (left to right for a viewer on the -x side) and its y along site -z (top to bottom).
  auto facing = [&](double depth, double left, double top) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear().col(0) = -Eigen::Vector3d::UnitY();
    p.linear().col(1) = -Eigen::Vector3d::UnitZ();
    p.linear().col(2) = Eigen::Vector3d::UnitX();
    p.translation() = Eigen::Vector3d(-depth, -left, -top) * mm;
    return world_from_site * p;
  };
  const double texel = 0.5;  // mm per texel
  TexturedPlane rock{"rock wall", facing(-450, -900, -700), 1800 * mm, 1400 * mm, rock_texture({900, 700}, rng)};
  TexturedPlane panel{"control panel", facing(0, -220, -150), 440 * mm, 300 * mm,
                      panel_texture({static_cast<int>(440 / texel), static_cast<int>(300 / texel)}, rng)};
  scene.planes.push_back(rock);
  scene.planes.push_back(panel);
  struct Valve {
    const char* tag;
    double depth, left, top;
  };
  for (const Valve& v : {Valve{"V-101", 60, -170, -10}, Valve{"V-102", 120, -40, 20}, Valve{"V-103", 90, 70, -40}}) {
    const double size = 100;
    scene.planes.push_back({std::string("valve ") + v.tag, facing(v.depth, v.left, v.top), size * mm, size * mm,
                            valve_texture({static_cast<int>(size / texel), static_cast<int>(size / texel)}, v.tag, rng)});
    scene.targets.push_back({std::string("valve ") + v.tag + " hub",
                             facing(v.depth, v.left, v.top) * Eigen::Vector3d(size / 2 * mm, size / 2 * mm, 0)});
  }
  return scene;
}

std::vector<Eigen::Vector3d> chessboard_corners(int inner_cols, int inner_rows, double square) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < inner_rows; ++i) {
    for (int j = 0; j < inner_cols; ++j) corners.emplace_back(j * square, i * square, 0);
  }
  return corners;
}

TexturedPlane chessboard(int inner_cols, int inner_rows, double square, const Eigen::Isometry3d& world_from_board) {
  const int px = 40;                                       // texels per square
  const int cols = inner_cols + 3, rows = inner_rows + 3;  // one white square of margin each side
  cv::Mat tex(rows * px, cols * px, CV_8UC3, cv::Scalar(245, 245, 245));
  for (int i = 0; i <= inner_rows; ++i) {
    for (int j = 0; j <= inner_cols; ++j) {
      if ((i + j) % 2 == 0) {
        cv::rectangle(tex, cv::Rect((j + 1) * px, (i + 1) * px, px, px), cv::Scalar(15, 15, 15), cv::FILLED);
      }
    }
  }
  Eigen::Isometry3d board_from_plane = Eigen::Isometry3d::Identity();
  board_from_plane.translation() = Eigen::Vector3d(-2 * square, -2 * square, 0);
  return {"calibration board", world_from_board * board_from_plane, cols * square, rows * square, tex};
}

Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

std::vector<Eigen::Isometry3d> board_viewpoints(const Eigen::Isometry3d& world_from_board, int inner_cols, int inner_rows,
                                                double square, int n, std::uint64_t seed, double unit_scale) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), dist(850 * unit_scale, 1150 * unit_scale),
      jitter(-25 * unit_scale, 25 * unit_scale);
  const Eigen::Vector3d centre =
      world_from_board * Eigen::Vector3d((inner_cols - 1) * square / 2, (inner_rows - 1) * square / 2, 0);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dir = Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d eye = centre + world_from_board.linear() * dir * dist(rng);
    const Eigen::Vector3d up =
        world_from_board.linear() * Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitZ()) * -Eigen::Vector3d::UnitY();
    poses.push_back(look_at(eye, centre + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)), up));
  }
  return poses;
}

}  // namespace kinegen::sim
