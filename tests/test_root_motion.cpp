// Root motion as local deltas must decode back to the original trajectory on real walks.
#include <catch2/catch.hpp>

#include "core/fk.h"
#include "core/io/motion_file.h"
#include "core/resample.h"
#include "core/root_motion.h"
#include "support.h"

using namespace motex;

namespace {

struct Walk {
    const char* path;
    const char* asf;
};

const Walk kWalks[] = {
    {"cmu-bvh/motion-viewer/07_05.bvh", ""},
    {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", ""},
    {"cmu-bvh/motion-viewer/09_12.bvh", ""},  // forward, backward and sideways: the hard case
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", ""},
    {"bvh-dialects/games-105/walk_forward.bvh", ""},
    {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"},
    {"cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"},
};

Motion load(const Walk& walk) {
    LoadOptions options;
    if (*walk.asf) options.asf = test::mocap(walk.asf);
    Result<Motion> m = load_motion(test::mocap(walk.path), options);
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

// The extent of the root's path and of the skeleton: what "1e-6 of the clip's size" means.
double clip_size(const Motion& m) {
    const PoseTrack track = forward_kinematics(m);
    Vec3 lo = track.at(0, 0).position, hi = lo;
    for (int t = 0; t < track.frame_count(); ++t)
        for (int j = 0; j < track.joint_count(); ++j) {
            lo = glm::min(lo, track.at(t, j).position);
            hi = glm::max(hi, track.at(t, j).position);
        }
    return glm::length(hi - lo);
}

double rotation_error(const Quat& a, const Quat& b) { return 1.0 - std::abs(glm::dot(a, b)); }

}  // namespace

TEST_CASE("root deltas decode to the original root trajectory on every real walk", "[root]") {
    for (const Walk& walk : kWalks) {
        INFO(walk.path);
        const Motion original = load(walk);
        const RootDeltas deltas = encode_root_motion(original);
        REQUIRE(deltas.values.rows() == original.frame_count());
        REQUIRE(deltas.values.allFinite());

        Motion decoded = original;
        const Joint& mover = original.skeleton.joints[deltas.joint];
        decoded.frames.middleCols(mover.first_column, mover.channels.size()).setZero();
        decode_root_motion(deltas, decoded);

        const double tolerance = 1e-6 * clip_size(original);
        double worst_position = 0.0, worst_rotation = 0.0, worst_angle = 0.0;
        for (int t = 0; t < original.frame_count(); ++t) {
            const JointTransform a = local_transform(mover, frame_span(original.frames, t));
            const JointTransform b = local_transform(mover, frame_span(decoded.frames, t));
            worst_position = std::max(worst_position, glm::length(a.position - b.position));
            worst_rotation = std::max(worst_rotation, rotation_error(a.rotation, b.rotation));
            for (size_t i = 0; i < mover.channels.size(); ++i) {
                const int c = mover.first_column + static_cast<int>(i);
                worst_angle = std::max(worst_angle, std::abs(original.frames(t, c) - decoded.frames(t, c)));
            }
        }
        CHECK(worst_position < tolerance);
        CHECK(worst_rotation < 1e-12);
        // Same Euler branch as the file: the decoded channels are the original numbers.
        CHECK(worst_angle < 1e-6 * std::max(1.0, clip_size(original)));
    }
}

TEST_CASE("the travelling joint is the root, or the first moving joint below a static root", "[root]") {
    CHECK(root_motion_joint(load(kWalks[0])) == 0);
    const Motion bandai = load(kWalks[3]);  // joint_Root stays on the ground, Hips travels
    CHECK(bandai.skeleton.joints[root_motion_joint(bandai)].name == "Hips");
}

TEST_CASE("a straight walk's deltas: steady forward speed, little sideways motion or turning", "[root]") {
    const Motion m = load(kWalks[3]);  // Bandai straight walk, about 10 m in 9 s
    const RootDeltas d = encode_root_motion(m);
    const double metres = m.unit.metres_per_unit;
    const double mean_forward = std::abs(d.values.col(kForwardSpeed).mean()) * metres;
    const double mean_sideways = std::abs(d.values.col(kSidewaysSpeed).mean()) * metres;
    const double net_turn = std::abs(d.values.col(kYawRate).sum() / m.fps);
    CHECK(mean_forward + mean_sideways > 0.8);  // walking pace, m/s
    CHECK(mean_forward + mean_sideways < 1.6);
    CHECK(net_turn < 45.0);
    // Height stays near the hips' height (about 0.9 m) while walking.
    CHECK(d.values.col(kHeight).mean() * metres > 0.7);
    CHECK(d.values.col(kHeight).mean() * metres < 1.1);
}

TEST_CASE("resampling keeps the duration and the pose at shared instants", "[resample]") {
    const Motion m = load(kWalks[0]);              // 120 fps
    const Motion half = resample(m, m.fps / 2.0);  // the file says 0.0083333 s: not exactly 120 fps
    CHECK(half.fps == m.fps / 2.0);
    CHECK(half.frame_count() == (m.frame_count() - 1) / 2 + 1);
    // Frame 10 at 60 fps is frame 20 at 120 fps: identical channels.
    for (int c = 0; c < m.channel_count(); ++c) CHECK(half.frames(10, c) == Approx(m.frames(20, c)).margin(1e-6));

    const Motion up = resample(m, m.fps * 2.0);
    CHECK(up.frame_count() == (m.frame_count() - 1) * 2 + 1);
    // A new frame between two originals: each joint's rotation is the slerp midpoint.
    const PoseTrack original = forward_kinematics(m);
    std::vector<JointTransform> mid(m.skeleton.joints.size());
    world_transforms(up.skeleton, frame_span(up.frames, 201), mid);
    for (int j = 0; j < m.skeleton.joint_count(); ++j) {
        const Vec3 between = 0.5 * (original.at(100, j).position + original.at(101, j).position);
        CHECK(glm::length(mid[j].position - between) < 0.05);  // CMU units: within 3 mm
    }
    CHECK(up.validate().ok());
}
