#pragma once
// patch, patch-based synthesis: quilting in time (paper Sec. 3.2, after Efros and Freeman
// 2001). The output grows by pieces of patch_frames frames; each piece comes from the window
// of the inputs whose first `overlap` frames best match the end of what is built, and is
// sewn on with the per-joint seam of core/synth/seam.h (the join pieces of core/synth/join.h).
#include <cstdint>

#include "core/eigen.h"
#include "core/error.h"
#include "core/synth/join.h"
#include "core/synth/method.h"

namespace motex {

struct PatchParams : JoinParams {  // overlap at least 1
    int patch_frames = 120;        // frames each piece adds, 1 .. kMaxSynthesisFrames
    int min_jump = 60;             // a piece may not continue within this many frames of where the tail came from
    double epsilon = 0.1;          // windows within (1 + epsilon) of the best are drawn from
};

// Patch synthesis of params.frames frames from input.textures (clips of one skeleton; no
// strides needed): starts with a random block of overlap + patch_frames real frames, then
// repeatedly finds the windows whose overlap-frame start matches the built tail, draws one
// at random (seeded) among the local minima within (1 + params.epsilon) of the best, and
// sews it on (params.blend frames cross-faded around each joint's cut). A window of the clip
// the tail came from must start at least max(params.min_jump, 1) frames away from the tail's
// own continuation, so a clip never simply continues itself: the longest verbatim run is at
// most overlap + patch_frames. Steps `control` once per piece; a cancel returns
// cancelled_error(). Fails when the parameters are out of range or no input is long enough;
// deterministic for a given seed.
Result<MethodOutput> synthesize_patch(const MethodInput& input, const PatchParams& params, RunControl& control);

}  // namespace motex
