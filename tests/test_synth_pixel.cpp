// The pixel method (Efros-Leung per channel), on real CMU walks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "cancel_support.h"
#include "core/analysis/metrics.h"
#include "core/analysis/novelty.h"
#include "core/io/motion_file.h"
#include "core/synth/pixel.h"
#include "core/synth/settings.h"
#include "core/synth/synthesis.h"
#include "core/texture.h"
#include "support.h"
#include "synth_support.h"

using namespace motex;

namespace {

// CMU 07_05 as BVH: frame 0 is the conversion's T-pose, the 517 walk frames follow.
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

// The pixel method on textures of 07_05's skeleton (pixel reads no skeleton).
Result<MethodOutput> pixel(const std::vector<Texture>& textures, const PixelParams& params, RunControl& control) {
    const std::vector<std::vector<Stride>> no_strides;
    return synthesize_pixel(MethodInput{walk_motion().skeleton, textures, no_strides}, params, control);
}

Result<MethodOutput> pixel(const std::vector<Texture>& textures, const PixelParams& params) {
    RunControl control;
    return pixel(textures, params, control);
}

double max_abs_step(const Eigen::Ref<const Eigen::VectorXd>& column) {
    if (column.size() < 2) return 0.0;
    return (column.tail(column.size() - 1) - column.head(column.size() - 1)).cwiseAbs().maxCoeff();
}

double travel(const TextureMatrix& values, double fps) { return values.col(kForwardSpeed).sum() / fps; }

PixelParams params(std::uint64_t seed, Weighting weighting = Weighting::Correlation) {
    PixelParams p;
    p.seed = seed;
    p.weighting = weighting;
    p.transition = 0.0;  // the search's own choices, copied as they are; transitions are tested on their own
    return p;
}

}  // namespace

TEST_CASE("pixel rejects bad input", "[synth][pixel]") {
    const Texture& t = walk();
    CHECK_FALSE(pixel({}, params(1)).ok());
    PixelParams p = params(1);
    p.neighborhood = 0;
    CHECK_FALSE(pixel({t}, p).ok());
    p = params(1);
    p.epsilon = -0.5;
    CHECK_FALSE(pixel({t}, p).ok());
    p = params(1);
    p.frames = 0;
    CHECK_FALSE(pixel({t}, p).ok());
    p = params(1);
    p.threads = -1;
    CHECK_FALSE(pixel({t}, p).ok());

    Texture short_clip = t;
    short_clip.values = t.values.topRows(20);  // not longer than the neighbourhood of 20
    const Result<MethodOutput> too_short = pixel({short_clip}, params(1));
    REQUIRE_FALSE(too_short.ok());
    CHECK(too_short.error().message.find("expected an input longer than the neighborhood") != std::string::npos);

    Texture fewer_columns = t;
    fewer_columns.values = t.values.leftCols(10);
    const Result<MethodOutput> mismatch = pixel({t, fewer_columns}, params(1));
    REQUIRE_FALSE(mismatch.ok());
    CHECK(mismatch.error().message.find("expected every input to have 97 columns") != std::string::npos);

    Texture with_nan = t;
    with_nan.values(5, 5) = std::nan("");
    CHECK_FALSE(pixel({with_nan}, params(1)).ok());
}

TEST_CASE("keep_top_k keeps the diagonal and the largest weights", "[synth][pixel]") {
    Eigen::MatrixXd w(3, 3);
    w << 1.0, 0.2, 0.7,  //
        0.9, 1.0, 0.3,   //
        0.5, 0.5, 1.0;
    const Eigen::MatrixXd k2 = keep_top_k(w, 2);
    CHECK(k2(0, 0) == 1.0);
    CHECK(k2(0, 1) == 0.0);
    CHECK(k2(0, 2) == 0.7);
    CHECK(k2(1, 0) == 0.9);
    CHECK(k2(2, 0) == 0.5);  // tie with column 1: the lower index wins
    CHECK(k2(2, 1) == 0.0);
    CHECK(keep_top_k(w, 0) == w);
    const Eigen::VectorXd g = gaussian_lag_weights(20);
    CHECK(g[0] == 1.0);
    CHECK(g[19] == Approx(std::exp(-0.5 * 19.0 * 19.0 / 25.0)));
}

TEST_CASE("pixel grows a CMU walk that keeps walking", "[synth][pixel]") {
    const Texture& in = walk();
    REQUIRE(in.frame_count() == 517);
    REQUIRE(in.column_count() == 97);

    for (Weighting weighting : {Weighting::Correlation, Weighting::Physical}) {
        const Result<MethodOutput> out = pixel({in}, params(7, weighting));
        REQUIRE(out.ok());
        const MethodOutput& o = *out;
        INFO((weighting == Weighting::Physical ? "physical" : "correlation") << ": " << o.notes.front());
        REQUIRE(o.values.rows() == 1200);
        REQUIRE(o.values.cols() == 97);
        CHECK(o.values.allFinite());
        CHECK((o.provenance.frame.array() >= 0).all());
        CHECK((o.provenance.frame.array() < 517).all());

        // Not a replay: no stretch of output frames copies consecutive input frames for as
        // long as the shortest stride of this slow walk (its strides last about 1.5 s).
        const int replay = longest_replay_run(o.provenance);
        INFO("longest replay run " << replay << " frames");
        CHECK(replay < static_cast<int>(1.1 * in.fps));
        CHECK(o.seams.size() > 10);
        // Seams from above: a channel that keeps its continuation when it is a pick jumps only
        // where its window no longer matches or the replay guard makes it (after half a second,
        // 60 frames, so at least 1.6 jumps per 100 frames). Measured on 07_05, seeds 1, 5, 7:
        // correlation 3.6-3.9 jumps per channel per 100 frames and a seam (some channel jumps)
        // in 55-58 of 100 frames; physical 13.7-14.7 and 97 of 100 (each channel weighs only
        // its 5 neighbours, so some channel jumps almost every frame). Jumping at every pick
        // (no coherence) was 35-49 per channel per 100 frames for joint.
        const bool physical = weighting == Weighting::Physical;
        const double jumps = test::column_jumps_per_100_frames(o, 20);
        const double seams = 100.0 * static_cast<double>(o.seams.size()) / (o.values.rows() - 20);
        INFO("jumps per channel per 100 frames " << jumps << ", seams per 100 frames " << seams);
        CHECK(jumps > 1.5);
        CHECK(jumps < (physical ? 20.0 : 6.0));
        CHECK(seams < (physical ? 99.0 : 70.0));

        // No frozen pose: at the clip's last frame the best match of the window is that frame
        // again, and copying it over and over froze every channel for the rest of the output
        // (ReplayGuard bans it). A slow channel may hold a value for a few frames (measured up
        // to 10), never for a tenth of a second, and the sources spread over the clip rather
        // than piling up at its end.
        int longest_repeat = 1, at_last_frame = 0;
        for (int c = 0; c < in.column_count(); ++c) {
            if (in.values.col(c).maxCoeff() == in.values.col(c).minCoeff()) continue;  // any copy is the same
            int repeat = 1;
            for (int t = 1; t < o.provenance.frame.rows(); ++t) {
                repeat = o.provenance.frame(t, c) == o.provenance.frame(t - 1, c) ? repeat + 1 : 1;
                longest_repeat = std::max(longest_repeat, repeat);
            }
            at_last_frame += static_cast<int>((o.provenance.frame.col(c).array() == in.frame_count() - 1).count());
        }
        CHECK(longest_repeat < static_cast<int>(0.1 * in.fps));
        CHECK(at_last_frame < static_cast<int>(0.01 * o.provenance.frame.size()));

        // Continuity: a channel that jumps to another input place lands where the window
        // matched, within the match tolerance, not anywhere in its range. The tolerance is a
        // fraction of the channel's spread across strides (a knee's same-phase angle varies by
        // a few degrees from stride to stride of this walk), which is several times the
        // largest single step at 120 fps (0.4-7.6 degrees): measured worst 5.5x (correlation)
        // and 6.7x (physical); 8x is the bound, a jump across the range would be 10-20x.
        double worst_ratio = 0.0;
        for (int c = 0; c < in.column_count(); ++c) {
            if (!in.columns[c].is_angle) continue;
            const double in_step = max_abs_step(in.values.col(c));
            const double out_step = max_abs_step(o.values.col(c));
            worst_ratio = std::max(worst_ratio, out_step / std::max(in_step, 1e-9));
        }
        INFO("worst angle step ratio output/input " << worst_ratio);
        CHECK(worst_ratio < 8.0);

        // The root keeps walking: forward travel ~ input speed x output duration.
        const double in_speed = travel(in.values, in.fps) / (in.frame_count() / in.fps);
        const double expected = in_speed * (o.values.rows() / in.fps);
        const double got = travel(o.values, in.fps);
        INFO("travel " << got << " expected " << expected);
        CHECK(got == Approx(expected).epsilon(0.3));
    }
}

TEST_CASE("pixel is deterministic for a seed", "[synth][pixel]") {
    const Texture& in = walk();
    PixelParams p = params(3);
    p.frames = 400;
    const MethodOutput a = *pixel({in}, p);
    const MethodOutput b = *pixel({in}, p);
    CHECK(a.values == b.values);
    CHECK(a.provenance.frame == b.provenance.frame);
    p.seed = 4;
    const MethodOutput c = *pixel({in}, p);
    CHECK(a.values != c.values);
}

TEST_CASE("pixel fast path makes the brute-force scan's choices", "[synth][pixel]") {
    // A short neighbourhood and run limit keep the brute-force scan quick while making the
    // walk jump several times inside the compared stretch.
    const Texture& in = walk();
    for (Weighting weighting : {Weighting::Physical, Weighting::Correlation}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            PixelParams p = params(seed, weighting);
            p.frames = weighting == Weighting::Physical ? 160 : 70;
            p.neighborhood = 8;
            p.max_run = 12;
            const MethodOutput fast = *pixel({in}, p);
            p.brute_force = true;
            const MethodOutput slow = *pixel({in}, p);
            INFO("seed " << seed << (weighting == Weighting::Physical ? " physical" : " correlation"));
            CHECK(fast.provenance.frame == slow.provenance.frame);
            CHECK(fast.provenance.clip == slow.provenance.clip);
            CHECK(fast.values == slow.values);
            CHECK(fast.seams == slow.seams);
            CHECK(fast.seams.size() >= 3);
        }
    }
}

TEST_CASE("pixel fast path makes the brute-force scan's choices over several clips", "[synth][pixel]") {
    // The second clip repeats frames 40-340 of the first: every window there has an exact twin
    // (distance 0 ties across clips), and neither clip's candidates fill whole blocks.
    const Texture& in = walk();
    Texture part = in;
    part.values = in.values.middleRows(40, 301);
    PixelParams p = params(4);
    p.frames = 90;
    p.neighborhood = 8;
    p.max_run = 12;
    const MethodOutput fast = *pixel({in, part}, p);
    p.brute_force = true;
    const MethodOutput slow = *pixel({in, part}, p);
    CHECK(fast.provenance.frame == slow.provenance.frame);
    CHECK(fast.provenance.clip == slow.provenance.clip);
    CHECK(fast.values == slow.values);
    CHECK(fast.seams == slow.seams);
    CHECK((fast.provenance.clip.array() == 1).count() > 0);
}

TEST_CASE("pixel draws from several clips of one skeleton", "[synth][pixel]") {
    const std::string asf = test::mocap("cmu-amc/mocapPlayer/07-walk.asf");
    std::vector<Texture> clips;
    for (const char* name : {"07_01-walk.amc", "07_04-walk.amc", "07_05-walk.amc"}) {
        LoadOptions options;
        options.asf = asf;
        const Result<Motion> m = load_motion(test::mocap(std::string("cmu-amc/mocapPlayer/") + name), options);
        REQUIRE(m.ok());
        clips.push_back(make_texture(*m));
    }
    PixelParams p = params(11);
    p.frames = 900;
    const Result<MethodOutput> out = pixel(clips, p);
    REQUIRE(out.ok());
    std::vector<int> used(clips.size(), 0);
    for (Eigen::Index i = 0; i < out->provenance.clip.size(); ++i) ++used[out->provenance.clip.data()[i]];
    INFO("samples per clip " << used[0] << " " << used[1] << " " << used[2]);
    CHECK(std::count_if(used.begin(), used.end(), [](int u) { return u > 0; }) >= 2);
    CHECK(out->values.allFinite());
}

TEST_CASE("pixel fast path gives the same output on one thread and on several", "[synth][pixel]") {
    // The distances are split by candidate rows over the threads; the choices are checked
    // exactly, so the thread count must not change a single sample. 3 threads also puts a
    // part boundary inside the candidate list where 2 would not.
    const Texture& in = walk();
    for (Weighting weighting : {Weighting::Correlation, Weighting::Physical}) {
        PixelParams p = params(5, weighting);
        p.frames = 300;
        p.threads = 1;
        const MethodOutput one = *pixel({in}, p);
        for (int threads : {2, 3}) {
            p.threads = threads;
            const MethodOutput many = *pixel({in}, p);
            INFO(threads << " threads, " << (weighting == Weighting::Physical ? "physical" : "correlation"));
            CHECK(many.provenance.frame == one.provenance.frame);
            CHECK(many.provenance.clip == one.provenance.clip);
            CHECK(many.values == one.values);
            CHECK(many.seams == one.seams);
        }
        CHECK(one.seams.size() > 5);
    }
}

TEST_CASE("pixel returns within 20 ms of a cancel", "[synth][pixel][cancel]") {
    // Runs of 20000 frames (seconds of work) on a thread, cancelled from here in the middle:
    // each sees the cancel at its next output frame. (At the longest output, 200000 frames,
    // most of the latency is giving back the output's 155 MB, not the check: about 2 ms here,
    // 120 to 170 ms under AddressSanitizer.)
    PixelParams p = params(1);
    p.frames = 20000;
    const auto run = [&](RunControl& control) { return pixel({walk()}, p, control); };
    const double best_ms = test::best_cancel_latency_ms(run, 0.01, 3, [](const test::CancelledRun& attempt) {
        CHECK_FALSE(attempt.finished_first);
        CHECK(attempt.cancelled);
        WARN("pixel (fast path) returned " << attempt.latency_ms << " ms after the cancel, at progress "
                                           << attempt.progress_at_cancel);
    });
    CHECK(best_ms < test::kCancelBoundMs);
}

TEST_CASE("pixel's transitions smooth the jumps of its channels", "[synth][pixel][transition]") {
    const test::JerkFigures off = test::walk_jerk(walk_motion(), Method::Pixel, 0.0);
    const test::JerkFigures on = test::walk_jerk(walk_motion(), Method::Pixel, test::kTransitionSeconds);
    WARN("pixel jerk / input: mean " << off.mean_ratio << " -> " << on.mean_ratio << ", p99 " << off.p99_ratio << " -> "
                                     << on.p99_ratio << ", seams above p99 " << off.seams_above << " -> "
                                     << on.seams_above);
    // Measured (seed 1): p99 6.45 -> 4.39 times the input's, mean 3.88 -> 4.45, seams above the
    // input's p99 0.56 -> 0.59. The transitions remove the jumps (the p99), not the mean: every
    // channel's own jerk is within 1.0-1.3 times the input's with them, but channels of one
    // joint copied from different frames no longer cancel each other's motion as in the input,
    // so the jerk grows along the chains (1.2x at the hips, 8x at the feet).
    CHECK(on.p99_ratio < 0.9 * off.p99_ratio);
    CHECK(on.mean_ratio < 5.0);
}
