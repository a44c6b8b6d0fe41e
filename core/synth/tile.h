#pragma once
// Method 4, stride tiles (paper Sec. 3.3): the walk's lattice is its stride period, so whole
// strides are placed one after another and joined with the per-joint seam of method 3; the
// output keeps the input's regularity.
#include <vector>

#include "core/analysis/strides.h"
#include "core/error.h"
#include "core/motion.h"
#include "core/synth/method_output.h"
#include "core/synth/synthesis.h"
#include "core/synth/texture.h"

namespace motex {

// The strides of each clip: from boundaries[k] (right-foot touchdown frames, ascending,
// inside the clip) when `boundaries` is not empty, else detected from the right foot's
// contacts (core/analysis). Fails when boundaries are given for a different number of
// clips, are out of order or out of range, or a clip's feet cannot be found.
Result<std::vector<std::vector<Stride>>> clip_strides(const std::vector<Motion>& clips,
                                                      const std::vector<std::vector<int>>& boundaries);

// A stride with the clip it is in; strides of several clips are numbered in clip order.
struct PlacedStride {
    int clip = 0;
    Stride stride;
};

// All strides of all clips in clip order (what stride_order indexes). Fails when `strides`
// is not one list per input, a stride lies outside its clip, or there is none at all.
Result<std::vector<PlacedStride>> number_strides(const std::vector<Texture>& inputs,
                                                 const std::vector<std::vector<Stride>>& strides);

// Tile synthesis of settings.frames frames. The strides of all clips are numbered in clip
// order (clip 0's first, ...); they are placed in settings.stride_order (repeated when the
// output needs more) or, when it is empty, in a seeded random order that never places the
// same stride twice in a row (unless there is only one). Each stride is placed whole, the
// last one cut to the exact length. The join: when the next stride B has at least `overlap`
// frames before its start in its clip, the last n rows of what is built are cut over to the
// n frames just before B (the stride grid does not move); otherwise to B's first n frames,
// the built part extended by the n frames after its last stride's end. settings.blend frames
// are cross-faded around each joint's cut. Deterministic for a given seed.
// Fails when strides are empty, out of their clip or settings are out of range.
Result<MethodOutput> synthesize_tile(const Skeleton& skeleton, const std::vector<Texture>& inputs,
                                     const std::vector<std::vector<Stride>>& strides,
                                     const SynthesisSettings& settings);

}  // namespace motex
