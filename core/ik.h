#pragma once
// Two-bone leg IK (hip, knee, ankle), used by the foot cleanup (DESIGN.md "Analysis": lock
// planted feet with leg IK). Pure geometry on world positions; no skeleton knowledge.
#include "core/math.h"

namespace motex {

// The shortest rotation taking direction `from` onto direction `to` (neither needs unit
// length). Identity when either is zero; a half turn about a perpendicular axis when they
// are opposite.
Quat rotation_between(const Vec3& from, const Vec3& to);

struct TwoBoneSolution {
    double bend = 0.0;               // radians to add about the hinge axis at the knee (right hand rule)
    Quat swing{1.0, 0.0, 0.0, 0.0};  // world rotation about the hip, applied after the bend
    bool reached = false;            // false when the target lies beyond what the hinge can reach: the
                                     // ankle then ends as near as the hinge allows, on the line to it
};

// Rotates the lower bone (knee -> ankle) about the unit `hinge_axis` through the knee so the
// hip-ankle distance becomes |target - hip| (the smaller of the two bends that do, so the knee
// keeps bending the way it did), then swings the leg about the hip onto the target. The knee
// stays in the plane the hinge turns it in; the swing is the shortest one, so the knee keeps
// pointing where it pointed (its current direction is the pole). Bone lengths never change.
// New knee = hip + swing * (knee - hip); new ankle = hip + swing * (knee - hip + R(bend) (ankle - knee)).
TwoBoneSolution solve_two_bone_ik(const Vec3& hip, const Vec3& knee, const Vec3& ankle, const Vec3& target,
                                  const Vec3& hinge_axis);

// The largest hip-ankle distance the hinge can give (the leg as straight as the hinge turns
// it); at most |knee - hip| + |ankle - knee|.
double two_bone_max_reach(const Vec3& hip, const Vec3& knee, const Vec3& ankle, const Vec3& hinge_axis);

}  // namespace motex
