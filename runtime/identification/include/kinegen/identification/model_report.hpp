// What `kinegen model` says about a robot's error model: which parameters a
// kind of measurement identifies and why not the others, what the campaign
// loses without its distance or touches, and for a loop its way through the
// tree (as JSON or as text; the CLI prints them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/identification/identifiability.hpp"

namespace kinegen {

// Position or pose of the tool; points: the tool held at two fixed points of unknown position, a known
// distance between them; cameras: a camera on the tool (mount unknown) sees a fixed board (pose unknown)
// and the tool point touches it; features: a stereo pair on the tool sees natural features of unknown position.
enum class ModelMeasurement { Position, Pose, Points, Cameras, Features };
inline constexpr EnumWords<ModelMeasurement, 5> kModelMeasurementWords = {{{ModelMeasurement::Position, "position"},
                                                                           {ModelMeasurement::Pose, "pose"},
                                                                           {ModelMeasurement::Points, "points"},
                                                                           {ModelMeasurement::Cameras, "cameras"},
                                                                           {ModelMeasurement::Features, "features"}}};
const char* to_string(ModelMeasurement measurement);
std::optional<ModelMeasurement> model_measurement_from_string(const std::string& word);

struct ModelReport {
  ModelMeasurement measurement = ModelMeasurement::Position;
  IdentifiabilityReport report;
  // Points: also lost without the known distance; cameras: without the touches ("NAME: why").
  std::vector<std::string> lost;
};

ModelReport analyze_model(const ChainModel& model, ModelMeasurement measurement);

// The loop a model was taken along (model --loop A:B): its tree and chain. JSON and text then say the
// loop's way, what it does not see, and what each error frame is in the tree.
struct ModelLoop {
  const TreeModel& tree;
  const TreeChain& loop;
};

// One JSON object (robot, measurement, units, counts, singular values, condition number, each parameter kept
// or why not, lost_without_distance / lost_without_touches, loop), ending in a newline.
std::string model_report_json(const ChainModel& model, const ModelReport& report, const std::optional<ModelLoop>& loop = {});
// Text: each parameter kept or eliminated and why, how many are identifiable, what is lost, the loop's summary.
std::string model_report_text(const ChainModel& model, const ModelReport& report, const std::optional<ModelLoop>& loop = {});

}  // namespace kinegen
