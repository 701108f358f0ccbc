// calibrate --parameters LEVEL|LIST and --fix LIST: the parameters a
// calibration identifies (calibration/calibrate.hpp: ParameterLevel), shared by
// every calibration command (instrument, sensor frames, fixed points, loops,
// cameras), and how a calibration's answer is printed.
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/report/calibration_runs.hpp"

namespace kinegen::cli {

struct ParameterOptions {
  std::string parameters;        // a level's word or a comma-separated list of names (empty: geometric)
  std::vector<std::string> fix;  // names (comma-separated or repeated)
};

inline void add_parameter_options(CLI::App* cmd, ParameterOptions& p) {
  cmd->add_option("--parameters", p.parameters,
                  "What to identify: registration (the base or sensor frames, and the tool "
                  "point), joint-offsets (that and each joint's zero offset), geometric (every identifiable parameter: the "
                  "default) or a comma-separated list of parameter names as kinegen model prints them");
  cmd->add_option("--fix", p.fix,
                  "Parameters held at their start values (the robot file's), comma-separated names as kinegen "
                  "model prints them")
      ->delimiter(',');
}

// The level, names and fixed parameters of the command line as options (checked by the library: report::check_parameters).
inline CalibrationOptions parameter_options(const ParameterOptions& p) {
  CalibrationOptions options;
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
  return options;
}

// The same into `options`, checked for this chain and kind before anything is
// read further or solved (UsageError naming --parameters or --fix).
inline void use_parameters(const ParameterOptions& p, const ChainModel& model, CalibrationKind kind, Measurement measurement,
                           CalibrationOptions& options) {
  const CalibrationOptions chosen = parameter_options(p);
  options.parameters = chosen.parameters;
  options.parameter_names = chosen.parameter_names;
  options.fixed = chosen.fixed;
  usage_errors([&] { report::check_parameters(model, kind, measurement, options); }, "", "",
               {{"parameters", "--parameters"}, {"fix", "--fix"}});
}

// A calibration's answer on standard output (JSON or text); with the text, its notes and warnings on standard error.
inline int print_run(const report::CalibrationRun& run, bool as_json, bool verbose = false) {
  for (const std::string& missing : run.report_missing) std::cerr << "warning: report: " << missing << "\n";
  if (as_json) {
    std::cout << run.json.dump(2) << "\n";
    return 0;
  }
  for (const auto& n : run.notes) std::cerr << "note: " << n << "\n";
  for (const auto& w : run.warnings) std::cerr << "warning: " << w << "\n";
  for (const auto& d : verbose ? run.details : std::vector<std::string>{}) std::cerr << d << "\n";
  std::cout << run.text;
  return 0;
}

// A library refusal of calibrate's options, named as the command line names them.
template <class Work>
auto calibrate_errors(Work&& work) {
  return usage_errors(work, "", "",
                      {{"parameters", "--parameters"},
                       {"fix", "--fix"},
                       {"pose_weights", "--pose-weights"},
                       {"cross-validate", "--cross-validate"}});
}

}  // namespace kinegen::cli
