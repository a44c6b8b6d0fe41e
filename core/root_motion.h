#pragma once
// Root motion as per-frame local deltas (DESIGN.md "Data model"). Absolute root position
// and heading never repeat in a walk, so synthesis works on what does: the root's speed
// forward and sideways and its yaw rate, all in the character's own heading frame, plus
// its height and the rest of its rotation (tilt and roll once the heading is removed).
// Integrating the deltas gives the trajectory back.

#include "core/eigen.h"
#include "core/motion.h"

namespace motex {

// Columns of RootDeltas::values.
enum RootDeltaColumn : int {
    kForwardSpeed = 0,   // length units per second along the heading at the previous frame
    kSidewaysSpeed = 1,  // length units per second, to the heading's left (up x forward)
    kYawRate = 2,        // degrees per second about the up axis
    kHeight = 3,         // root height above the origin along the up axis, length units
    kTiltX = 4,          // remaining root rotation with the heading removed, as Euler angles
    kTiltY = 5,          // in the root joint's rotation order (degrees, continuous)
    kTiltZ = 6,
    kRootDeltaColumns = 7,
};

struct RootDeltas {
    int joint = 0;  // the joint whose trajectory this is (see root_motion_joint)
    // frames x kRootDeltaColumns. Row t's speeds and yaw rate step from frame t-1 to t;
    // row 0 repeats row 1 so every row is a valid sample (row 0 is not integrated).
    Eigen::Matrix<double, Eigen::Dynamic, kRootDeltaColumns, Eigen::RowMajor> values;
    Vec3 start_position{0.0};    // root world position at frame 0
    double start_heading = 0.0;  // degrees, heading at frame 0
    double fps = 120.0;
};

// Heading (degrees) of a root rotation: the twist of `rotation` about the up axis.
double heading_of(const Quat& rotation, UpAxis up);

// The joint that carries the character's travel: joint 0, unless joint 0 and the chain
// below it stand still and a descendant with position channels moves (the Bandai files
// keep a static "joint_Root" on the ground above a moving "Hips").
int root_motion_joint(const Motion& motion);

// The world trajectory of root_motion_joint(motion) as local deltas.
RootDeltas encode_root_motion(const Motion& motion);

// Writes the channels of joint deltas.joint (its position and rotation columns) from
// `deltas`, which must have motion.frame_count() rows. Decode(encode(m)) reproduces m's
// root trajectory to rounding.
void decode_root_motion(const RootDeltas& deltas, Motion& motion);

}  // namespace motex
