#pragma once
// tile, stride tiles (paper Sec. 3.3): the walk's lattice is its stride period, so whole
// strides are placed one after another and joined with the per-joint seam patch uses
// (core/synth/join.h); the output keeps the input's regularity.
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/synth/join.h"
#include "core/synth/method.h"

namespace motex {

struct TileParams : JoinParams {    // overlap may be 0
    std::vector<int> stride_order;  // indices of strides_in_clip_order to place (empty: random)
};

// Tile synthesis of params.frames frames from input.textures and input.strides. The strides
// of all clips are listed in clip order (strides_in_clip_order, core/analysis/strides.h);
// they are placed in params.stride_order (repeated when the output needs more) or, when it
// is empty, in a seeded random order that never places the same stride twice in a row
// (unless there is only one). Each stride is placed whole, the last one cut to the exact
// length. The join: when the next stride B has at least `overlap` frames before its start in
// its clip, the last n rows of what is built are cut over to the n frames just before B (the
// stride grid does not move); otherwise to B's first n frames, the built part extended by
// the n frames after its last stride's end. params.blend frames
// are cross-faded around each joint's cut. Steps `control` once per stride placed; a cancel
// returns cancelled_error(). Deterministic for a given seed. Fails when strides are empty,
// out of their clip or the parameters are out of range.
Result<MethodOutput> synthesize_tile(const MethodInput& input, const TileParams& params, RunControl& control);

}  // namespace motex
