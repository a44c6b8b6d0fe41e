// The joint method (the pixel method on whole joints as quaternions), on real CMU walks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "cancel_support.h"
#include "core/analysis/metrics.h"
#include "core/analysis/novelty.h"
#include "core/fk.h"
#include "core/io/motion_file.h"
#include "core/synth/joint.h"
#include "core/synth/pixel.h"
#include "core/synth/settings.h"
#include "core/synth/synthesis.h"
#include "core/texture.h"
#include "support.h"
#include "synth_support.h"

using namespace motex;

namespace {

// CMU 07_05 as BVH without the conversion's T-pose frame 0.
const Motion& walk_motion() {
    static const Motion m = [] {
        Result<Motion> loaded = load_motion(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
        REQUIRE(loaded.ok());
        Motion walk = *loaded;
        walk.frames = FrameImage(walk.frames.bottomRows(walk.frame_count() - 1));
        return walk;
    }();
    return m;
}

const Texture& walk() {
    static const Texture t = make_texture(walk_motion());
    return t;
}

JointParams params(std::uint64_t seed, Weighting weighting = Weighting::Correlation) {
    JointParams p;
    p.seed = seed;
    p.weighting = weighting;
    p.transition = 0.0;  // the search's own choices, copied as they are; transitions are tested on their own
    return p;
}

Result<MethodOutput> joint(const std::vector<Texture>& textures, const Skeleton& skeleton, const JointParams& params,
                           RunControl& control) {
    const std::vector<std::vector<Stride>> no_strides;
    return synthesize_joint(MethodInput{skeleton, textures, no_strides}, params, control);
}

Result<MethodOutput> joint(const std::vector<Texture>& textures, const Skeleton& skeleton, const JointParams& params) {
    RunControl control;
    return joint(textures, skeleton, params, control);
}

double max_abs_step(const Eigen::Ref<const Eigen::VectorXd>& column) {
    return (column.tail(column.size() - 1) - column.head(column.size() - 1)).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("joint rejects bad input", "[synth][joint]") {
    const Skeleton& skeleton = walk_motion().skeleton;
    const Texture& t = walk();
    CHECK_FALSE(joint({}, skeleton, params(1)).ok());
    JointParams p = params(1);
    p.neighborhood = 0;
    CHECK_FALSE(joint({t}, skeleton, p).ok());
    p = params(1);
    p.epsilon = std::nan("");
    CHECK_FALSE(joint({t}, skeleton, p).ok());

    Texture short_clip = t;
    short_clip.values = t.values.topRows(10);
    const Result<MethodOutput> too_short = joint({short_clip}, skeleton, params(1));
    REQUIRE_FALSE(too_short.ok());
    CHECK(too_short.error().message.find("expected an input longer than the neighborhood") != std::string::npos);

    // A texture of another skeleton (the CMU ASF has 62 channels, this BVH 96).
    LoadOptions options;
    options.asf = test::mocap("cmu-amc/mocapPlayer/07-walk.asf");
    const Result<Motion> amc = load_motion(test::mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), options);
    REQUIRE(amc.ok());
    const Result<MethodOutput> other = joint({make_texture(*amc)}, skeleton, params(1));
    REQUIRE_FALSE(other.ok());
    CHECK(other.error().message.find("to be a texture of the skeleton") != std::string::npos);
}

TEST_CASE("joint units and their RV coefficients", "[synth][joint]") {
    const Skeleton& skeleton = walk_motion().skeleton;
    const std::vector<JointUnit> units = joint_units(skeleton, walk().columns);
    // 07_05.bvh: root (7 deltas) + 30 rotating joints with 3 channels each (= 97 columns).
    REQUIRE(units.front().columns.size() == kRootDeltaColumns);
    int covered = 0;
    for (const JointUnit& u : units) covered += static_cast<int>(u.columns.size());
    CHECK(covered == walk().column_count());

    const Eigen::MatrixXd rv = joint_rv_coefficients({walk()}, skeleton, units);
    CHECK(rv.isApprox(rv.transpose()));
    CHECK((rv.diagonal().array() == 1.0).all());
    CHECK(rv.minCoeff() >= 0.0);
    CHECK(rv.maxCoeff() <= 1.0 + 1e-12);
    // In a walk the two hips swing together (one forward as the other goes back).
    auto unit_of = [&](const char* name) {
        const int j = *skeleton.find(name);
        for (std::size_t u = 0; u < units.size(); ++u)
            if (units[u].joint == j && units[u].rotation) return static_cast<int>(u);
        return -1;
    };
    const int left_hip = unit_of("LeftUpLeg"), right_hip = unit_of("RightUpLeg"), head = unit_of("Head");
    REQUIRE(left_hip >= 0);
    REQUIRE(right_hip >= 0);
    REQUIRE(head >= 0);
    INFO("RV hips " << rv(left_hip, right_hip) << ", hip-head " << rv(left_hip, head));
    CHECK(rv(left_hip, right_hip) > 0.5);
    CHECK(rv(left_hip, right_hip) > rv(left_hip, head));
}

TEST_CASE("joint grows a CMU walk that keeps walking", "[synth][joint]") {
    const Texture& in = walk();
    const Skeleton& skeleton = walk_motion().skeleton;
    for (Weighting weighting : {Weighting::Correlation, Weighting::Physical}) {
        const Result<MethodOutput> out = joint({in}, skeleton, params(5, weighting));
        REQUIRE(out.ok());
        const MethodOutput& o = *out;
        INFO(o.notes.back());
        REQUIRE(o.values.rows() == 1200);
        REQUIRE(o.values.cols() == in.column_count());
        CHECK(o.values.allFinite());

        const int replay = longest_replay_run(o.provenance);
        INFO("longest replay run " << replay << " frames");
        CHECK(replay < static_cast<int>(1.1 * in.fps));
        CHECK(o.seams.size() > 10);
        // Seams from above, as for pixel (test_synth_pixel.cpp): a unit keeps its continuation
        // when it is a pick, so it jumps where its window no longer matches or after the replay
        // guard's half second (at least 1.6 jumps per 100 frames). Measured on 07_05, seeds
        // 1, 5, 7: correlation 4.7-5.2 jumps per column per 100 frames and a seam in 50-55 of
        // 100 frames; physical 10.1-12.9 and 90-94 of 100. Without coherence (a draw among the
        // picks every frame) it was 33-49 per column and a seam in every frame.
        const bool physical = weighting == Weighting::Physical;
        const double jumps = test::column_jumps_per_100_frames(o, 20);
        const double seams = 100.0 * static_cast<double>(o.seams.size()) / (o.values.rows() - 20);
        INFO("jumps per column per 100 frames " << jumps << ", seams per 100 frames " << seams);
        CHECK(jumps > 1.5);
        CHECK(jumps < (physical ? 20.0 : 8.0));
        CHECK(seams < (physical ? 98.0 : 70.0));

        // A whole joint jumps to a close match (after a run it must jump at least n frames
        // away, ReplayGuard), and the Euler angles come back from its quaternion
        // continuously: no 360 or gimbal flips, which would be 50x and more.
        double worst_ratio = 0.0;
        for (int c = 0; c < in.column_count(); ++c) {
            if (!in.columns[c].is_angle) continue;
            worst_ratio =
                std::max(worst_ratio, max_abs_step(o.values.col(c)) / std::max(max_abs_step(in.values.col(c)), 1e-9));
        }
        INFO("worst angle step ratio output/input " << worst_ratio);
        CHECK(worst_ratio < 12.0);

        const double in_speed = in.values.col(kForwardSpeed).mean();
        const double got = o.values.col(kForwardSpeed).sum() / in.fps;
        const double expected = in_speed * o.values.rows() / in.fps;
        INFO("travel " << got << " expected " << expected);
        CHECK(got == Approx(expected).epsilon(0.3));

        // The poses are the input's: every rotation sample reproduces its source frame's
        // joint rotation (the Euler angles may differ by the equivalent solution).
        const Motion synthesized =
            make_motion(Texture{o.values, in.columns, in.fps, in.root_joint, {}, 0.0}, walk_motion());
        const std::vector<JointUnit> units = joint_units(skeleton, in.columns);
        double worst_angle = 0.0;
        for (int t = 0; t < synthesized.frame_count(); t += 37)
            for (const JointUnit& u : units) {
                if (!u.rotation) continue;
                const int source = o.provenance.frame(t, u.columns.front());
                const Joint& joint = skeleton.joints[u.joint];
                const Quat a = local_transform(joint, frame_span(synthesized.frames, t)).rotation;
                const Quat b = local_transform(joint, frame_span(walk_motion().frames, source)).rotation;
                worst_angle = std::max(worst_angle, 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
            }
        CHECK(worst_angle < 1e-6);
    }
}

TEST_CASE("joint is deterministic for a seed", "[synth][joint]") {
    const Skeleton& skeleton = walk_motion().skeleton;
    JointParams p = params(9);
    p.frames = 300;
    const MethodOutput a = *joint({walk()}, skeleton, p);
    const MethodOutput b = *joint({walk()}, skeleton, p);
    CHECK(a.values == b.values);
    CHECK(a.provenance.frame == b.provenance.frame);
    p.seed = 10;
    const MethodOutput c = *joint({walk()}, skeleton, p);
    CHECK(a.values != c.values);
}

TEST_CASE("joint handles ASF joints with fewer than three rotation channels", "[synth][joint]") {
    LoadOptions options;
    options.asf = test::mocap("cmu-amc/mocapPlayer/07-walk.asf");
    std::vector<Texture> clips;
    Motion first;
    for (const char* name : {"07_01-walk.amc", "07_05-walk.amc"}) {
        const Result<Motion> m = load_motion(test::mocap(std::string("cmu-amc/mocapPlayer/") + name), options);
        REQUIRE(m.ok());
        if (clips.empty()) first = *m;
        clips.push_back(make_texture(*m));
    }
    JointParams p = params(2);
    p.frames = 600;
    const Result<MethodOutput> out = joint(clips, first.skeleton, p);
    REQUIRE(out.ok());
    CHECK(out->values.allFinite());
    // A 1-dof knee (ASF "rx") gets back exactly the source frame's angle.
    const int knee = *first.skeleton.find("ltibia");
    const std::vector<TextureColumn>& cols = clips.front().columns;
    int knee_column = -1;
    for (int c = 0; c < static_cast<int>(cols.size()); ++c)
        if (cols[c].joint == knee && cols[c].is_angle) knee_column = c;
    REQUIRE(knee_column >= 0);
    double worst = 0.0;
    for (int t = 0; t < p.frames; ++t) {
        const int clip = out->provenance.clip(t, knee_column), frame = out->provenance.frame(t, knee_column);
        worst = std::max(worst, std::abs(out->values(t, knee_column) - clips[clip].values(frame, knee_column)));
    }
    CHECK(worst < 1e-6);
}

TEST_CASE("joint returns within 20 ms of a cancel", "[synth][joint][cancel]") {
    // Runs of 20000 frames (seconds of work) on a thread, cancelled from here in the middle:
    // each sees the cancel at its next output frame. (At the longest output, 200000 frames,
    // most of the latency is giving back the output's 155 MB, not the check: about 2 ms here,
    // 120 to 170 ms under AddressSanitizer.)
    JointParams p = params(1);
    p.frames = 20000;
    const auto run = [&](RunControl& control) { return joint({walk()}, walk_motion().skeleton, p, control); };
    const double best_ms = test::best_cancel_latency_ms(run, 0.01, 3, [](const test::CancelledRun& attempt) {
        CHECK_FALSE(attempt.finished_first);
        CHECK(attempt.cancelled);
        WARN("joint returned " << attempt.latency_ms << " ms after the cancel, at progress "
                               << attempt.progress_at_cancel);
    });
    CHECK(best_ms < test::kCancelBoundMs);
}

TEST_CASE("joint's transitions smooth the jumps of its units", "[synth][joint][transition]") {
    const test::JerkFigures off = test::walk_jerk(walk_motion(), Method::Joint, 0.0);
    const test::JerkFigures on = test::walk_jerk(walk_motion(), Method::Joint, test::kTransitionSeconds);
    WARN("joint jerk / input: mean " << off.mean_ratio << " -> " << on.mean_ratio << ", p99 " << off.p99_ratio << " -> "
                                     << on.p99_ratio << ", seams above p99 " << off.seams_above << " -> "
                                     << on.seams_above);
    // Measured (seed 1): mean 3.78 -> 2.11 times the input's, p99 7.47 -> 2.91, seams above the
    // input's p99 0.52 -> 0.35 (the goals, 1.3, 1.5 and 0.05, are not reached).
    CHECK(on.mean_ratio < 2.5);
    CHECK(on.p99_ratio < 3.5);
    CHECK(on.seams_above < 0.4);
    CHECK(on.mean_ratio < 0.7 * off.mean_ratio);
}
