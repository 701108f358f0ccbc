// plan-poses (for a chain, fixed points, or a loop of a tree) and simulate --loop's draws.
#include "plan_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>

#include "arguments.hpp"
#include "helper_commands.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/report/plans.hpp"

namespace kinegen::cli {

namespace {

constexpr double kDeg = M_PI / 180;

// Each option on its own against the library's checks, so that a message names the option.
ViewLimits view_limits(const ViewOptions& o) {
  ViewLimits v;
  auto check = [&](const char* option) {
    if (const std::string p = v.problem(); !p.empty()) throw UsageError(std::string(option) + ": " + p);
  };
  if (!o.fov.empty()) {
    const std::vector<double> fov = parse_numbers(o.fov, -1, "--fov");
    if (fov.size() != 1 && fov.size() != 2) throw UsageError("--fov '" + o.fov + "': expected DEG (a cone) or H,V (degrees)");
    v.cone = fov.size() == 1;
    v.horizontal = fov[0] * kDeg;
    if (!v.cone) v.vertical = fov[1] * kDeg;
    check("--fov");
  }
  if (!o.range.empty()) {
    const std::vector<double> range = parse_numbers(o.range, 2, "--range");
    v.near = range[0], v.far = range[1];
    check("--range");
  }
  if (o.facing_deg) v.facing = *o.facing_deg * kDeg, check("--facing");
  if (!o.normal.empty()) {
    const std::vector<double> n = parse_numbers(o.normal, 3, "--target-normal");
    v.normal = Eigen::Vector3d(n[0], n[1], n[2]);
    check("--target-normal");
  }
  if (o.clearance) v.clearance = *o.clearance, check("--clearance");
  return v;
}

// The loop, the view limits and the rest of the tree (UsageError / invalid_argument: exit 2).
struct LoopSetup {
  TreeModel tree;
  TreeChain loop;
  std::unique_ptr<LoopView> view;
};

std::unique_ptr<LoopSetup> setup_loop(const RobotArgument& robot, const ViewOptions& o) {
  const auto [a, b] = loop_links(robot);
  auto s = std::make_unique<LoopSetup>();
  s->tree = load_urdf_tree(robot.file);
  s->loop = tree_chain(s->tree, a, b);
  const std::map<std::string, double> held = held_joints(o.joints);
  for (const auto& [name, value] : held) {
    const int t = s->tree.joint(name);
    if (t >= 0 && std::find(s->loop.joints.begin(), s->loop.joints.end(), t) != s->loop.joints.end()) {
      throw UsageError("--joint " + name +
                       ": a joint of the loop's way (the postures choose its values); --joint holds the joints off it");
    }
  }
  ViewLimits limits = view_limits(o);
  if (o.none) limits.clearance = 0;
  s->view = std::make_unique<LoopView>(s->tree, s->loop, limits, rest_posture(s->tree, held));
  return s;
}

}  // namespace

bool ViewOptions::given() const {
  return !fov.empty() || !range.empty() || !normal.empty() || facing_deg || clearance || !joints.empty() || none;
}

void add_view_options(CLI::App* command, ViewOptions& view, bool simulate) {
  command->add_option("--fov", view.fov,
                      "With --loop: the camera's full angle of view, degrees: H,V (horizontal by vertical) or "
                      "one angle (a cone); default 60,45. The camera's frame is link A's, z forward");
  command->add_option("--range", view.range, "With --loop: NEAR,FAR, the target's depth in focus (m); default 0.3,1.5");
  command->add_option("--facing", view.facing_deg,
                      "With --loop: the largest angle between the target's normal and its line of "
                      "sight to the camera, degrees; default 60");
  command->add_option("--target-normal", view.normal,
                      "With --loop: X,Y,Z, the normal of the target's seen face in link B's "
                      "frame, pointing out of it to the camera; default 0,0,1, 0,0,-1 "
                      "for an OpenCV board (z into the board)");
  command->add_option("--clearance", view.clearance,
                      "With --loop: the self-collision test: the smallest distance between two "
                      "links' bones (their frames and child joints' frames), m; default 0.1, 0: no test");
  command->add_option("--joint", view.joints,
                      "With --loop: NAME=VALUE, a joint off the loop's way at this value (radians, m for "
                      "a prismatic joint) for the collision test; default 0, or mid-range; repeatable");
  if (simulate) {
    command->add_flag("--no-view-limits", view.none,
                      "With --loop: random postures anywhere inside the joint limits (the "
                      "loop's pose measured by another instrument than a camera on link A)");
  }
}

report::DrawnPostures loop_simulation_postures(const RobotArgument& robot, const ViewOptions& o,
                                               const std::string& configurations, int count, std::mt19937_64& rng) {
  if (o.none && !configurations.empty()) throw UsageError("--no-view-limits: only without --configurations");
  const auto s = setup_loop(robot, o);
  return report::draw_loop_postures(*s->view, s->tree, s->loop, configurations, count, o.none, rng);
}

namespace {

struct PlanOptions {
  RobotArgument robot;
  std::string out;
  std::vector<std::string> points;
  int count = 50;
  Measurement measure = Measurement::Position;
  ObservabilityIndex criterion = ObservabilityIndex::O1;
  std::uint64_t seed = 1;
  bool json = false;
  ViewOptions view;  // --loop: where the camera sees the target
  const CLI::Option* measure_option = nullptr;
};

int run_plan(const PlanOptions& o) {
  if (o.count < 1) throw UsageError("--count must be at least 1");
  report::RunOutput run;
  const std::initializer_list<std::pair<const char*, const char*>> names = {{"points", "--point"}, {"count", "--count"}};
  if (!o.robot.loop.empty()) {
    if (!o.points.empty() || (o.measure_option->count() && o.measure != Measurement::Pose)) {
      throw UsageError("plan-poses --loop: postures for target poses (no --point, --measure position)");
    }
    if (o.view.none) throw UsageError("--no-view-limits: only with simulate");
    const auto s = setup_loop(o.robot, o.view);
    run = report::plan_loop_postures(*s->view, s->tree, s->loop, o.count, o.criterion, o.seed, o.out);
  } else if (o.view.given()) {
    throw UsageError("--fov, --range, --facing, --target-normal, --clearance, --joint: only with --loop");
  } else if (!o.points.empty()) {
    const auto robot = load_robot(o.robot);
    std::vector<NamedPoint> targets;
    for (const std::string& text : o.points) targets.push_back(usage_errors([&] { return parse_named_point(text); }, "--point "));
    run = usage_errors([&] { return report::plan_fixed_point_poses(robot->model(), targets, o.count, o.seed, o.out); }, "", "",
                       names);
  } else {
    const auto robot = load_robot(o.robot);
    run = usage_errors([&] { return report::plan_chain_poses(robot->model(), o.measure, o.count, o.criterion, o.seed, o.out); },
                       "", "", names);
  }
  std::cout << (o.json ? run.json.dump(2) + "\n" : run.text);
  return 0;
}

}  // namespace

void add_plan_poses(CLI::App& app, Command& command) {
  auto p = std::make_shared<PlanOptions>();
  auto* plan = app.add_subcommand("plan-poses", helper_description("plan-poses"));
  add_robot_options(plan, p->robot);
  plan->add_option("--count", p->count, "Number of poses (per point with --point)");
  auto* point = plan->add_option("--point", p->points,
                                 "Fixed-point contacts: NAME,X,Y,Z of a point the tool will be held at "
                                 "(length unit); repeatable; writes a contacts file for calibrate --points");
  // Contacts measure nothing but the point (positions) and are chosen D-optimal: --measure and --criterion would do nothing.
  auto* measure = plan->add_option("--measure", p->measure, "position or pose (a loop's: pose)")
                      ->transform(words_of({Measurement::Position, Measurement::Pose}));
  p->measure_option = measure;
  point->excludes(measure);
  point->excludes(plan->add_option("--criterion", p->criterion, "O1, O3 or O5")
                      ->transform(words_of({ObservabilityIndex::O1, ObservabilityIndex::O3, ObservabilityIndex::O5})));
  plan->add_option("--seed", p->seed, "Random seed");
  as_output(plan->add_option("--out", p->out, "Configuration CSV"))->required();
  plan->add_flag("--json", p->json, "Print one JSON object");
  add_view_options(plan, p->view, false);
  on_run(plan, command, p, run_plan);
}

}  // namespace kinegen::cli
