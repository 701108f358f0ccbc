#include "kinegen/robot.hpp"

#include <filesystem>
#include <kinegen/compiled_robots_main.hpp>

#include "kinegen/numeric_reference.hpp"
#include "kinegen/robot_file.hpp"

namespace kinegen {

namespace {

Eigen::Isometry3d to_isometry(const Pose<double>& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pose.rotation;
  t.translation() = pose.translation;
  return t;
}

class NumericRobot final : public Robot {
 public:
  explicit NumericRobot(ChainModel model) : model_(std::move(model)) {}
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return "numeric"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override { return numeric::fk(model_, q); }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override { return numeric::jacobian(model_, q); }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override {
    return numeric::frames(model_, q);
  }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    return numeric::fk_errors(model_, q, eps);
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override {
    return numeric::error_jacobian(model_, q);
  }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override {
    if (q.size() != model_.dof()) numeric::frames(model_, q);  // throws the size error
    std::vector<Eigen::Isometry3d> links;
    for (int i = 0; i < model_.dof(); ++i) {
      const Joint& j = model_.joints[i];
      links.push_back(j.before * numeric::joint_motion(j, q[i] + j.offset) * j.after);
    }
    return links;
  }

 private:
  ChainModel model_;
};

template <class Generated>
class GeneratedRobot final : public Robot {
 public:
  explicit GeneratedRobot(ChainModel model) : model_(std::move(model)) {}
  const ChainModel& model() const override { return model_; }
  const char* backend() const override { return "generated"; }
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const override {
    return to_isometry(Generated::template fk<double>(joints(q)));
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const override {
    return Generated::template jacobian<double>(joints(q));
  }
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const override {
    const auto poses = Generated::template frames<double>(joints(q));
    std::vector<Eigen::Isometry3d> result;
    for (const auto& pose : poses) result.push_back(to_isometry(pose));
    return result;
  }
  Eigen::Isometry3d fk_errors(const Eigen::VectorXd& q, const Eigen::VectorXd& eps) const override {
    if (eps.size() != Generated::kErrorParameters) {
      throw std::invalid_argument("robot '" + model_.name + "' has " + std::to_string(Generated::kErrorParameters) +
                                  " error parameters, got " + std::to_string(eps.size()));
    }
    return to_isometry(Generated::template fk_errors<double>(joints(q), eps));
  }
  Eigen::MatrixXd error_jacobian(const Eigen::VectorXd& q) const override {
    return Generated::template error_jacobian_pose<double>(joints(q));
  }
  std::vector<Eigen::Isometry3d> link_transforms(const Eigen::VectorXd& q) const override {
    std::vector<Eigen::Isometry3d> links;
    for (const auto& pose : Generated::template link_transforms<double>(joints(q))) links.push_back(to_isometry(pose));
    return links;
  }
  std::optional<std::vector<IkSolution>> analytic_ik(const Eigen::Isometry3d& target, const Eigen::VectorXd& current,
                                                     double tolerance) const override {
    if constexpr (Generated::kAnalyticIk) {
      const Pose<double> pose{target.linear(), target.translation()};
      std::vector<IkSolution> solutions;
      for (const auto& s : Generated::ik(pose, joints(current), tolerance)) {
        solutions.push_back({s.q, s.position_residual, s.rotation_residual, s.within_limits, s.wrist_singular,
                             s.shoulder_singular});
      }
      return solutions;
    } else {
      return std::nullopt;
    }
  }

 private:
  typename Generated::template JointVector<double> joints(const Eigen::VectorXd& q) const {
    if (q.size() != Generated::kDof) {
      throw std::invalid_argument("robot '" + model_.name + "' has " + std::to_string(Generated::kDof) +
                                  " joints, got " + std::to_string(q.size()) + " joint values");
    }
    return q;
  }
  ChainModel model_;
};

// The compiled-in robot whose source is exactly `model`'s, if any.
std::unique_ptr<Robot> generated_for(const ChainModel& model) {
  std::unique_ptr<Robot> result;
  const std::string hash = content_hash(model.source_text);
#define KINEGEN_MATCH(G)                                            \
  if (!result && G::kName == model.name && G::kSourceHash == hash) { \
    result = std::make_unique<GeneratedRobot<G>>(model);             \
  }
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_MATCH)
#undef KINEGEN_MATCH
  return result;
}

}  // namespace

std::vector<std::string> compiled_robot_names() {
  std::vector<std::string> names;
#define KINEGEN_NAME(G) names.emplace_back(G::kName);
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_NAME)
#undef KINEGEN_NAME
  return names;
}

std::unique_ptr<Robot> numeric_robot(ChainModel model) { return std::make_unique<NumericRobot>(std::move(model)); }

std::unique_ptr<Robot> load_robot(const std::string& name_or_file) {
  ChainModel model;
  bool found = false;
#define KINEGEN_EMBEDDED(G)                                                                  \
  if (!found && G::kName == name_or_file) {                                                  \
    model = parse_robot_text(std::string(G::kSourceText), std::string(G::kSourceFile));      \
    found = true;                                                                            \
  }
  KINEGEN_FOR_EACH_ROBOT_main(KINEGEN_EMBEDDED)
#undef KINEGEN_EMBEDDED
  if (!found) {
    if (!std::filesystem::exists(name_or_file)) {
      std::string list;
      for (const std::string& n : compiled_robot_names()) list += (list.empty() ? "" : ", ") + n;
      throw UnknownRobot("'" + name_or_file + "' is neither a compiled-in robot (" + list + ") nor a robot file");
    }
    model = load_robot_file(name_or_file);
  }
  if (std::unique_ptr<Robot> generated = generated_for(model)) return generated;
  return numeric_robot(std::move(model));
}

}  // namespace kinegen
