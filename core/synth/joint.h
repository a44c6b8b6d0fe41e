#pragma once
// Method 5, "joint": the pixel method on whole joints (the paper's future work, Sec. 6:
// "synthesize each joint of the motion instead of ... the degrees of freedom separately").
//
// The texture's columns are grouped into units: each joint's rotation channels form one unit
// whose sample is the joint's local rotation as a quaternion (core/fk.h local_transform, so
// ASF axes are included); the root deltas form one unit; position channels of other joints
// form one unit per joint. For every new frame each unit picks, from the input frames whose
// preceding n frames best match the output's last n frames, one input frame and copies that
// frame's sample of the unit, exactly as the pixel method does per channel (Gaussian lag
// weights, (1 + epsilon) draw, a run limit against verbatim replay: see core/synth/pixel.h).
//
// Distances per unit between two samples, each divided by the unit's spread over the inputs
// so that units are comparable:
//  - rotation: the geodesic angle between the quaternions, 2 atan2(|a - s b|, |a + s b|) with
//    s = sign(a . b) (q and -q are one rotation), squared, over the mean squared angle of
//    the inputs' rotations from their mean rotation;
//  - root deltas and positions: the squared Euclidean distance of the columns scaled to unit
//    standard deviation, over the number of columns.
//
// Neighbourhood weights between units ("the correlation of two vectors is yet to be defined"):
// the RV coefficient (Escoufier) of the two units' per-frame vectors: the log map (axis x
// angle, radians) of the rotation relative to its mean rotation for a joint, the scaled
// columns for the root and positions. RV(X, Y) = tr(Sxy Syx) / sqrt(tr(Sxx^2) tr(Syy^2)) with
// S the centred cross-covariances. Why this one: it is in [0, 1], equals rho^2 for two single
// channels (so it generalizes the paper's |rho| up to a square), does not change when either
// joint's axes are rotated (so it does not depend on the Euler order or the ASF axis, unlike
// averaging |rho| over Euler channel pairs), and it handles units of different dimension (a
// 1-dof knee against a 3-dof hip, the 7 root deltas). Physical weighting instead takes every
// unit within physical_radius parent/child steps of the kinematic tree, weight 1.
//
// The chosen quaternion goes back to the joint's Euler channels with quat_to_euler, hinted by
// the previous output frame, so the channels stay continuous.
#include <cstdint>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/skeleton.h"
#include "core/synth/method_output.h"
#include "core/synth/synthesis.h"
#include "core/synth/texture.h"

namespace motex {

struct JointParams {
    int frames = 1200;
    int neighborhood = 20;
    Weighting weighting = Weighting::Correlation;
    int top_k = 0;            // correlation: keep the k largest RV per unit (itself included); 0 = all
    int physical_radius = 2;  // physical: units within this many tree steps
    double epsilon = 0.1;
    int max_run = 0;          // consecutive input frames one unit may copy; 0 = half a second
    std::uint64_t seed = 1;
};

JointParams joint_params(const SynthesisSettings& settings);

// A group of texture columns synthesized together.
struct JointUnit {
    int joint = 0;              // skeleton joint (the root-motion joint for the root deltas)
    bool rotation = false;      // true: the joint's rotation channels, compared as a quaternion
    std::vector<int> columns;   // texture columns, increasing
};

// The units of a texture of `skeleton`: root deltas first, then per joint its position
// columns (if any, not the root-motion joint's) and its rotation columns.
std::vector<JointUnit> joint_units(const Skeleton& skeleton, const std::vector<TextureColumn>& columns);

// RV coefficient between units over the inputs' frames (units x units, symmetric, unit
// diagonal; 0 where a unit does not vary).
Eigen::MatrixXd joint_rv_coefficients(const std::vector<Texture>& inputs, const Skeleton& skeleton,
                                      const std::vector<JointUnit>& units);

// Grows a texture of params.frames frames from `inputs` (textures of `skeleton`, same
// columns). Fails like synthesize_pixel on bad input, and when the textures' columns do not
// match the skeleton. Deterministic for a seed.
Result<MethodOutput> synthesize_joint(const std::vector<Texture>& inputs, const Skeleton& skeleton,
                                      const JointParams& params);

}  // namespace motex
