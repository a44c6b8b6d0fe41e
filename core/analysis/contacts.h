#pragma once
// Foot contacts from forward kinematics (DESIGN.md "Analysis").
#include <vector>

#include "core/analysis/feet.h"
#include "core/fk.h"
#include "core/motion.h"

namespace motex {

struct ContactParams {
    double height_threshold_m = 0.05;  // above the estimated ground, at the ankle or toe
    double speed_threshold_m_s = 0.5;  // horizontal speed of that joint
    int fill_gaps_frames = 3;          // contact gaps this short (frames) are filled
    int min_contact_frames = 3;        // contacts shorter than this are dropped
};

struct FootContacts {
    std::vector<bool> left;      // per frame
    std::vector<bool> right;     // per frame
    double ground_height = 0.0;  // estimated ground, motion units along the up axis
};

// Ground height: a low percentile of the feet's heights over the clip (motion units).
double estimate_ground_height(const Motion& motion, const PoseTrack& poses, const Feet& feet);

// Per-frame contact of each foot: ankle or toe within height_threshold of its planted
// height and moving slower than speed_threshold horizontally (central difference over
// about 1/30 s), then gaps filled and blips removed. The planted height is the local
// ground (a low percentile of the lowest foot joint over about a second, which follows a
// floor that is not level) plus the joint's clearance above it (its low percentile: an
// ankle stays some centimetres up with the sole flat). Heights and speeds are in metres
// via motion.unit, along motion.up_axis. Feet naming no joint of `poses` are never in
// contact; the result has min(motion, poses) frames.
FootContacts detect_contacts(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                             const ContactParams& params = {});

// Frames where a contact starts (false -> true), in order.
std::vector<int> touchdowns(const std::vector<bool>& contact);

}  // namespace motex
