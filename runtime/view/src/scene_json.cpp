#include "scene_json.hpp"

#include <fmt/format.h>

#include <cmath>

namespace kinegen::view {

using nlohmann::json;

namespace {

// three.js's Matrix4 order: column-major.
json column_major(const Eigen::Isometry3d& t) {
  json out = json::array();
  const Eigen::Matrix4d m = t.matrix();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out.push_back(m(r, c));
  }
  return out;
}

// A mesh file's bytes in the page (the viewer decodes them with atob). Eight
// lines here rather than a dependency: no Debian library the build has offers it.
std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// JSON has no infinity: an unlimited joint's limit is null.
json limit_json(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string number(double v) { return fmt::format("{:.6g}", std::abs(v) < 1e-12 ? 0.0 : v); }

json arm_json(const ChainModel& model, const std::string& role, const std::string& label) {
  json joints = json::array();
  for (const Joint& j : model.joints) {
    joints.push_back({{"axis", {j.axis.x(), j.axis.y(), j.axis.z()}}, {"before", column_major(j.before)}});
  }
  return {{"role", role}, {"label", label}, {"joints", joints}};
}

// The file's DH (or modified DH) table, or the joint origins of a general chain,
// one row per frame: base, joints, tool.
json table_json(const ChainModel& model) {
  const bool degrees = model.file_angle_unit == AngleUnit::Degree;
  const double angle = degrees ? 180.0 / M_PI : 1.0;
  const std::string a_unit = degrees ? "deg" : "rad", l_unit = to_string(model.length_unit);
  json rows = json::array(), frames = json::array();
  auto pose_row = [&](const std::string& name, const Eigen::Isometry3d& t, int frame, std::size_t columns) {
    const Eigen::Vector3d p = t.translation(), rpy = rpy_of(t.rotation());
    json row = {name, fmt::format("xyz {} {} {}", number(p.x()), number(p.y()), number(p.z())),
                fmt::format("rpy {} {} {}", number(rpy.x() * angle), number(rpy.y() * angle), number(rpy.z() * angle))};
    while (row.size() < columns) row.push_back("");
    rows.push_back(row);
    frames.push_back(frame);
  };
  json columns;
  std::string title;
  const bool dh = model.convention && model.dh.size() == model.joints.size();
  if (dh) {
    title = std::string(*model.convention == DhConvention::Modified ? "Modified DH table" : "DH table") + " (" + l_unit + ", " +
            a_unit + ")";
    columns = {"joint", "type", "a", "d", "alpha", "theta", "limits"};
  } else {
    title = "Joint origins (" + l_unit + ", " + a_unit + ")";
    columns = {"joint", "origin", "rotation", "axis", "type", "limits"};
  }
  pose_row("base", model.base, 0, columns.size());
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    const double scale = j.type == JointType::Revolute ? angle : 1.0;
    const std::string limits = fmt::format("[{}, {}]", number(j.lower * scale), number(j.upper * scale));
    if (dh) {
      const DhRow& r = model.dh[i];
      rows.push_back(
          {j.name, to_string(j.type), number(r.a), number(r.d), number(r.alpha * angle), number(r.theta * angle), limits});
    } else {
      const Eigen::Vector3d p = j.before.translation(), rpy = rpy_of(j.before.rotation());
      rows.push_back({j.name, fmt::format("xyz {} {} {}", number(p.x()), number(p.y()), number(p.z())),
                      fmt::format("rpy {} {} {}", number(rpy.x() * angle), number(rpy.y() * angle), number(rpy.z() * angle)),
                      fmt::format("{} {} {}", number(j.axis.x()), number(j.axis.y()), number(j.axis.z())), to_string(j.type),
                      limits});
    }
    frames.push_back(i + 1);
  }
  pose_row("tool", model.tool, model.dof() + 1, columns.size());
  return {{"title", title}, {"columns", columns}, {"rows", rows}, {"frames", frames}};
}

json measurements_json(const Scene& scene) {
  if (scene.points.empty()) return nullptr;
  json points = json::array();
  double sum_nominal = 0, sum_calibrated = 0, largest_nominal = 0, largest_calibrated = 0;
  for (const MeasuredPoint& p : scene.points) {
    const double en = (p.measured - p.nominal).norm(), ec = (p.measured - p.calibrated).norm();
    sum_nominal += en * en;
    sum_calibrated += ec * ec;
    largest_nominal = std::max(largest_nominal, en);
    largest_calibrated = std::max(largest_calibrated, ec);
    points.push_back({{"q", vector_json(p.q)},
                      {"measured", {p.measured.x(), p.measured.y(), p.measured.z()}},
                      {"nominal", {p.nominal.x(), p.nominal.y(), p.nominal.z()}},
                      {"calibrated", {p.calibrated.x(), p.calibrated.y(), p.calibrated.z()}},
                      {"errors", {{"nominal", en}, {"calibrated", ec}}}});
  }
  const double n = static_cast<double>(scene.points.size());
  // Arrows are drawn scaled: the largest residual of each arm shows as a tenth of the reach.
  const double reach = scene.nominal.reach();
  auto scale = [&](double largest) { return largest > 0 ? std::max(1.0, std::round(0.1 * reach / largest)) : 1.0; };
  return {{"points", points},
          {"rms", {{"nominal", std::sqrt(sum_nominal / n)}, {"calibrated", std::sqrt(sum_calibrated / n)}}},
          {"suggestedScale", {{"nominal", scale(largest_nominal)}, {"calibrated", scale(largest_calibrated)}}}};
}

json parameters_json(const Scene& scene) {
  if (!scene.calibrated) return nullptr;
  json identified = json::array(), eliminated = json::array();
  for (const Parameter& p : scene.identified) identified.push_back({{"name", p.name}, {"value", p.value}, {"unit", p.unit}});
  for (const Eliminated& e : scene.eliminated) eliminated.push_back({{"name", e.name}, {"reason", e.reason}});
  return {{"identified", identified}, {"eliminated", eliminated}, {"measurement", scene.measurement}};
}

const char* kind_word(TreeJointKind kind) {
  switch (kind) {
    case TreeJointKind::Revolute: return "revolute";
    case TreeJointKind::Prismatic: return "prismatic";
    case TreeJointKind::Fixed: return "fixed";
    default: return "unsupported";  // drawn at its origin
  }
}

// The tree around a loop's chain: its links and joints, the loop's ends and way, what it does not see.
json tree_json(const TreeLoop& t) {
  json links = json::array(), joints = json::array(), loop_joints = json::array();
  for (const TreeLink& l : t.tree.links) links.push_back({{"name", l.name}, {"parentJoint", l.parent_joint}});
  for (std::size_t i = 0; i < t.tree.joints.size(); ++i) {
    const TreeJoint& j = t.tree.joints[i];
    joints.push_back({{"name", j.name},
                      {"type", kind_word(j.kind)},
                      {"parent", j.parent},
                      {"child", j.child},
                      {"origin", column_major(j.origin)},
                      {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}},
                      {"value", t.values[static_cast<Eigen::Index>(i)]}});
  }
  for (int j : t.loop.joints) loop_joints.push_back(j);
  return {{"links", links},
          {"joints", joints},
          {"a", t.loop.a},
          {"b", t.loop.b},
          {"ancestor", t.loop.ancestor},
          {"loopJoints", loop_joints},
          {"way", describe_way(t.tree, t.loop)},
          {"unseen", unseen_by_loop(t.tree, t.loop)}};
}

}  // namespace

json scene_json(const Scene& scene) {
  const ChainModel& model = scene.nominal;
  json joints = json::array();
  for (const Joint& j : model.joints) {
    joints.push_back(
        {{"name", j.name}, {"type", to_string(j.type)}, {"lower", limit_json(j.lower)}, {"upper", limit_json(j.upper)}});
  }
  json arms = json::array({arm_json(model, "nominal", scene.calibrated ? "nominal arm (grey)" : "arm")});
  if (scene.calibrated) arms.push_back(arm_json(*scene.calibrated, "calibrated", "calibrated arm (blue)"));
  json solutions = json::array();
  for (const Solution& s : scene.solutions) {
    solutions.push_back(
        {{"q", vector_json(s.q)}, {"withinLimits", s.within_limits}, {"singular", s.singular}, {"chosen", s.chosen}});
  }
  json target = nullptr;
  if (scene.target) {
    const Eigen::Vector3d p = scene.target->translation(), rpy = rpy_of(scene.target->rotation());
    const json given =
        scene.target_xyzrpy.size() == 6 ? json(scene.target_xyzrpy) : json{p.x(), p.y(), p.z(), rpy.x(), rpy.y(), rpy.z()};
    target = {{"pose", column_major(*scene.target)}, {"xyzrpy", given}};
  }
  json meshes = json::array();
  for (const Mesh& m : scene.meshes) {
    meshes.push_back({{"frame", m.frame},
                      {"origin", column_major(m.origin)},
                      {"scale", {m.scale.x(), m.scale.y(), m.scale.z()}},
                      {"format", m.format},
                      {"name", m.name},
                      {"data", base64(m.bytes)}});
  }
  return {{"robot",
           {{"name", model.name},
            {"description", model.description},
            {"dof", model.dof()},
            {"lengthUnit", to_string(model.length_unit)},
            {"reach", model.reach()},
            {"source", scene.source_name}}},
          {"joints", joints},
          {"arms", arms},
          {"table", table_json(model)},
          {"q", vector_json(scene.q)},
          {"target", target},
          {"solutions", solutions},
          {"measurements", measurements_json(scene)},
          {"parameters", parameters_json(scene)},
          {"meshes", meshes},
          {"notes", scene.notes},
          {"tree", scene.tree ? tree_json(*scene.tree) : json(nullptr)}};
}

}  // namespace kinegen::view
