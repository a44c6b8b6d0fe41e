#pragma once
// Seamless loops of whole strides (for game engines: play cyclically, export as glTF or BVH).
// A loop of L frames is the clip's frames s .. e-1 (L = e - s spanning whole strides) where
// the n frames after e best match the n frames from s (the best self-overlap). Its first n
// rows are the per-joint seam (core/synth/seam.h) from the frames after e (which continue
// the loop's last frame across the wrap) to the frames from s. So the wrap from the last row
// to the first is the clip's own step e-1 -> e, nothing is duplicated, and the root deltas
// (speeds, yaw rate) run on: integrated, the root keeps walking.
#include <vector>

#include "core/error.h"
#include "core/motion.h"
#include "core/synth/seam.h"
#include "core/texture.h"

namespace motex {

struct LoopParams {
    int overlap = 20;               // frames of the self-overlap and the seam
    SeamParams seam;                // neighbour gap, blend around each joint's cut
    std::vector<int> boundaries;    // right-foot touchdowns (ascending); empty: detected from the contacts,
                                    // or from the cycle period when the contacts give too few
    int boundary_slack = -1;        // loop ends may sit this many frames off a boundary (-1: a tenth of a stride)
    double period_tolerance = 0.1;  // without boundaries: loop length within strides x period x (1 +- this)
};

struct LoopTexture {
    Texture texture;                // the loop, L x columns, starting where the clip starts
    Provenance provenance;          // clip 0, frame of each sample (-1 where blended)
    int start = 0;                  // s: the loop's frames are s .. end-1 of the clip
    int end = 0;                    // e
    std::vector<int> cuts;          // per joint: the row (0 .. n-1) where it switches from frames e.. to frames s..
    double overlap_distance = 0.0;  // weighted squared distance of the chosen self-overlap
};

// The loop texture of `clip` (a texture of `skeleton`) spanning `strides` strides of
// `stride_frames` frames each (or exactly the strides between `params.boundaries`, when
// given). Fails when strides < 1, the clip is too short for strides + the overlap, or the
// boundaries are out of order or too few.
Result<LoopTexture> make_loop_texture(const Skeleton& skeleton, const Texture& clip, int strides, double stride_frames,
                                      const LoopParams& params = {});

// The loop as a motion of clip's skeleton, unit and frame rate (stride length from
// params.boundaries, else the right foot's touchdowns, else the cycle period).
Result<Motion> make_loop(const Motion& clip, int strides, const LoopParams& params = {});

}  // namespace motex
