#pragma once
// The one shape of a synthesis method: every method takes a MethodInput, its own parameters
// and a RunControl, and returns a MethodOutput:
//     Result<MethodOutput> synthesize_X(const MethodInput&, const XParams&, RunControl&);
// The facade (core/synth/synthesis.h) builds the input and maps SynthesisSettings to each
// method's parameters, so no method header includes the facade.
#include <vector>

#include "core/analysis/strides.h"
#include "core/skeleton.h"
#include "core/synth/method_output.h"
#include "core/synth/run_control.h"
#include "core/texture.h"

namespace motex {

struct MethodInput {
    const Skeleton& skeleton;                         // of every clip (checked by the facade)
    const std::vector<Texture>& textures;             // one per clip, same columns
    const std::vector<std::vector<Stride>>& strides;  // per clip; empty for methods that need none
};

}  // namespace motex
