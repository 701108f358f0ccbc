// calibrate --parameters LEVEL|LIST and --fix LIST: the parameters a
// calibration identifies (calibration/calibrate.hpp: ParameterLevel), shared by
// every calibration command (instrument, sensor frames, fixed points, loops, cameras).
#pragma once

#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/calibration/calibrate.hpp"

namespace kinegen::cli {

struct ParameterOptions {
  std::string parameters;        // a level's word or a comma-separated list of names (empty: geometric)
  std::vector<std::string> fix;  // names (comma-separated or repeated)
};

inline void add_parameter_options(CLI::App* cmd, ParameterOptions& p) {
  cmd->add_option("--parameters", p.parameters, "What to identify: registration (the base or sensor frames, and the tool "
                  "point), joint-offsets (that and each joint's zero offset), geometric (every identifiable parameter: the "
                  "default) or a comma-separated list of parameter names as kinegen model prints them");
  cmd->add_option("--fix", p.fix, "Parameters held at their start values (the robot file's), comma-separated names as kinegen "
                  "model prints them")->delimiter(',');
}

// The level, names and fixed parameters of the command line into `options`,
// checked for this chain and kind before anything is read further or solved
// (UsageError naming --parameters or --fix).
inline void use_parameters(const ParameterOptions& p, const ChainModel& model, CalibrationKind kind, Measurement measurement,
                           CalibrationOptions& options) {
  const std::optional<ParameterLevel> level = parameter_level_from_string(p.parameters);
  if (!p.parameters.empty() && (!level || *level == ParameterLevel::List)) {
    options.parameters = ParameterLevel::List;
    std::string name;
    for (std::size_t i = 0; i <= p.parameters.size(); ++i) {
      if (i < p.parameters.size() && p.parameters[i] != ',') {
        if (p.parameters[i] != ' ') name += p.parameters[i];
        continue;
      }
      if (!name.empty() && name != "list") options.parameter_names.push_back(name);
      name.clear();
    }
  } else if (level) {
    options.parameters = *level;
  }
  options.fixed = p.fix;
  const std::initializer_list<std::pair<const char*, const char*>> names = {{"parameters", "--parameters"}, {"fix", "--fix"}};
  if (std::string why; !options.validate(&why, kind) && (why.rfind("parameters: ", 0) == 0 || why.rfind("fix: ", 0) == 0)) {
    throw option_error(std::invalid_argument(why), names);
  }
  try {
    parameter_choice(model, measurement, options);
  } catch (const std::invalid_argument& e) {
    throw option_error(e, names);
  }
}

}  // namespace kinegen::cli
