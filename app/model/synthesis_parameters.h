#pragma once
// The synthesis parameters by name, as `set PARAM VALUE` in a script and the project file
// spell them, with the ranges both accept.
#include <string>
#include <vector>

#include "core/synth/synthesis.h"

namespace motex::app {

// method, frames, seed, neighborhood, weighting, top_k, physical_radius, epsilon, overlap,
// min_jump, patch_frames, blend, pca, stride_order, cleanup.
const std::vector<std::string>& synthesis_parameter_names();

// Sets parameter `name` of `settings` from its text ("30", "tile", "0.5,-1", "on").
// Returns "" on success, else what was expected ("expected neighborhood between 1 and 10000,
// got 0"); `settings` is then unchanged.
std::string set_synthesis_parameter(SynthesisSettings& settings, const std::string& name, const std::string& value);

// "" when every parameter of `settings` is in range, else the first problem ("expected ...").
std::string check_synthesis_settings(const SynthesisSettings& settings);

}  // namespace motex::app
