// The calibration's vocabulary (every enum both ways, in the CLI's and
// Python's words) and CalibrationOptions::validate.
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/codegen/enum_words.hpp"
#include "arm_problem.hpp"
#include "kinegen/core/error_model.hpp"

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
constexpr EnumWords<PoseWeights, 2> kPoseWeights = {{{PoseWeights::Reach, "reach"}, {PoseWeights::Estimated, "estimated"}}};
constexpr EnumWords<Prior, 2> kPriors = {{{Prior::None, "none"}, {Prior::Relevance, "relevance"}}};
constexpr EnumWords<CalibrationKind, 5> kKinds = {{{CalibrationKind::Instrument, "instrument"},
                                                   {CalibrationKind::SensorFrames, "sensor-frames"},
                                                   {CalibrationKind::FixedPoints, "fixed-points"},
                                                   {CalibrationKind::Cameras, "cameras"},
                                                   {CalibrationKind::Loop, "loop"}}};
constexpr EnumWords<ParameterLevel, 4> kLevels = {{{ParameterLevel::Registration, "registration"},
                                                   {ParameterLevel::JointOffsets, "joint-offsets"},
                                                   {ParameterLevel::Geometric, "geometric"},
                                                   {ParameterLevel::List, "list"}}};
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
const char* to_string(ParameterLevel level) { return word_of(kLevels, level); }
std::optional<ParameterLevel> parameter_level_from_string(const std::string& word) { return value_of(kLevels, word); }

namespace {

// Why the chosen parameters cannot be used (empty: they can).
std::string parameters_problem(const CalibrationOptions& o, CalibrationKind kind) {
  if (o.parameters == ParameterLevel::List && o.parameter_names.empty())
    return "parameters: a list names at least one error parameter";
  if (o.parameters != ParameterLevel::List && !o.parameter_names.empty()) {
    return std::string("parameters: names are given with the list level only, not with ") + to_string(o.parameters);
  }
  for (const auto& [names, option] : {std::pair{&o.parameter_names, "parameters"}, std::pair{&o.fixed, "fix"}}) {
    for (const std::string& name : *names) {
      if (!error_parameter_index(name)) {
        return std::string(option) + ": '" + name.substr(0, 40) +
               "' is not an error parameter (eps_<x|y|z|p|r|s><frame>, as kinegen model prints them)";
      }
    }
  }
  if (kind == CalibrationKind::Cameras && o.parameters == ParameterLevel::Registration) {
    return "parameters: a camera calibration has no registration level: the board's pose and the camera mount, its "
           "registration, are fitted with every level (choose joint-offsets, geometric or a list)";
  }
  return "";
}

}  // namespace

bool CalibrationOptions::validate(std::string* why, CalibrationKind kind) const {
  const bool arm_only = kind == CalibrationKind::Instrument;
  auto refuse = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (const std::string problem = parameters_problem(*this, kind); !problem.empty()) return refuse(problem);
  if (max_iterations < 1) return refuse("max_iterations: expected 1 or more, got " + std::to_string(max_iterations));
  if (folds < 2) return refuse("folds: expected 2 or more, got " + std::to_string(folds));
  if (!(minimum_gain >= 0 && minimum_gain < 1)) return refuse("minimum_gain: expected a fraction from 0 to 1");
  if (method == CalibrationMethod::Linear && loss != RobustLoss::None) {
    return refuse(std::string("the linear iteration has no robust loss: use method lm with loss ") + to_string(loss));
  }
  const bool plain = method == CalibrationMethod::LevenbergMarquardt && loss == RobustLoss::None;
  if (!plain && terms != JointTermSet::None) {
    return refuse(std::string("joint terms (") + to_string(terms) +
                  ") need the Levenberg-Marquardt method and no robust loss, got method " + to_string(method) + " and loss " +
                  to_string(loss));
  }
  if (prior != Prior::None && kind != CalibrationKind::FixedPoints && kind != CalibrationKind::Loop) {
    return refuse(std::string("the ") + to_string(prior) + " prior is for fixed-point and loop calibrations only");
  }
  if (kind == CalibrationKind::Loop && terms != JointTermSet::None && terms != JointTermSet::Harmonics) {
    return refuse(std::string("joint terms '") + to_string(terms) +
                  "' on a loop: only 'harmonics' (the lumped-mass compliance needs gravity in the chain's base frame and "
                  "the links each joint carries, which a loop through moving links does not have)");
  }
  if (prior != Prior::None && !plain) {
    return refuse(std::string("the ") + to_string(prior) +
                  " prior needs the Levenberg-Marquardt method and no robust loss, got "
                  "method " +
                  to_string(method) + " and loss " + to_string(loss));
  }
  const bool robust_frames = kind == CalibrationKind::SensorFrames && method == CalibrationMethod::LevenbergMarquardt;
  if (!plain && !arm_only && !robust_frames) {
    return refuse(std::string("this calibration solves for more than the arm (sensor frames, fixed points or a camera mount) "
                              "by Levenberg-Marquardt (a robust loss in sensor frames only); got method ") +
                  to_string(method) + " and loss " + to_string(loss));
  }
  return true;
}

IdentifiabilityReport calibration_detail::chosen_analysis(const ChainModel& model, Measurement measurement,
                                                          const CalibrationOptions& options,
                                                          const std::function<IdentifiabilityReport(const ParameterChoice&)>& analyze,
                                                          CalibrationResult& result, std::vector<int>* offset_terms) {
  const ParameterChoice choice = offset_terms ? choice_with_offset_terms(model, measurement, options, offset_terms)
                                              : parameter_choice(model, measurement, options);
  IdentifiabilityReport report = analyze(choice);
  if (!choice.everything()) result.choice = summarize_choice(analyze({}), report, choice);
  return report;
}

CalibrationOptions registration_options(const CalibrationOptions& options) {
  CalibrationOptions o = options;
  o.parameters = ParameterLevel::Registration;
  o.parameter_names.clear();
  o.fixed.clear();
  o.terms = JointTermSet::None;
  o.registration_baseline = false;
  return o;
}

bool is_registration_level(const CalibrationOptions& options) {
  return options.parameters == ParameterLevel::Registration && options.fixed.empty() && options.terms == JointTermSet::None;
}

ParameterChoice parameter_choice(const ChainModel& model, Measurement measurement, const CalibrationOptions& options) {
  return calibration_detail::choice_with_offset_terms(model, measurement, options, nullptr);
}

ParameterChoice calibration_detail::choice_with_offset_terms(const ChainModel& model, Measurement measurement,
                                                             const CalibrationOptions& options, std::vector<int>* offset_terms) {
  ParameterChoice choice;
  choice.level = to_string(options.parameters);
  const int count = error_parameter_count(model.dof());
  auto index = [&](const std::string& name, const char* option) {
    const std::optional<int> i = error_parameter_index(name);
    if (!i || *i >= count) {
      throw std::invalid_argument(std::string(option) + ": '" + name.substr(0, 40) + "' is not an error parameter of " + model.name +
                                  " (eps_x0 to " + error_parameter_name(count - 1) + ", as kinegen model prints them)");
    }
    return *i;
  };
  for (const std::string& name : options.fixed) choice.fixed.push_back(index(name, "fix"));
  for (const std::string& name : options.parameter_names) choice.chosen.push_back(index(name, "parameters"));
  if (options.parameters == ParameterLevel::Registration || options.parameters == ParameterLevel::JointOffsets) {
    choice.chosen = registration_parameters(model, measurement);
  }
  if (options.parameters != ParameterLevel::JointOffsets) return choice;
  const auto offsets = joint_offset_parameters(model);
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!offsets[i] && offset_terms) {
      offset_terms->push_back(static_cast<int>(i));
      continue;
    }
    if (!offsets[i]) {
      throw std::invalid_argument("parameters: joint-offsets: the axis of joint " + model.joints[i].name +
                                  " is no coordinate axis "
                                  "through the origin of E_" +
                                  std::to_string(i) + " or E_" + std::to_string(i + 1) +
                                  ", so its zero offset is no single error parameter: name the parameters (--parameters LIST)");
    }
    choice.chosen.push_back(offsets[i]->index);
  }
  return choice;
}

}  // namespace kinegen
