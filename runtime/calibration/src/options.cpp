// The calibration's vocabulary (every enum both ways, in the CLI's and
// Python's words) and CalibrationOptions::validate.
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/codegen/enum_words.hpp"

namespace kinegen {

namespace {

constexpr EnumWords<CalibrationMethod, 2> kMethods = {
    {{CalibrationMethod::LevenbergMarquardt, "lm"}, {CalibrationMethod::Linear, "linear"}}};
constexpr EnumWords<RobustLoss, 3> kLosses = {
    {{RobustLoss::None, "none"}, {RobustLoss::Huber, "huber"}, {RobustLoss::Cauchy, "cauchy"}}};
constexpr EnumWords<JointTermSet, 5> kTermSets = {{{JointTermSet::None, "none"},
                                                                             {JointTermSet::Compliance, "compliance"},
                                                                             {JointTermSet::Harmonics, "harmonics"},
                                                                             {JointTermSet::All, "all"},
                                                                             {JointTermSet::Auto, "auto"}}};
constexpr EnumWords<PoseWeights, 2> kPoseWeights = {
    {{PoseWeights::Reach, "reach"}, {PoseWeights::Estimated, "estimated"}}};
constexpr EnumWords<Prior, 2> kPriors = {{{Prior::None, "none"}, {Prior::Relevance, "relevance"}}};
constexpr EnumWords<CalibrationKind, 5> kKinds = {{{CalibrationKind::Instrument, "instrument"},
                                                   {CalibrationKind::SensorFrames, "sensor-frames"},
                                                   {CalibrationKind::FixedPoints, "fixed-points"},
                                                   {CalibrationKind::Cameras, "cameras"},
                                                   {CalibrationKind::Loop, "loop"}}};
constexpr EnumWords<Termination, 3> kTerminations = {
    {{Termination::Converged, "converged"}, {Termination::IterationLimit, "iteration-limit"}, {Termination::Failure, "failure"}}};

}  // namespace

const char* to_string(CalibrationMethod method) { return word_of(kMethods, method); }
std::optional<CalibrationMethod> calibration_method_from_string(const std::string& word) { return value_of(kMethods, word); }
const char* to_string(RobustLoss loss) { return word_of(kLosses, loss); }
std::optional<RobustLoss> robust_loss_from_string(const std::string& word) { return value_of(kLosses, word); }
const char* to_string(JointTermSet terms) { return word_of(kTermSets, terms); }
std::optional<JointTermSet> joint_term_set_from_string(const std::string& word) { return value_of(kTermSets, word); }
const char* to_string(PoseWeights weights) { return word_of(kPoseWeights, weights); }
std::optional<PoseWeights> pose_weights_from_string(const std::string& word) { return value_of(kPoseWeights, word); }
const char* to_string(Prior prior) { return word_of(kPriors, prior); }
std::optional<Prior> prior_from_string(const std::string& word) { return value_of(kPriors, word); }
const char* to_string(CalibrationKind kind) { return word_of(kKinds, kind); }
std::optional<CalibrationKind> calibration_kind_from_string(const std::string& word) { return value_of(kKinds, word); }
const char* to_string(Termination termination) { return word_of(kTerminations, termination); }
std::optional<Termination> termination_from_string(const std::string& word) { return value_of(kTerminations, word); }

bool CalibrationOptions::validate(std::string* why, CalibrationKind kind) const {
  const bool arm_only = kind == CalibrationKind::Instrument;
  auto refuse = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (max_iterations < 1) return refuse("max_iterations: expected 1 or more, got " + std::to_string(max_iterations));
  if (folds < 2) return refuse("folds: expected 2 or more, got " + std::to_string(folds));
  if (!(minimum_gain >= 0 && minimum_gain < 1)) return refuse("minimum_gain: expected a fraction from 0 to 1");
  if (method == CalibrationMethod::Linear && loss != RobustLoss::None) {
    return refuse(std::string("the linear iteration has no robust loss: use method lm with loss ") + to_string(loss));
  }
  const bool plain = method == CalibrationMethod::LevenbergMarquardt && loss == RobustLoss::None;
  if (!plain && terms != JointTermSet::None) {
    return refuse(std::string("joint terms (") + to_string(terms) + ") need the Levenberg-Marquardt method and no robust loss, got method " +
                  to_string(method) + " and loss " + to_string(loss));
  }
  if (prior != Prior::None && kind != CalibrationKind::FixedPoints && kind != CalibrationKind::Loop) {
    return refuse(std::string("the ") + to_string(prior) + " prior is for fixed-point and loop calibrations only");
  }
  if (kind == CalibrationKind::Loop && terms != JointTermSet::None) {
    return refuse(std::string("joint terms '") + to_string(terms) + "' on a loop: not supported yet (the lumped-mass compliance "
                  "needs gravity in the chain's base frame, which a loop through moving links does not have)");
  }
  if (prior != Prior::None && !plain) {
    return refuse(std::string("the ") + to_string(prior) + " prior needs the Levenberg-Marquardt method and no robust loss, got "
                  "method " + to_string(method) + " and loss " + to_string(loss));
  }
  if (!plain && !arm_only) {
    return refuse(std::string("this calibration solves for more than the arm (sensor frames, fixed points or a camera mount) "
                              "by Levenberg-Marquardt without a robust loss; got method ") +
                  to_string(method) + " and loss " + to_string(loss));
  }
  return true;
}

}  // namespace kinegen
