#include "kinegen/io/dh_extraction.hpp"

#include <fmt/format.h>

#include <vector>

#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/io/robot_file.hpp"

namespace kinegen {

namespace {

struct Line {
  Eigen::Vector3d point, direction;
};

// Common normal from line a to line b: its direction (unit) and its feet on a
// and b. Parallel lines: the normal through `hint` on a. Intersecting lines:
// direction a x b.
void common_normal(const Line& a, const Line& b, const Eigen::Vector3d& hint, Eigen::Vector3d& direction, Eigen::Vector3d& foot_a,
                   Eigen::Vector3d& foot_b) {
  const Eigen::Vector3d cross = a.direction.cross(b.direction);
  if (cross.norm() < 1e-9) {
    foot_a = a.point + (hint - a.point).dot(a.direction) * a.direction;
    foot_b = b.point + (foot_a - b.point).dot(b.direction) * b.direction;
    direction = foot_b - foot_a;
    if (direction.norm() < 1e-12) {
      // Coincident axes: any perpendicular; keep it deterministic.
      direction = a.direction.unitOrthogonal();
    }
    direction.normalize();
    return;
  }
  // Closest points: solve for s, t in a.p + s a.d - (b.p + t b.d) perpendicular to both.
  const Eigen::Vector3d w = a.point - b.point;
  const double aa = a.direction.dot(a.direction), ab = a.direction.dot(b.direction), bb = b.direction.dot(b.direction);
  const double d = a.direction.dot(w), e = b.direction.dot(w);
  const double den = aa * bb - ab * ab;
  const double s = (ab * e - bb * d) / den, t = (aa * e - ab * d) / den;
  foot_a = a.point + s * a.direction;
  foot_b = b.point + t * b.direction;
  direction = foot_b - foot_a;
  if (direction.norm() < 1e-12) direction = cross;  // intersecting
  direction.normalize();
}

// Round-off below 1e-12 printed as 0.
double clean(double v) { return std::abs(v) < 1e-12 ? 0.0 : v; }

double signed_angle(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& about) {
  return std::atan2(from.cross(to).dot(about), from.dot(to));
}

// The DH frames F_0 .. F_n of the chain at q = 0: z_i along axis i+1 (F_n:
// along axis n), x_i the common normal from axis i to axis i+1; the tool pose.
struct DhFrames {
  std::vector<Eigen::Vector3d> x, origin, z;
  Eigen::Isometry3d tool_at_zero;
  Eigen::Isometry3d frame(int i) const {
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.linear().col(0) = x[i];
    f.linear().col(2) = z[i];
    f.linear().col(1) = z[i].cross(x[i]);
    f.translation() = origin[i];
    return f;
  }
};

DhFrames dh_frames(const ChainModel& model) {
  const int n = model.dof();
  const std::vector<Eigen::Isometry3d> frames = numeric::frames(model, Eigen::VectorXd::Zero(n));  // T_0 .. T_n at q = 0
  DhFrames f{std::vector<Eigen::Vector3d>(n + 1), std::vector<Eigen::Vector3d>(n + 1), std::vector<Eigen::Vector3d>(n + 1),
             frames[n] * model.tool};
  std::vector<Line> axes;  // joint axes at q = 0, in the world frame
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d at_axis = frames[i] * model.joints[i].before;
    axes.push_back({at_axis.translation(), at_axis.linear() * model.joints[i].axis});
  }
  for (int i = 0; i < n; ++i) f.z[i] = axes[i].direction;
  f.z[n] = axes[n - 1].direction;
  std::vector<Eigen::Vector3d> foot_on_previous(n + 1);
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector3d hint = i == 1 ? axes[0].point : f.origin[i - 1];
    common_normal(axes[i - 1], axes[i], hint, f.x[i], foot_on_previous[i], f.origin[i]);
  }
  // Frame n: on the last axis, x_n = x_{n-1} (no twist or offset), at the foot of the tool point.
  if (n == 1) {
    f.x[1] = f.z[0].unitOrthogonal();
    f.origin[1] = axes[0].point;
  } else {
    // x_{n-1} is perpendicular to z_{n-1} = z_n, so it is a valid x_n; the
    // origin is the foot of the tool point on the last axis.
    f.x[n] = f.x[n - 1];
    const Eigen::Vector3d tool_point = f.tool_at_zero.translation();
    f.origin[n] = axes[n - 1].point + (tool_point - axes[n - 1].point).dot(f.z[n]) * f.z[n];
  }
  foot_on_previous[n] = f.origin[n];
  // Frame 0: on axis 1, x_0 = x_1, origin at the foot of x_1's line.
  f.x[0] = (f.x[1] - f.x[1].dot(f.z[0]) * f.z[0]).normalized();
  f.origin[0] = n == 1 ? axes[0].point : foot_on_previous[1];
  return f;
}

std::vector<DhRow> dh_rows(const DhFrames& f, int n) {
  std::vector<DhRow> rows(n);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d foot = f.origin[i - 1] + (f.origin[i] - f.origin[i - 1]).dot(f.z[i - 1]) * f.z[i - 1];
    rows[i - 1].d = (foot - f.origin[i - 1]).dot(f.z[i - 1]);
    rows[i - 1].a = (f.origin[i] - foot).dot(f.x[i]);
    rows[i - 1].alpha = signed_angle(f.z[i - 1], f.z[i], f.x[i]);
    rows[i - 1].theta = signed_angle(f.x[i - 1], f.x[i], f.z[i - 1]);
  }
  return rows;
}

// `text` as a YAML double-quoted scalar (a joint name or description may hold ", #, : or braces).
std::string yaml_quoted(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

// A path for a comment line: line ends become spaces.
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

// The robot file's text: the table (degrees), base, tool and IK preferences.
std::string dh_yaml(const ChainModel& model, const std::vector<DhRow>& rows, const Eigen::Isometry3d& base,
                    const Eigen::Isometry3d& tool, bool modified) {
  const double deg = 180 / M_PI;
  std::string table;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    const bool prismatic = j.type == JointType::Prismatic;
    const double lo = prismatic ? j.lower : j.lower * deg, hi = prismatic ? j.upper : j.upper * deg;
    table += fmt::format(
        "  - {{name: {}, type: {}, a: {:.15g}, d: {:.15g}, alpha: {:.15g}, theta: {:.15g}, limits: [{:.15g}, {:.15g}]}}\n",
        yaml_quoted(j.name), prismatic ? "prismatic" : "revolute", clean(rows[i].a), clean(rows[i].d), clean(rows[i].alpha * deg),
        clean(rows[i].theta * deg), lo, hi);
  }
  auto pose = [&](const Eigen::Isometry3d& t) {
    const Eigen::Vector3d p = t.translation(), r = rpy_of(t.linear()) * deg;
    return fmt::format("{{xyz: [{:.15g}, {:.15g}, {:.15g}], rpy: [{:.15g}, {:.15g}, {:.15g}]}}", clean(p.x()), clean(p.y()),
                       clean(p.z()), clean(r.x()), clean(r.y()), clean(r.z()));
  };
  std::string prefer;
  for (IkPreference p : model.ik_preferences) prefer += (prefer.empty() ? "" : ", ") + std::string(to_string(p));
  std::vector<std::string> ik;
  if (!prefer.empty()) ik.push_back("prefer: [" + prefer + "]");
  if (model.ik_free_joint >= 0) ik.push_back("free_joint: " + std::to_string(model.ik_free_joint + 1));
  prefer = ik.empty() ? "" : "ik: {" + ik[0] + (ik.size() > 1 ? ", " + ik[1] : "") + "}\n";
  return fmt::format(
      "# {} DH table of {} (kinegen export --format {}), checked by forward kinematics.\nname: {}_{}\n"
      "description: {}\nunits: {{length: {}, angle: deg}}\nconvention: {}\nbase: {}\ntool: {}\n{}joints:\n{}",
      modified ? "Modified (Craig)" : "Standard", one_line(model.source_path), modified ? "mdh" : "dh", model.name,
      modified ? "mdh" : "dh", yaml_quoted(model.description + (modified ? " as a modified DH table" : " as a standard DH table")),
      to_string(model.length_unit), modified ? "modified_dh" : "standard_dh", pose(base), pose(tool), prefer, table);
}

// "" when the table's forward kinematics equals the chain's at q = 0 and 199 random configurations, else where not.
std::string fk_mismatch(const ChainModel& model, const std::string& text) {
  const ChainModel dh = parse_robot_text(text, model.source_path + " (its DH table)");
  std::mt19937_64 rng(1);
  const double reach = std::max(model.reach(), 1e-9);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = k == 0 ? Eigen::VectorXd::Zero(model.dof()) : random_configuration(model, rng);
    const Eigen::Isometry3d a = numeric::fk(model, q), b = numeric::fk(dh, q);
    const double dp = (a.translation() - b.translation()).norm() / reach, dr = (a.linear() - b.linear()).norm();
    if (!(dp < 1e-9 && dr < 1e-9)) {
      return fmt::format(
          "the DH construction does not reproduce the chain at q = [{}] (position {:.3g} of reach, "
          "rotation {:.3g})",
          fmt::join(std::vector<double>(q.data(), q.data() + q.size()), ", "), dp, dr);
    }
  }
  return "";
}

}  // namespace

std::optional<std::string> dh_robot_text(const ChainModel& model, std::string* why_not, DhConvention convention) {
  const int n = model.dof();
  const DhFrames f = dh_frames(model);
  std::vector<DhRow> rows = dh_rows(f, n);
  Eigen::Isometry3d tool = f.frame(n).inverse() * f.tool_at_zero;
  // Modified DH (Craig): Tx(a) Rx(alpha) commutes, so row i takes row i-1's
  // alpha and a (row 1 none), and the last row's go into the tool.
  const bool modified = convention == DhConvention::Modified;
  if (modified) {
    tool = Eigen::Translation3d(rows[n - 1].a, 0, 0) * Eigen::AngleAxisd(rows[n - 1].alpha, Eigen::Vector3d::UnitX()) * tool;
    for (int i = n - 1; i >= 0; --i) {
      rows[i].a = i > 0 ? rows[i - 1].a : 0;
      rows[i].alpha = i > 0 ? rows[i - 1].alpha : 0;
    }
  }
  const std::string text = dh_yaml(model, rows, f.frame(0), tool, modified);
  const std::string mismatch = fk_mismatch(model, text);
  if (!mismatch.empty()) {
    *why_not = mismatch;
    return std::nullopt;
  }
  return text;
}

}  // namespace kinegen
