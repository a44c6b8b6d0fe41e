#include "core/analysis/contacts.h"

#include <algorithm>
#include <cmath>

#include "core/percentile.h"

namespace motex {

namespace {

// The heights that decide contact are read at a low percentile rather than the minimum so
// that one glitched frame (a T-pose first frame, a marker swap) does not move the ground.
constexpr double kGroundPercentile = 0.05;
// Seconds of clip over which the local floor is estimated (see local_ground).
constexpr double kGroundWindowS = 1.0;

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

// round(count) clamped to [1, limit]: a frame rate of 1e300 must not overflow an int.
int frames_for(double count, int limit) {
    return static_cast<int>(std::clamp(std::round(count), 1.0, double(std::max(limit, 1))));
}

bool valid_joint(const PoseTrack& poses, int joint) { return joint >= 0 && joint < poses.joint_count(); }

int usable_frames(const Motion& motion, const PoseTrack& poses) {
    return std::min(motion.frame_count(), poses.frame_count());
}

std::vector<double> heights_of(const PoseTrack& poses, int joint, int frames, const Vec3& up) {
    std::vector<double> h(static_cast<size_t>(frames));
    for (int t = 0; t < frames; ++t) h[size_t(t)] = glm::dot(poses.at(t, joint).position, up);
    return h;
}

// Horizontal speed in m/s by a central difference over about 1/30 s (at least one frame
// each side), which keeps capture jitter at 120 fps from reading as motion.
std::vector<double> horizontal_speeds(const Motion& motion, const PoseTrack& poses, int joint, int frames,
                                      const Vec3& up) {
    std::vector<double> speed(static_cast<size_t>(frames), 0.0);
    if (frames < 2) return speed;
    const int half = frames_for(motion.fps / 60.0, frames);
    for (int t = 0; t < frames; ++t) {
        const int a = std::max(0, t - half), b = std::min(frames - 1, t + half);
        if (a == b) continue;
        Vec3 d = poses.at(b, joint).position - poses.at(a, joint).position;
        d -= glm::dot(d, up) * up;
        speed[size_t(t)] = glm::length(d) * motion.unit.metres_per_unit * motion.fps / double(b - a);
    }
    return speed;
}

// The floor under the walker, per frame: the low percentile of the lowest foot joint over
// a window of about a second around the frame. A walk always has a foot down within such
// a window, and a local floor follows captures whose floor is not level (CMU 07_01's
// planted toe rises 5 cm over the clip, as much as the whole height threshold).
std::vector<double> local_ground(const std::vector<double>& lowest, double fps) {
    const int n = static_cast<int>(lowest.size());
    const int half = frames_for(kGroundWindowS * 0.5 * fps, n);
    std::vector<double> ground(lowest.size());
    std::vector<double> window;
    window.reserve(size_t(2 * half + 1));
    for (int t = 0; t < n; ++t) {
        const int a = std::max(0, t - half), b = std::min(n - 1, t + half);
        window.assign(lowest.begin() + a, lowest.begin() + b + 1);
        ground[size_t(t)] = percentile_in_place(window, kGroundPercentile);
    }
    return ground;
}

// Per frame, the lowest height among the feet's joints (+inf where none is valid).
std::vector<double> lowest_foot_heights(const Motion& motion, const PoseTrack& poses, const Feet& feet, int frames) {
    const Vec3 up = up_vector(motion.up_axis);
    std::vector<double> lowest(static_cast<size_t>(std::max(frames, 0)), INFINITY);
    const int joints[] = {feet.left.ankle, feet.left.toe, feet.right.ankle, feet.right.toe};
    for (int t = 0; t < frames; ++t)
        for (int j : joints)
            if (valid_joint(poses, j))
                lowest[size_t(t)] = std::min(lowest[size_t(t)], glm::dot(poses.at(t, j).position, up));
    return lowest;
}

// A joint is planted where it is slow and near its planted height: the local floor plus
// the joint's clearance (an ankle sits some centimetres above the floor even when the
// sole is flat), the clearance being the low percentile of its height above the floor.
std::vector<bool> planted_frames(const Motion& motion, const PoseTrack& poses, int joint,
                                 const std::vector<double>& ground, const ContactParams& params) {
    const int frames = static_cast<int>(ground.size());
    std::vector<bool> planted(static_cast<size_t>(frames), false);
    if (!valid_joint(poses, joint)) return planted;
    const Vec3 up = up_vector(motion.up_axis);
    std::vector<double> above = heights_of(poses, joint, frames, up);
    for (int t = 0; t < frames; ++t) above[size_t(t)] -= ground[size_t(t)];
    const std::vector<double> v = horizontal_speeds(motion, poses, joint, frames, up);
    const double clearance = percentile(above, kGroundPercentile);
    const double threshold = params.height_threshold_m / motion.unit.metres_per_unit;
    for (int t = 0; t < frames; ++t)
        planted[size_t(t)] = above[size_t(t)] - clearance <= threshold && v[size_t(t)] <= params.speed_threshold_m_s;
    return planted;
}

// Runs of `value` in `flags` bounded on both sides by the opposite value and at most
// `max_length` long are flipped.
void flip_short_inner_runs(std::vector<bool>& flags, bool value, int max_length) {
    const int n = static_cast<int>(flags.size());
    int t = 0;
    while (t < n) {
        if (flags[size_t(t)] != value) {
            ++t;
            continue;
        }
        int end = t;
        while (end < n && flags[size_t(end)] == value) ++end;
        const bool bounded = t > 0 && end < n;
        if (bounded && end - t <= max_length) std::fill(flags.begin() + t, flags.begin() + end, !value);
        t = end;
    }
}

// Contact runs shorter than `min_length` are removed, wherever they are.
void drop_short_runs(std::vector<bool>& flags, int min_length) {
    const int n = static_cast<int>(flags.size());
    int t = 0;
    while (t < n) {
        if (!flags[size_t(t)]) {
            ++t;
            continue;
        }
        int end = t;
        while (end < n && flags[size_t(end)]) ++end;
        if (end - t < min_length) std::fill(flags.begin() + t, flags.begin() + end, false);
        t = end;
    }
}

std::vector<bool> foot_contact(const Motion& motion, const PoseTrack& poses, const FootJoints& foot,
                               const std::vector<double>& ground, const ContactParams& params) {
    std::vector<bool> ankle = planted_frames(motion, poses, foot.ankle, ground, params);
    const std::vector<bool> toe = planted_frames(motion, poses, foot.toe, ground, params);
    for (size_t t = 0; t < ankle.size(); ++t) ankle[t] = ankle[t] || toe[t];
    if (params.fill_gaps_frames > 0) flip_short_inner_runs(ankle, false, params.fill_gaps_frames);
    if (params.min_contact_frames > 1) drop_short_runs(ankle, params.min_contact_frames);
    return ankle;
}

}  // namespace

double estimate_ground_height(const Motion& motion, const PoseTrack& poses, const Feet& feet) {
    std::vector<double> lowest = lowest_foot_heights(motion, poses, feet, usable_frames(motion, poses));
    lowest.erase(std::remove_if(lowest.begin(), lowest.end(), [](double h) { return !std::isfinite(h); }),
                 lowest.end());
    return percentile(std::move(lowest), kGroundPercentile);
}

FootContacts detect_contacts(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                             const ContactParams& params) {
    FootContacts out;
    const int frames = std::max(0, usable_frames(motion, poses));
    if (!(motion.unit.metres_per_unit > 0.0) || !(motion.fps > 0.0)) {
        out.left.assign(size_t(frames), false);
        out.right.assign(size_t(frames), false);
        return out;
    }
    out.ground_height = estimate_ground_height(motion, poses, feet);
    std::vector<double> lowest = lowest_foot_heights(motion, poses, feet, frames);
    for (double& h : lowest)
        if (!std::isfinite(h)) h = out.ground_height;  // no valid foot joint: the contacts stay false anyway
    const std::vector<double> ground = local_ground(lowest, motion.fps);
    out.left = foot_contact(motion, poses, feet.left, ground, params);
    out.right = foot_contact(motion, poses, feet.right, ground, params);
    return out;
}

std::vector<int> touchdowns(const std::vector<bool>& contact) {
    std::vector<int> out;
    for (size_t t = 1; t < contact.size(); ++t)
        if (contact[t] && !contact[t - 1]) out.push_back(static_cast<int>(t));
    return out;
}

}  // namespace motex
