// Identifiability next to free frames: unknown rigid transforms identified
// with the arm, in front of it (a tracker's frame, a camera's board: it absorbs
// the base error E_0) or behind its last frame (a camera mount: it absorbs the
// last error frame E_n). Every error parameter of such a frame is eliminated,
// and so is any other whose column lies in the span of the free frames'
// columns and the parameters accepted before it (rank test over random
// configurations, the measurement's rows).
#pragma once

#include <string>
#include <vector>

#include "kinegen/identification/identifiability.hpp"

namespace kinegen {

struct FreeFrame {
  int frame = 0;         // the error frame it absorbs: 0 (in front of the arm) or dof() (behind it)
  std::string rule;      // e.g. "sensor-frame"
  std::string absorbed;  // why its own error frame goes, e.g. "the base error E_0 is absorbed by the sensor frames"
};

// Eliminates what the free frames absorb from report (rule of the first free
// frame for the others, with `imitated` as the sentence) and returns the kept
// parameters (also report.kept).
std::vector<int> kept_with_free_frames(const ChainModel& model, IdentifiabilityReport& report,
                                       const std::vector<FreeFrame>& frames, const std::string& imitated);

// Identifiability on a chosen set of parameters (a calibration of some
// parameters only: a loop's registration, calibrate --parameters or --fix).
// Every parameter outside `chosen` is eliminated with `rule` and `why` (held
// at its start value); the chosen ones are kept in the analysis' order while
// each raises the rank, then chosen ones the analysis had eliminated are
// kept when they raise it (what absorbed them is not chosen), their rule
// cleared. Returns the kept parameters (also report.kept), in index order.
std::vector<int> kept_within_chosen(const ChainModel& model, IdentifiabilityReport& report, const std::vector<int>& chosen,
                                    const std::string& rule, const std::string& why);

}  // namespace kinegen
