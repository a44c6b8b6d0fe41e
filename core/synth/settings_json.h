#pragma once
// SynthesisSettings as JSON: the CLI report's "parameters" and the project file's "synthesis"
// (which the app reads back through its named parameters, app/model/synthesis_parameters.h).
#include <nlohmann/json.hpp>

#include "core/synth/synthesis.h"

namespace motex {

nlohmann::json settings_json(const SynthesisSettings& settings);

}  // namespace motex
