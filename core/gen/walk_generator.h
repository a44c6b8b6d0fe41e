#pragma once
// A procedural, deterministic walk: the project's default clip (assets/walk.bvh).
//
// A CMU-like 31-joint skeleton (the joint names and hierarchy of the CMU BVH conversions,
// our own proportions of a ~1.75 m person, centimetres, Y up, facing and walking along +Z)
// walks `strides` strides whose length, duration and arm swing vary by a few percent from
// stride to stride (smooth, seeded): a near-regular texture (the paper's Sec. 1).
//
// How it is built, so the feet are planted: footsteps are placed in the world first; each
// foot's trajectory is planned from them (its ball of the foot fixed at the footstep while
// it is on the ground: flat, then rolling on the toe; a lifted arc in the swing); the pelvis
// is planned from the footsteps; the legs are solved by analytic two-bone IK (hip -> knee ->
// ankle, knee forward) so the ankle lands exactly on the planned point.
#include <string>
#include <vector>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct WalkParams {
    int strides = 24;                // right-foot touchdown to right-foot touchdown; 1..2000
    double fps = 120;                // 10..1000
    unsigned seed = 1;               // same seed and parameters -> identical frames
    double stride_length_m = 1.4;    // mean stride length (two steps); 0.5..1.6
    double stride_duration_s = 1.1;  // mean stride duration; 0.8..2.5
    double variation = 0.04;      // about the coefficient of variation of stride length, duration, arm swing; 0..0.15
    double arm_swing_deg = 15.0;  // shoulder swing amplitude (forward/back about the mean); 0..60
    double step_width_cm = 16.0;  // lateral distance between the left and right footsteps; 0..40
};

// Ok when `params` is in the documented ranges (and the clip has at most 200000 frames);
// otherwise an error (no file) naming the first parameter out of range, phrased "expected ...".
Status check_walk_params(const WalkParams& params);

// The ground truth of a generated walk, in the motion's unit (cm) and seconds.
struct WalkPlan {
    std::vector<double> stride_start_s;     // right-foot touchdown times, strides + 1 (the last ends the clip)
    std::vector<double> stride_duration_s;  // strides
    std::vector<double> stride_length_cm;   // strides: right ankle travel from touchdown to touchdown
    std::vector<double> arm_swing_scale;    // strides: multiplier of arm_swing_deg, near 1
    std::vector<Vec3> right_footsteps;      // planted right ankle positions, strides + 1
    std::vector<Vec3> left_footsteps;       // planted left ankle positions, strides + 1 (the first precedes frame 0)
    int frame_count = 0;                    // floor(total duration * fps) + 1
};

// The plan generate_walk follows for `params` (which must be valid: empty plan otherwise).
WalkPlan plan_walk(const WalkParams& params);

// The generator's skeleton: 31 animated joints in CMU order (Hips with 6 channels
// Xposition Yposition Zposition Zrotation Yrotation Xrotation, every other joint
// Zrotation Yrotation Xrotation) plus 7 end sites named "<parent>_end"; arms in a T-pose
// at rest, legs straight down, feet flat. 96 channels.
Skeleton walk_skeleton();

// The walk: walk_skeleton(), plan_walk(params).frame_count frames at params.fps, unit
// centimetres, Y up, source_format "generated"; frame 0 is a right-foot touchdown at the
// origin's footstep, the clip starts and ends in motion. Angles are continuous (each frame
// converted with the previous frame as hint). Invalid params: zero frames and the
// validate_walk_params message in `warnings` (never throws).
// Feet: each ToeBase joint is fixed from touchdown to toe-off (60% of its stride), the
// ankle exactly on its planned footstep while the sole is flat (the first 25%), then the
// heel rolls up about the ToeBase; the sole never goes below the ground (y = 0); flat, the
// ankle is 8 cm and the ToeBase and toe tip 2 cm above it.
Motion generate_walk(const WalkParams& params);

}  // namespace motex
