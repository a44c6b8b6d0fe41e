#pragma once
// The synthesis facade: one settings struct for every method (DESIGN.md "Methods"), so
// the app can rebuild and re-run it on every change and the CLI can fill it from flags.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/motion.h"
#include "core/synth/cleanup.h"
#include "core/synth/method_output.h"
#include "core/synth/run_control.h"
#include "core/synth/settings.h"

namespace motex {

struct SynthesisResult {
    Motion motion;                         // the synthesized walk
    MethodOutput output;                   // texture, provenance, seams
    std::optional<CleanupReport> cleanup;  // when settings.cleanup: what the foot cleanup did
    std::map<std::string, double> timings_ms;
};

// Runs the chosen method on one or several clips of one skeleton, then (settings.cleanup)
// the foot cleanup. The output starts where the first clip starts, facing its way. Fails
// (never throws) when a setting breaks its rule in the parameter table (validate), the clips
// differ in skeleton, are too short for the parameters, or have no strides where the method
// needs them. `control`, when given, is the caller's hold
// on the run from another thread: its progress goes from 0 to 1 through the stages
// (analysis, method, decode, cleanup; the method the largest share), and a cancel stops the
// run within one output frame, piece or stride (the app's live preview cancels an outdated
// run); a cancelled run returns cancelled_error() (is_cancelled).
Result<SynthesisResult> synthesize(const std::vector<Motion>& clips, const SynthesisSettings& settings,
                                   RunControl* control = nullptr);

}  // namespace motex
