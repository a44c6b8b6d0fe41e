#pragma once
// Foot-skate cleanup (DESIGN.md "Analysis": lock planted feet with leg IK; issue "Synthesis
// engine", Foot cleanup). The paper (Sec. 5, 6) leaves its synthesized walks with sliding feet
// and calls for a post-processing step; this is it. Contacts come from detect_contacts (with the
// steps the refined skate flags: a swing foot dragged past a standing one is not pinned, which
// would stop the step); in
// each contact the foot is pinned horizontally (heel, then toe once the heel lifts), the pin
// is blended in and out, and two-bone leg IK writes the hip and knee (and ankle) rotation
// channels back; the changes to those channels are low-passed over smoothing_seconds, and a jerk
// guard doubles that until mean and 99th-percentile jerk are within max_jerk_ratio of the
// input's ("cleanup that adds nothing"). Only those channels of the two legs change; the pelvis never moves, so where
// a straight leg cannot reach its pin the ankle rises a few millimetres instead (soft IK).
#include "core/analysis/contacts.h"
#include "core/analysis/feet.h"
#include "core/analysis/metrics.h"
#include "core/error.h"
#include "core/motion.h"
#include "core/synth/run_control.h"

namespace motex {

enum class LockAnchor : unsigned char {
    Mean,   // the ankle's mean horizontal position over the contact's heel phase
    First,  // where the ankle is at touchdown
};

struct CleanupParams {
    // Which frames count as planted. The speed threshold is twice detect_contacts' default:
    // a skating foot is by definition faster than a planted one, and a contact detector that
    // rejects it leaves exactly the frames that need pinning unpinned.
    ContactParams contacts{0.05, 1.0, 3, 3};
    SkateParams skate;  // how the report measures skate before and after
    FootNames feet;     // overrides for find_feet
    LockAnchor anchor = LockAnchor::Mean;
    // Frames over which a pin fades in before and out after each contact; -1: about
    // blend_seconds at the motion's rate. Gaps shorter than two blends are crossed smoothly.
    int blend_frames = -1;
    double blend_seconds = 0.25;
    // The jerk guard's first low-pass: a Gaussian of this many seconds over the changes of the
    // leg channels (seconds, not frames: a 30 fps walk has a quarter of a 120 fps one's frames
    // per blend), so that pins start and end without an acceleration spike.
    double smoothing_seconds = 0.03;
    // The jerk guard: exact pins first; while the result's mean or 99th-percentile jerk exceeds
    // this times the input's, the leg changes are low-passed over smoothing_seconds, then twice
    // and four times that; never_worse then restores both legs.
    double max_jerk_ratio = 1.04;
    // Once the ankle rises this far (metres) above its lowest point in the contact while the
    // toe exists, the toe becomes the pinned point (heel-off, push-off roll).
    double heel_lift_m = 0.02;
    // Pin the toe after heel-off, and where a toe swings along the floor round the pinned
    // ankle; false pins the ankle through every contact.
    bool pin_toes = true;
    bool keep_foot_orientation = true;  // rewrite the ankle so the foot keeps its input world rotation
    // Restore a foot's channels when the cleanup measures that foot's GMD skate ratio worse than
    // the input's, or the same ratio with more sliding, and both legs when the jerk guard
    // failed (the issue: "no worse than its input", "cleanup that adds nothing").
    bool never_worse = true;
};

struct FootCleanup {
    int contacts_locked = 0;     // contact intervals pinned
    int frames_changed = 0;      // frames whose leg channels were rewritten
    int unreachable_frames = 0;  // frames where the leg could not reach the pin (ankle left short)
    double max_pin_error_mm =
        0.0;                // largest horizontal distance of the pinned joint from its pin, in contact frames, after FK
    bool reverted = false;  // never_worse restored this foot
};

struct CleanupReport {
    FootCleanup left, right;
    FootSkate before;                // measure_foot_skate of the input (GMD skate, swing-foot drag, refined skate)
    FootSkate after;                 // ... and of the result
    double jerk_mean_ratio = 1.0;    // the result's mean jerk / the input's (at most max_jerk_ratio unless reverted)
    double jerk_p99_ratio = 1.0;     // the same for the 99th percentile
    double smoothing_seconds = 0.0;  // the low-pass the jerk guard settled on (0 when both legs were restored)
};

// Cleans the foot skate of `motion` in place and reports what it did. Fails (leaving `motion`
// untouched) when the motion has no frames, a non-positive frame rate or unit, feet that
// find_feet cannot find, or a leg without a hip and knee with rotation channels above the
// ankle. Deterministic; no randomness. Cost: two to five FK passes (each round pins what the
// previous one left skating) per attempt of the jerk guard (one to four), plus one per
// reverted foot. `control`, when given, is stepped
// once per pass of a foot or of the check; a cancel returns cancelled_error() and leaves
// `motion` untouched.
Result<CleanupReport> cleanup_feet(Motion& motion, const CleanupParams& params = {}, RunControl* control = nullptr);

}  // namespace motex
