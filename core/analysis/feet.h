#pragma once
// Finding the feet of a skeleton (paper Sec. 5 needs right-foot touchdowns; metrics and
// cleanup need both feet).
#include <optional>
#include <string>

#include "core/error.h"
#include "core/skeleton.h"

namespace motex {

struct FootJoints {
    int ankle = -1;  // the foot joint (CMU "LeftFoot", ASF "lfoot", Bandai "Foot_L", ...)
    int toe = -1;    // toe joint or the foot's end site; -1 if the skeleton has none
    int hip = -1;    // the thigh joint (two bones above the ankle), for leg IK
    int knee = -1;
};

struct Feet {
    FootJoints left;
    FootJoints right;
};

// Names that override the search (empty = search).
struct FootNames {
    std::string left_ankle, left_toe, right_ankle, right_toe;
};

// Finds both feet by name among common conventions (CMU BVH and ASF, Bandai, games-105,
// Mixamo-like, generic "foot"/"ankle"/"toe" with left/right markers), else from the
// skeleton's shape (the two lowest leaf chains at rest). Fails with a message naming what
// is missing when no pair can be found or an override names no joint.
Result<Feet> find_feet(const Skeleton& skeleton, const FootNames& overrides = {});

}  // namespace motex
