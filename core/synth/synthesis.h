#pragma once
// The synthesis facade: one settings struct for all five methods (DESIGN.md "Methods"), so
// the app can rebuild and re-run it on every change and the CLI can fill it from flags.
#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/motion.h"
#include "core/synth/cleanup.h"
#include "core/synth/method_output.h"
#include "core/synth/settings.h"

namespace motex {

struct SynthesisResult {
    Motion motion;                 // the synthesized walk
    MethodOutput output;           // texture, provenance, seams
    std::optional<CleanupReport> cleanup;  // when settings.cleanup: what the foot cleanup did
    std::map<std::string, double> timings_ms;
};

// Runs the chosen method on one or several clips of one skeleton, then (settings.cleanup)
// the foot cleanup. The output starts where the first clip starts, facing its way. Fails
// (never throws) when the clips differ in skeleton, are too short for the parameters, or
// have no strides where the method needs them. `cancel`, when given and set, stops the run early (the app's live
// preview cancels an outdated run); a cancelled run returns an error "cancelled".
Result<SynthesisResult> synthesize(const std::vector<Motion>& clips, const SynthesisSettings& settings,
                                   const std::atomic<bool>* cancel = nullptr);

}  // namespace motex
