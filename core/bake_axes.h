#pragma once
// Baking ASF joint axes into plain Euler channels, so a motion imported from ASF/AMC can be
// written where joints have no pre-rotation (BVH, glTF).
#include "core/motion.h"

namespace motex {

// An equivalent motion in which every joint's axis is the identity. A joint whose axis was
// not the identity gets exactly three rotation channels, listed after its position channels
// (which are kept) in the sequence of its rotation order: its own order when it had three
// rotation channels, otherwise ZYX. Their values are the Euler angles (degrees) of the local
// rotation axis * R * axis^-1, continuous along time. Other joints are copied unchanged.
// Baked joints lose their DOF limits (they described the old channels). FK of the result
// equals FK of the input up to rounding.
Motion bake_joint_axes(const Motion& motion);

// True when q is the identity rotation up to rounding (rotation angle below 1e-12 rad).
bool is_identity_rotation(const Quat& q);

}  // namespace motex
