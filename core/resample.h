#pragma once
// Changing a motion's frame rate.
#include "core/motion.h"

namespace motex {

// The motion sampled at `fps` over the same duration (first frame kept; the last new
// frame is the last one that fits). Positions are interpolated linearly; a joint's three
// rotation channels are interpolated as quaternions (slerp) and converted back to its
// Euler order, continuous with the previous frame; joints with fewer rotation channels
// rotate about fixed axes, where linear interpolation of the angles is the slerp.
// Requires fps > 0.
Motion resample(const Motion& motion, double fps);

}  // namespace motex
