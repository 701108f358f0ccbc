#include "kinegen/kinematics/closed_form_structure.hpp"

#include <cctype>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "kinegen/core/chain_views.hpp"

namespace kinegen {

using closed_form::AxisChain;

namespace {

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.cross(b).norm() < 1e-9; }

}  // namespace

std::optional<AxisChain> axis_chain(const ChainModel& original, std::string* why_not) {
  if (original.dof() != 6) {
    if (why_not) *why_not = "needs 6 joints, robot has " + std::to_string(original.dof());
    return std::nullopt;
  }
  const ChainModel model = with_z_axes(original);
  AxisChain chain;
  for (int k = 0; k < 6; ++k) {
    const Joint& j = model.joints[k];
    if (j.type != JointType::Revolute) {
      if (why_not) *why_not = "joint " + std::to_string(k + 1) + " is prismatic";
      return std::nullopt;
    }
    chain.offset[k] = j.offset;
    chain.C[k] = k == 0 ? Eigen::Isometry3d(model.base * j.before) : Eigen::Isometry3d(model.joints[k - 1].after * j.before);
  }
  chain.C[6] = model.joints[5].after * model.tool;
  return chain;
}

polish::Chain polish_chain(const ChainModel& original) {
  if (original.dof() != polish::kJoints) {
    throw std::invalid_argument("polish_chain: " + original.name + " has " + std::to_string(original.dof()) + " joints, not 6");
  }
  const ChainModel model = with_z_axes(original);
  polish::Chain chain;
  chain.reach = model.reach() > 0 ? model.reach() : 1.0;
  for (int k = 0; k <= polish::kJoints; ++k) {
    const Eigen::Isometry3d C = k == 0                 ? Eigen::Isometry3d(model.base * model.joints[0].before)
                                : k == polish::kJoints ? Eigen::Isometry3d(model.joints[k - 1].after * model.tool)
                                                       : Eigen::Isometry3d(model.joints[k - 1].after * model.joints[k].before);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) chain.C[k][4 * r + c] = C.linear()(r, c);
      chain.C[k][4 * r + 3] = C.translation()[r];
    }
    if (k == polish::kJoints) break;
    if (model.joints[k].type == JointType::Prismatic) chain.prismatic |= 1u << k;
    chain.offset[k] = model.joints[k].offset;
  }
  return chain;
}

std::optional<closed_form::ParallelAxes> find_parallel_axes(AxisChain chain, double reach, std::string* why_not) {
  auto refuse = [&](const std::string& why) {
    if (why_not) *why_not = why;
    return std::optional<closed_form::ParallelAxes>();
  };
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  for (int k : {2, 3}) {
    const Eigen::Vector3d axis = chain.C[k].linear() * z;  // joint k's axis in joint k-1's frame
    if (!parallel(axis, z)) return refuse("joint axes 2, 3 and 4 are not parallel");
    if (axis.z() < 0) chain.flip(k);
  }
  if (parallel(chain.C[1].linear() * z, z)) return refuse("joint axes 1 to 4 are all parallel");
  closed_form::ParallelAxes s;
  s.reach = reach;
  // C[2], C[3] turn about z only: exactly so, for the planar arm.
  for (int k : {2, 3}) {
    const double psi = closed_form::angle_about_z(chain.C[k].linear());
    chain.C[k].linear() = closed_form::rz(psi).linear();
    (k == 2 ? s.psi2 : s.psi3) = psi;
  }
  const Eigen::Vector2d t2 = chain.C[2].translation().head<2>(), t3 = chain.C[3].translation().head<2>();
  if (t2.norm() < 1e-9 * reach || t3.norm() < 1e-9 * reach) {
    return refuse("the parallel axes 2, 3 and 4 do not form a planar arm (two of them coincide)");
  }
  const Eigen::Vector3d m = chain.C[4].linear().transpose() * z;  // the parallel direction in frame 5
  if (m.head<2>().norm() < 1e-9) return refuse("joint axis 5 is parallel to axes 2, 3 and 4");
  // Axes 5 (z of frame 5) and 6 (C[5]'s z through C[5]'s origin) meet at (0, 0, height).
  const Eigen::Vector3d a6 = chain.C[5].linear() * z, t5 = chain.C[5].translation();
  if (a6.head<2>().norm() < 1e-9) return refuse("joint axes 5 and 6 are parallel");
  const double along = -t5.head<2>().dot(a6.head<2>()) / a6.head<2>().squaredNorm();
  if ((t5 + along * a6).head<2>().norm() > 1e-9 * reach) return refuse("joint axes 5 and 6 do not meet");
  const Eigen::Vector3d meet(0, 0, t5.z() + along * a6.z());
  s.point_in_6 = chain.C[5].inverse() * meet;
  // Zero up to rounding is zero: the generated constant must not depend on how
  // the compiler rounded it (GCC fuses a * b + c at -O2, not at -O1).
  for (int i = 0; i < 3; ++i) {
    if (std::abs(s.point_in_6[i]) < 1e-12 * reach) s.point_in_6[i] = 0;
  }
  s.height = chain.C[2].translation().z() + chain.C[3].translation().z() + (chain.C[4] * meet).z();
  s.chain = chain;
  s.chain.prepare();
  return s;
}

std::optional<closed_form::General6R> find_general_6r(const AxisChain& chain, std::string* why_not) {
  closed_form::General6R s;
  s.chain = chain;
  s.chain.prepare();
  s.left = closed_form::general_6r_left(chain);
  // The structure holds for every arm; check it anyway at random angles.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int k = 0; k < 10; ++k) {
    const double p3 = angle(rng), p4 = angle(rng), p5 = angle(rng);
    const Eigen::Matrix<double, 27, 1> x = closed_form::general_6r_monomials(p3, p4, p5);
    const Eigen::Matrix<double, 14, 1> direct = closed_form::general_6r_left_at(chain, p3, p4, p5);
    if ((s.left * x - direct).norm() > 1e-9 * (1 + direct.norm())) {
      if (why_not) *why_not = "the elimination's equations are not linear in joints 3 to 5 (internal error)";
      return std::nullopt;
    }
  }
  return s;
}

namespace {

// A refusal about the reversed chain in the arm's own joint numbers (joint k is 7 - k).
std::string from_the_tool(std::string why) {
  for (std::size_t i = 0; i < why.size(); ++i) {
    const bool alone = (i == 0 || !std::isdigit(static_cast<unsigned char>(why[i - 1]))) &&
                       (i + 1 == why.size() || !std::isdigit(static_cast<unsigned char>(why[i + 1])));
    if (alone && why[i] >= '1' && why[i] <= '6') why[i] = static_cast<char>('7' - why[i] + '0');
  }
  return "from the tool: " + why;
}

// Whether the elimination recovers a random configuration of the chain.
bool general_6r_recovers(const closed_form::General6R& g, const ChainModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd q = random_configuration(model, rng);
  const std::array<double, 6> phi = g.chain.angles(q);
  const Eigen::Isometry3d target = g.chain.pose(phi);
  bool found = false;
  auto check = [&](const closed_form::Candidate& k) {
    const Eigen::Isometry3d reached = g.chain.pose(k.angles());
    found = found || ((reached.translation() - target.translation()).norm() < 1e-6 * model.reach() &&
                      (reached.linear() - target.linear()).norm() < 1e-6);
  };
  return closed_form::general_6r_solve(g, closed_form::general_6r_right(g.chain, target), target, check) && found;
}

}  // namespace

std::optional<ClosedFormStructure> find_closed_form(const ChainModel& model, std::string* why_not) {
  using Kind = ClosedFormStructure::Kind;
  std::vector<std::string> passed;
  ClosedFormStructure s;
  auto use = [&](Kind kind, const char* name, const char* detail, bool reversed) {
    s.kind = kind;
    s.name = name;
    s.detail = detail;
    s.reversed = reversed;
    s.max_solutions = kind == Kind::General6R ? 16 : 8;
    for (const std::string& p : passed) s.passed += (s.passed.empty() ? "" : "; ") + p;
    return std::optional<ClosedFormStructure>(std::move(s));
  };
  auto refuse = [&](const std::string& last) {
    if (why_not) {
      why_not->clear();
      for (const std::string& p : passed) *why_not += p + "; ";
      *why_not += last;
    }
    return std::optional<ClosedFormStructure>();
  };
  if (model.dof() != 6) return refuse("needs 6 joints, robot has " + std::to_string(model.dof()));
  const ChainModel reversed = reversed_chain(model);
  std::string why;
  if ((s.wrist = find_spherical_wrist(model, &why))) {
    return use(Kind::SphericalWrist, "spherical wrist", "joint axes 4, 5 and 6 meet in one point (Pieper)", false);
  }
  passed.push_back(why);
  if ((s.wrist = find_spherical_wrist(reversed, &why))) {
    return use(Kind::SphericalWrist, "spherical wrist", "joint axes 1, 2 and 3 meet in one point (Pieper, from the tool)", true);
  }
  passed.push_back(from_the_tool(why));
  const double reach = model.reach();
  const std::optional<AxisChain> direct = axis_chain(model, &why);
  if (!direct) return refuse(why + ": no closed form beyond the spherical wrist");
  if ((s.parallel = find_parallel_axes(*direct, reach, &why))) {
    return use(Kind::ParallelAxes, "three parallel axes", "joint axes 2, 3 and 4 parallel, axes 5 and 6 meet", false);
  }
  passed.push_back(why);
  if ((s.parallel = find_parallel_axes(*axis_chain(reversed, nullptr), reach, &why))) {
    return use(Kind::ParallelAxes, "three parallel axes", "joint axes 3, 4 and 5 parallel, axes 1 and 2 meet (from the tool)",
               true);
  }
  passed.push_back(from_the_tool(why));
  // The elimination can lose rank for every target of a special geometry (a
  // singular pencil): try three targets, on the chain and on the chain seen
  // from the tool (which pairs other joints on each side).
  for (bool from_tool : {false, true}) {
    const ChainModel& solved = from_tool ? reversed : model;
    if (!(s.general = find_general_6r(*axis_chain(solved, nullptr), &why))) return refuse(why);
    for (std::uint64_t seed : {5, 6, 7}) {
      if (general_6r_recovers(*s.general, solved, seed)) {
        return use(Kind::General6R, "general 6R",
                   from_tool ? "Raghavan-Roth elimination, 24 x 24 eigenproblem (from the tool)"
                             : "Raghavan-Roth elimination, 24 x 24 eigenproblem",
                   from_tool);
      }
    }
  }
  return refuse("the general elimination loses rank for this arm's geometry");
}

}  // namespace kinegen
