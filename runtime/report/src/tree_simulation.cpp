// simulate's workflow for a tree's several chains (tree_simulation.hpp).
#include "kinegen/report/tree_simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "kinegen/calibration/loop_views.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

// The instrument's pose in the base link's frame (world_from_sensor) with
// --frame sensor: 2 m in front of the robot and above it, looking back at it.
Eigen::Isometry3d instrument_pose() { return xyz_rpy({2.0, 0.3, 1.4}, {-1.9, 0.05, 1.75}); }

json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The joints on a chain's way, moving and fixed: from each end up to the common ancestor.
std::vector<int> way_joints(const TreeModel& tree, const TreeChain& c) {
  std::vector<int> out;
  for (int end : {c.a, c.b}) {
    for (int link : tree.ancestry(end)) {
      if (link == c.ancestor) break;
      out.push_back(tree.links[link].parent_joint);
    }
  }
  return out;
}

}  // namespace

TreeModel drawn_true_tree(TreeModel tree, const std::vector<int>& joints, double translation_error, double rotation_error,
                          std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  for (int j : joints) {
    Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
    error.translation() = translation_error * Eigen::Vector3d(n(rng), n(rng), n(rng));
    error.linear() = so3::exp(rotation_error * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    Eigen::Isometry3d& origin = tree.joints.at(static_cast<std::size_t>(j)).origin;
    origin = origin * error;
  }
  return tree;
}

namespace {

struct Truth {
  std::vector<std::pair<int, Eigen::Isometry3d>> origins;  // of every joint on the ways
  TreeModel tree;
  std::vector<LinkPoint> markers;  // a --truth-in file's
};

// Every joint on the ways off its origin by a drawn error (origin * error), or the origins of a true tree's URDF.
Truth true_tree(const TreeModel& tree, const std::vector<TreeChain>& chains, const TreeSimulation& in, std::mt19937_64& rng) {
  std::set<int> joints;
  for (const TreeChain& c : chains) {
    for (int j : way_joints(tree, c)) joints.insert(j);
  }
  Truth t;
  if (!in.truth_in.empty()) {
    const TreeModel given = load_urdf_tree(in.truth_in);
    for (int j : joints) {
      const int g = given.joint(tree.joints[j].name);
      if (g < 0 || given.joints[g].parent < 0 || given.links[given.joints[g].parent].name != tree.links[tree.joints[j].parent].name)
        throw std::invalid_argument("--truth-in: " + in.truth_in + " is not a true tree of " + tree.source_path + " (joint " +
                                    tree.joints[j].name + " is not there, or not between the same links)");
      t.origins.emplace_back(j, given.joints[g].origin);
    }
    t.markers = link_points(given);
    t.tree = with_origins(tree, t.origins);
    return t;
  }
  t.tree = drawn_true_tree(tree, {joints.begin(), joints.end()}, in.translation_error, in.rotation_error, rng);
  for (int j : joints) t.origins.emplace_back(j, t.tree.joints[j].origin);
  return t;
}

// A posture: each chain's joints at random values inside their limits (a shared joint drawn once), the others at rest
// (rest_posture: 0, or mid-range when 0 is outside the limits).
Eigen::VectorXd posture(const TreeModel& tree, const std::vector<TreeChain>& chains, std::mt19937_64& rng) {
  Eigen::VectorXd v = rest_posture(tree, {});
  std::vector<bool> drawn(tree.joints.size(), false);
  for (const TreeChain& c : chains) {
    const Eigen::VectorXd q = random_configuration(c.chain, rng);
    for (int i = 0; i < q.size(); ++i) {
      if (!drawn[c.joints[i]]) v[c.joints[i]] = q[i], drawn[c.joints[i]] = true;
    }
  }
  return v;
}

// The moving joints of any chain, in the tree's order: the files' joint columns.
std::vector<int> joint_columns(const std::vector<TreeChain>& chains) {
  std::set<int> used;
  for (const TreeChain& c : chains) used.insert(c.joints.begin(), c.joints.end());
  return {used.begin(), used.end()};
}

std::string header(const TreeModel& tree, const std::vector<int>& columns) {
  std::string text;
  for (int t : columns) text += (text.empty() ? "" : ",") + tree.joints[t].name;
  return text;
}

std::string values(const Eigen::VectorXd& v, const std::vector<int>& columns) {
  std::string text;
  for (int t : columns) text += (text.empty() ? "" : ",") + number_text(v[t]);
  return text;
}

// A marker on its link of the true tree as the nominal tree's link carries it: the fixed joints from the
// last moving joint's link to it are off too, and the marker's offset on the nominal link absorbs them.
Eigen::Vector3d on_nominal_link(const TreeModel& tree, const TreeModel& truth, const TreeChain& c, const Eigen::Vector3d& m) {
  const TreeJoint& last = tree.joints[c.joints.back()];
  const int carrier = c.up.back() ? last.parent : last.child;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.joints.size()));
  const auto n = link_poses(tree, zero), t = link_poses(truth, zero);
  return (n[carrier].inverse() * n[c.b]).inverse() * (t[carrier].inverse() * t[c.b]) * m;
}

struct Files {
  std::string csv, format;
  std::size_t rows = 0;
  json details;
};

// The markers' CSV and format file: one row per posture, each marker in the instrument's (or base link's) frame.
Files marker_files(const TreeModel& tree, const Truth& truth, const std::vector<TreeChain>& chains,
                   const std::vector<LinkPoint>& markers, const TreeSimulation& in, std::mt19937_64& rng) {
  std::vector<TreeChain> true_chains;
  for (const TreeChain& c : chains) true_chains.push_back(tree_chain(truth.tree, tree.links[c.a].name, tree.links[c.b].name));
  const std::vector<int> columns = joint_columns(chains);
  const Eigen::Isometry3d sensor_from_world = in.sensor ? instrument_pose().inverse() : Eigen::Isometry3d::Identity();
  Files f;
  f.csv = header(tree, columns);
  for (const LinkPoint& m : markers) f.csv += fmt::format(",{0}_x,{0}_y,{0}_z", m.name);
  f.csv += "\n";
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int row = 0; row < in.poses; ++row, ++f.rows) {
    const Eigen::VectorXd v = posture(tree, chains, rng);
    std::vector<bool> seen(markers.size());
    for (std::size_t p = 0; p < markers.size(); ++p) seen[p] = u(rng) >= in.hidden;
    if (std::none_of(seen.begin(), seen.end(), [](bool s) { return s; })) seen[rng() % markers.size()] = true;
    f.csv += values(v, columns);
    for (std::size_t p = 0; p < markers.size(); ++p) {
      const Eigen::Vector3d x =
          sensor_from_world * (numeric::fk(true_chains[p].chain, loop_values(chains[p], v)) * markers[p].xyz) +
          in.noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
      f.csv += seen[p] ? fmt::format(",{},{},{}", number_text(x.x()), number_text(x.y()), number_text(x.z())) : ",,,";
    }
    f.csv += "\n";
  }
  f.format = fmt::format(
      "# kinegen simulate: markers on {} links of {} (seed {}), in the {}\ndelimiter: \",\"\njoint_unit: rad\n"
      "position_unit: m\npoints:\n",
      markers.size(), tree.robot_name, in.seed, in.sensor ? "instrument's own frame" : "base link's frame");
  json list = json::array();
  for (std::size_t p = 0; p < markers.size(); ++p) {
    const LinkPoint& m = markers[p];
    f.format += fmt::format("  - {{link: \"{1}\", columns: [\"{0}_x\", \"{0}_y\", \"{0}_z\"], name: \"{0}\"}}\n", m.name, m.link);
    list.push_back({{"name", m.name},
                    {"link", m.link},
                    {"xyz", vector_json(m.xyz)},
                    {"on_nominal_link", vector_json(on_nominal_link(tree, truth.tree, chains[p], m.xyz))}});
  }
  f.details = {{"frame", in.sensor ? "sensor" : "world"}, {"markers", list}, {"hidden", in.hidden}};
  if (in.sensor) {
    const Eigen::Isometry3d s = instrument_pose();
    f.details["sensor_frame"] = {{"xyz", vector_json(s.translation())}, {"rpy", vector_json(rpy_of(s.linear()))}};
  }
  return f;
}

// The contacts' CSV: each tool at each fixed point in `poses` planned configurations of the true tree, off by the noise.
Files contact_files(const TreeModel& tree, const Truth& truth, const std::vector<TreeChain>& chains, const TreeSimulation& in,
                    std::mt19937_64& rng) {
  const std::vector<int> columns = joint_columns(chains);
  Files f;
  f.csv = header(tree, columns) + ",point,tool\n";
  std::normal_distribution<double> n(0, 1);
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const TreeChain t = tree_chain(truth.tree, tree.links[chains[c].a].name, in.tools[c]);
    const auto robot = numeric_robot(t.chain);
    const auto plan = plan_point_poses(t.chain, in.fixed_points, in.poses, in.seed + c);
    for (std::size_t p = 0; p < plan.size(); ++p) {
      for (Eigen::VectorXd q : plan[p]) {
        // The tool misses the point by the noise: one least-squares step of the joints.
        const Eigen::MatrixXd J = robot->jacobian(q).topRows(3);
        q += J.completeOrthogonalDecomposition().solve(in.noise * Eigen::Vector3d(n(rng), n(rng), n(rng)));
        q = q.cwiseMax(t.chain.lower_limits()).cwiseMin(t.chain.upper_limits());
        Eigen::VectorXd v = rest_posture(tree, {});
        for (int i = 0; i < q.size(); ++i) v[t.joints[i]] = q[i];
        f.csv += values(v, columns) + "," + in.fixed_points[p].name + "," + in.tools[c] + "\n";
        ++f.rows;
      }
    }
  }
  json points = json::array();
  for (const NamedPoint& p : in.fixed_points) points.push_back({{"name", p.name}, {"position", vector_json(p.position)}});
  f.details = {{"tools", in.tools}, {"fixed_points", points}};
  return f;
}

// The markers: the given ones (each named by its link, a second on one link "<link>_2"), or the true tree's.
std::vector<LinkPoint> markers_of(const TreeSimulation& in, const Truth& truth) {
  if (in.markers.empty()) return truth.markers;
  std::vector<LinkPoint> out;
  std::map<std::string, int> count;
  for (const NamedPoint& m : in.markers) {
    if (!m.position.allFinite() || m.position.norm() > 10)
      throw std::invalid_argument("--tree-marker " + m.name + ": expected a position within 10 m of the link's origin");
    const int k = ++count[m.name];
    out.push_back({k == 1 ? m.name : m.name + "_" + std::to_string(k), m.name, m.position});
  }
  return out;
}

void check_inputs(const TreeSimulation& in) {
  const bool contacts = !in.tools.empty();
  if (in.out.empty()) throw std::invalid_argument("--out: give the measurement CSV to write");
  if (contacts && !in.markers.empty())
    throw std::invalid_argument("--tree-marker, --tree-tool: markers on links or tools at fixed points, not both");
  if (contacts && in.fixed_points.empty()) throw std::invalid_argument("--tree-tool: give the fixed points it touches (--point)");
  if (!contacts && !in.fixed_points.empty()) throw std::invalid_argument("--point: only with --tree-tool");
  if (contacts && (!in.format_out.empty() || in.sensor || in.hidden > 0))
    throw std::invalid_argument("--tree-tool: contacts have no --format-out, --frame sensor or --hidden");
  if (!contacts && in.format_out.empty())
    throw std::invalid_argument("--format-out: give the format file to write (the markers' links and columns)");
  if (contacts && in.poses < 2) throw std::invalid_argument("--poses: at least 2 contacts per tool and fixed point");
}

}  // namespace

RunOutput simulate_tree(const TreeSimulation& in) {
  check_inputs(in);
  const TreeModel tree = load_urdf_tree(in.robot);
  const std::string base = in.base.empty() ? tree.links[tree.root()].name : in.base;
  const bool contacts = !in.tools.empty();
  std::mt19937_64 rng(in.seed);
  std::vector<TreeChain> chains;
  // The markers' links come from the true tree's file with --truth-in and no --tree-marker: read it first.
  Truth truth;
  if (!contacts && in.markers.empty() && in.truth_in.empty()) throw std::invalid_argument("give --tree-marker or --tree-tool");
  std::vector<LinkPoint> markers;
  if (!contacts && in.markers.empty()) markers = link_points(load_urdf_tree(in.truth_in));
  if (!contacts && !in.markers.empty()) markers = markers_of(in, truth);
  for (const LinkPoint& m : markers) chains.push_back(tree_chain(tree, base, m.link));
  for (const std::string& tool : in.tools) chains.push_back(tree_chain(tree, base, tool));
  if (chains.empty()) throw std::invalid_argument("--truth-in: " + in.truth_in + " stores no markers: give --tree-marker");
  truth = true_tree(tree, chains, in, rng);
  const Files f = contacts ? contact_files(tree, truth, chains, in, rng) : marker_files(tree, truth, chains, markers, in, rng);
  const std::string note = fmt::format("kinegen simulate: the TRUE tree (seed {}), hidden from calibration", in.seed);
  const std::string truth_text =
      in.truth_out.empty() ? "" : tree_urdf_text(tree, truth.origins, contacts ? std::vector<LinkPoint>{} : markers, note);
  check_writable({in.out, in.format_out, in.truth_out});  // refuse before any file is written
  write_file_atomically(in.out, f.csv);
  if (!in.format_out.empty()) write_file_atomically(in.format_out, f.format);
  if (!in.truth_out.empty()) write_file_atomically(in.truth_out, truth_text);
  RunOutput run;
  run.json = {{"robot", tree.robot_name},
              {"mode", contacts ? "tree-contacts" : "tree-points"},
              {"base", base},
              {"measurements", in.out},
              {"format", in.format_out},
              {"rows", f.rows},
              {"noise", in.noise},
              {"units", units_json("m")},
              {"truth", in.truth_out}};
  if (in.truth_in.empty())
    run.json["hidden_errors"] = {
        {"joints", truth.origins.size()}, {"translation", in.translation_error}, {"rotation", in.rotation_error}};
  else run.json["truth_in"] = in.truth_in;
  run.json.update(f.details);
  run.text = fmt::format("simulated {} {} of {} (noise {} m) -> {}{}\n", f.rows, contacts ? "contacts" : "rows of markers",
                         tree.robot_name, in.noise, in.out, in.format_out.empty() ? "" : ", format " + in.format_out);
  if (!in.truth_out.empty())
    run.text += "true tree (" + std::to_string(truth.origins.size()) + " joints off) -> " + in.truth_out + "\n";
  return run;
}

}  // namespace kinegen::report
