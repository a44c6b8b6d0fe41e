#pragma once
// The "joint" method: the pixel method (core/synth/pixel.h) on whole joints instead of single
// channels (the paper's future work, Sec. 6). The texture's columns form units: the root
// deltas, each joint's position columns, and each joint's rotation channels as one quaternion
// (core/fk.h local_transform, so ASF axes are included). Each frame every unit copies one
// input frame's sample, chosen by the shared per-sample search (core/synth/sample_search.h)
// from the same Gaussian-weighted window distance as pixel, with these per-unit distances,
// each divided by the unit's spread over the inputs: for a rotation the squared geodesic
// angle 2 atan2(|a - s b|, |a + s b|), s = sign(a . b), over the mean squared angle from the
// mean rotation; for root deltas and positions the squared Euclidean distance of the columns
// scaled to unit standard deviation, over the number of columns. Units are weighted by the RV
// coefficient of their per-frame vectors (correlation) or by tree distance (physical). A
// chosen quaternion goes back to Euler channels near the previous output frame's.
#include <cstdint>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/skeleton.h"
#include "core/synth/method.h"
#include "core/synth/settings.h"
#include "core/texture.h"

namespace motex {

struct JointParams {
    int frames = 1200;
    int neighborhood = 20;
    Weighting weighting = Weighting::Correlation;
    int top_k = 0;            // correlation: keep the k largest RV per unit (itself included); 0 = all
    int physical_radius = 2;  // physical: units within this many tree steps
    double epsilon = 0.1;
    int max_run = 0;                                // consecutive input frames one unit may copy; 0 = half a second
    double transition = kDefaultTransitionSeconds;  // seconds a switch's offset decays over; 0 = none
    std::uint64_t seed = 1;
};

// A group of texture columns synthesized together.
struct JointUnit {
    int joint = 0;             // skeleton joint (the root-motion joint for the root deltas)
    bool rotation = false;     // true: the joint's rotation channels, compared as a quaternion
    std::vector<int> columns;  // texture columns, increasing
};

// The units of a texture of `skeleton`: root deltas first, then per joint its position
// columns (if any, not the root-motion joint's) and its rotation columns.
std::vector<JointUnit> joint_units(const Skeleton& skeleton, const std::vector<TextureColumn>& columns);

// RV coefficient between units over the inputs' frames (units x units, symmetric, unit
// diagonal; 0 where a unit does not vary): tr(Sxy Syx) / sqrt(tr(Sxx^2) tr(Syy^2)) of the
// centred per-frame vectors (log map about the mean rotation for a joint, scaled columns
// otherwise).
Eigen::MatrixXd joint_rv_coefficients(const std::vector<Texture>& inputs, const Skeleton& skeleton,
                                      const std::vector<JointUnit>& units);

// Grows a texture of params.frames frames from input.textures (textures of input.skeleton,
// same columns; strides are not read). Fails like synthesize_pixel on bad input or a cancel,
// and when the textures' columns do not match the skeleton. Deterministic for a seed.
Result<MethodOutput> synthesize_joint(const MethodInput& input, const JointParams& params, RunControl& control);

}  // namespace motex
