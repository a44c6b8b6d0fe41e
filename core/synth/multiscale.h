#pragma once
// multiscale, generative patch nearest neighbours over a pyramid of the texture (after GenMM,
// Li et al., SIGGRAPH 2023, "Example-based Motion Synthesis via Generative Motion Matching"):
// no training, every input patch a candidate at every level.
//
// The pyramid works at about 30 fps, the rate GenMM and the metrics of its field use: a
// 120 fps clip is taken every 4th frame (the step is fps / 30 rounded), so a patch is the same
// length in seconds whatever the file's rate (11 frames at 120 fps would be only 92 ms, less
// than a foot contact). The finest level's nearest-neighbour field is then voted again at the
// clip's own rate with patches of the real frames, so the output keeps the input's detail.
#include <cstdint>

#include "core/error.h"
#include "core/synth/method.h"

namespace motex {

struct MultiscaleParams {
    int frames = 1200;  // output length at the clip's rate, 1 .. kMaxSynthesisFrames
    std::uint64_t seed = 1;
    double patch_seconds = 0.37;  // patch length at every level (11 frames at 30 fps)
    int coarse_patches = 5;       // the coarsest level of the longest input is this many patches long
    int rounds = 3;               // match-and-vote rounds per level
    double alpha = 0.01;          // completeness: distances divided by (alpha + the input patch's best)
};

// The working rate of the pyramid and the step that takes a clip there.
constexpr double kMultiscaleFps = 30.0;
int multiscale_step(double fps);

// Multiscale synthesis of params.frames frames from input.textures (clips of one skeleton; no
// strides needed). Levels shrink by 0.75 down to params.coarse_patches patches for the
// longest clip (the output's levels in the same ratios); the coarsest output starts as a
// random arrangement of whole input patches (seeded), then each level, after the coarser
// output is linearly upsampled, runs params.rounds rounds of: every output patch's exact
// nearest input patch (weighted squared distance per value, texture_column_weights) divided by
// (alpha + that input patch's smallest distance to any output patch), then every frame the
// mean of the patches over it. Provenance: per output frame the source frame most of its
// patches agree on; seams: the frames where that source jumps. Steps `control` often; a
// cancel returns cancelled_error(). Fails when a parameter is out of range or no clip is a
// patch long; deterministic for a given seed.
Result<MethodOutput> synthesize_multiscale(const MethodInput& input, const MultiscaleParams& params,
                                           RunControl& control);

}  // namespace motex
