// Quality metrics (core/analysis/metrics.h): foot skate, jerk, coverage, novelty, strides and
// their JSON, on the real walks and the generated walk, with injected slides and jumps.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/analysis/metrics.h"
#include "core/analysis/metrics_json.h"
#include "core/analysis/novelty.h"
#include "core/io/motion_file.h"
#include "core/percentile.h"
#include "core/synth/patch.h"
#include "support.h"

using namespace motex;

namespace {

const char* const kAsf07 = "cmu-amc/mocapPlayer/07-walk.asf";

Motion load(const std::string& path, const std::string& asf = "") {
    LoadOptions options;
    if (!asf.empty()) options.asf = test::mocap(asf);
    Result<Motion> m = load_motion(path.rfind('/', 0) == 0 ? path : test::mocap(path), options);
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

// The 2008 cgspeed conversions start with a synthetic T-pose frame (mocap README, Traps).
Motion without_first_frame(Motion m) {
    m.frames = FrameImage(m.frames.bottomRows(m.frames.rows() - 1));
    return m;
}

Motion generated_walk() { return load(std::string(MOTEX_SOURCE_DIR) + "/assets/walk.bvh"); }

FootSkate skate_of(const Motion& m) {
    const Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    return measure_foot_skate(m, forward_kinematics(m), *feet);
}

// Adds metres_per_s * (seconds so far, counting only frames where `during` is true) to the
// root's X position: the whole character drifts, so a planted foot slides.
Motion with_root_drift(Motion m, double metres_per_s, const std::vector<bool>& during = {}) {
    const int x = m.column_of(0, ChannelType::Xposition);
    REQUIRE(x >= 0);
    double shift = 0.0;
    for (int t = 0; t < m.frame_count(); ++t) {
        if (during.empty() || during[size_t(t)]) shift += metres_per_s / m.fps / m.unit.metres_per_unit;
        m.frames(t, x) += shift;
    }
    return m;
}

// A one-joint motion (metres, `fps`) whose joint follows x = (t / fps)^3: its third
// difference times fps^3 is exactly 6 m/s^3 at every window.
Motion cubic_point(int frames, double fps) {
    Motion m;
    Joint j;
    j.name = "point";
    j.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    m.skeleton.joints.push_back(j);
    m.skeleton.assign_columns();
    m.fps = fps;
    m.unit = LengthUnit::metres();
    m.frames = FrameImage::Zero(frames, 3);
    for (int t = 0; t < frames; ++t) m.frames(t, 0) = std::pow(t / fps, 3.0);
    return m;
}

// Two feet as free points (metres, Y up, `fps`): LeftFoot and RightFoot carry position channels,
// each with a toe at the same place. The right foot stands at the origin on the floor; the
// left one is at `left_height` and moves along X by left_x[t].
Motion two_point_feet(const std::vector<double>& left_x, double left_height, double fps) {
    Motion m;
    Joint root;
    root.name = "Hips";
    m.skeleton.joints.push_back(root);
    for (const char* side : {"Left", "Right"}) {
        Joint foot;
        foot.name = std::string(side) + "Foot";
        foot.parent = 0;
        foot.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
        m.skeleton.joints.push_back(foot);
        Joint toe;
        toe.name = std::string(side) + "ToeBase";
        toe.parent = static_cast<int>(m.skeleton.joints.size()) - 1;
        m.skeleton.joints.push_back(toe);
    }
    m.skeleton.assign_columns();
    m.fps = fps;
    m.unit = LengthUnit::metres();
    m.up_axis = UpAxis::Y;
    m.frames = FrameImage::Zero(Eigen::Index(left_x.size()), 6);
    for (size_t t = 0; t < left_x.size(); ++t) {
        m.frames(Eigen::Index(t), 0) = left_x[t];
        m.frames(Eigen::Index(t), 1) = left_height;
        m.frames(Eigen::Index(t), 3) = 0.3;  // the right foot stands 30 cm to the side
    }
    return m;
}

// x of a foot sliding at `speed` m/s for `frames` frames.
std::vector<double> sliding_x(int frames, double speed, double fps) {
    std::vector<double> x(static_cast<size_t>(frames));
    for (int t = 0; t < frames; ++t) x[size_t(t)] = speed * t / fps;
    return x;
}

}  // namespace

TEST_CASE("percentile: a value of the data at rank round(p (n - 1))", "[metrics]") {
    CHECK(percentile({}, 0.5) == 0.0);
    CHECK(percentile({7.0}, 0.99) == 7.0);
    const std::vector<double> five{5.0, 1.0, 4.0, 2.0, 3.0};
    CHECK(percentile(five, 0.0) == 1.0);
    CHECK(percentile(five, 0.5) == 3.0);
    CHECK(percentile(five, 1.0) == 5.0);
    CHECK(percentile(five, 0.37) == 2.0);  // rank 1.48 rounds to 1
    CHECK(percentile(five, 0.38) == 3.0);  // rank 1.52 rounds to 2
    CHECK(percentile(five, -1.0) == 1.0);  // clamped, not an index below the first
    CHECK(percentile(five, 2.0) == 5.0);
    std::vector<double> hundred(100);
    for (int i = 0; i < 100; ++i) hundred[static_cast<std::size_t>(99 - i)] = i + 1.0;  // 100 .. 1
    CHECK(percentile(hundred, 0.95) == 95.0);                                           // rank 94.05
    CHECK(percentile(hundred, 0.99) == 99.0);                                           // rank 98.01
    std::vector<double> scratch = hundred;
    CHECK(percentile_in_place(scratch, 0.5) == 51.0);  // rank 49.5 rounds up
}

TEST_CASE("metrics: invalid input", "[metrics]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    const Feet feet = find_feet(walk.skeleton).value();
    const PoseTrack poses = forward_kinematics(walk);

    SECTION("foot skate of too short, unit-less or foot-less motions is zero") {
        Motion one = walk;
        one.frames = FrameImage(walk.frames.topRows(1));
        CHECK(measure_foot_skate(one, poses, feet).ratio == 0.0);
        CHECK(measure_foot_skate(walk, PoseTrack(), feet).skating_frames == 0);
        Motion no_unit = with_root_drift(walk, 2.0);
        const PoseTrack drift_poses = forward_kinematics(no_unit);
        REQUIRE(measure_foot_skate(no_unit, drift_poses, feet).ratio > 0.3);
        no_unit.unit.metres_per_unit = 0.0;
        CHECK(measure_foot_skate(no_unit, drift_poses, feet).ratio == 0.0);
        Feet none;  // no joints named
        CHECK(measure_foot_skate(walk, drift_poses, none).sliding_mm == 0.0);
        Feet out_of_range = feet;
        out_of_range.left = {999, 1000, -1, -1};
        const FootSkate half = measure_foot_skate(walk, poses, out_of_range);
        CHECK(half.left_sliding_mm == 0.0);
        CHECK(half.right_sliding_mm > 0.0);
    }
    SECTION("jerk needs four frames and a positive rate and unit") {
        const Motion m = cubic_point(3, 10.0);
        CHECK(measure_jerk(forward_kinematics(m), 10.0, 1.0).per_frame.empty());
        const PoseTrack p = forward_kinematics(cubic_point(10, 10.0));
        CHECK(measure_jerk(p, 0.0, 1.0).mean_m_s3 == 0.0);
        CHECK(measure_jerk(p, 10.0, -1.0).per_frame.empty());
        CHECK(measure_jerk(p, NAN, 1.0).per_frame.empty());
        const std::vector<SeamJerk> s = seam_jerks(measure_jerk(p, 10.0, 1.0), {-50, 1000}, 1.0);
        REQUIRE(s.size() == 2);
        CHECK(s[0].jerk_m_s3 == 0.0);
        CHECK(s[1].jerk_m_s3 == 0.0);
        CHECK(seam_jerks(measure_jerk(p, 10.0, 1.0), {4}, 0.0)[0].ratio == 0.0);
    }
    SECTION("coverage rejects what it cannot compare") {
        const Texture t = make_texture(walk);
        CHECK_FALSE(measure_coverage(t, {}).ok());
        const Texture bandai = make_texture(load("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"));
        const Result<Coverage> other_skeleton = measure_coverage(t, {bandai});
        REQUIRE_FALSE(other_skeleton.ok());
        CHECK(other_skeleton.error().message.rfind("expected input 1 to have the output's", 0) == 0);
        CoverageParams zero;
        zero.window_frames = 0;
        CHECK_FALSE(measure_coverage(t, {t}, zero).ok());
        CoverageParams negative;
        negative.close_fraction = -1.0;
        CHECK_FALSE(measure_coverage(t, {t}, negative).ok());
        Texture short_out = t;
        short_out.values = t.values.topRows(29);
        const Result<Coverage> too_short = measure_coverage(short_out, {t});
        REQUIRE_FALSE(too_short.ok());
        CHECK(too_short.error().message == "expected an output of at least 30 frames for coverage, got 29");
        Texture nan = t;
        nan.values(5, 5) = NAN;
        CHECK_FALSE(measure_coverage(t, {nan}).ok());
        CHECK_FALSE(measure_coverage(nan, {t}).ok());
        // An input shorter than the window is no error: it has no windows to cover.
        const Result<Coverage> tiny = measure_coverage(t, {t, short_out});
        REQUIRE(tiny.ok());
        CHECK(tiny->per_input == std::vector<double>{1.0, 0.0});
        CHECK(tiny->windows == walk.frame_count() - 29);
    }
    SECTION("compute_metrics reports what it could not measure") {
        Motion broken = walk;
        broken.frames(3, 3) = NAN;
        const MotionMetrics b = compute_metrics(broken);
        CHECK(b.notes.size() == 1);
        CHECK_FALSE(b.skate.has_value());
        const MotionMetrics point = compute_metrics(cubic_point(40, 30.0));
        CHECK_FALSE(point.skate.has_value());
        CHECK(point.strides.touchdown.count == 0);
        REQUIRE_FALSE(point.notes.empty());
        CHECK(point.notes[0].find("no foot skate") == 0);
        CHECK(point.jerk.mean_m_s3 == Approx(6.0));
        MetricsOptions with_null;
        with_null.inputs = {nullptr, &broken};
        const MotionMetrics n = compute_metrics(walk, with_null);
        CHECK_FALSE(n.coverage.has_value());
        CHECK(n.reference_p99_m_s3 == 0.0);
        CHECK(n.notes.size() == 1);
    }
}

TEST_CASE("foot skate of real and generated walks", "[metrics][real]") {
    const FootSkate bvh = skate_of(without_first_frame(load("cmu-bvh/motion-viewer/07_05.bvh")));
    const FootSkate amc = skate_of(load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07));
    const FootSkate cmu12 = skate_of(without_first_frame(load("cmu-bvh/pybvh/cmu_12_01_walk.bvh")));
    const FootSkate bandai = skate_of(load("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"));
    const FootSkate generated = skate_of(generated_walk());

    // GMD's ratio counts the toe wherever it is low and fast, swing included: a real walk's toe
    // leaves and meets the floor at speed, and CMU 12_01's and Bandai's toes barely clear 5 cm
    // (measured: 0.041, 0.255, 0.294). Nearly all of it is swing-foot drag (the other foot stands).
    CHECK(bvh.ratio == Approx(0.041).margin(0.005));
    CHECK(cmu12.ratio == Approx(0.255).margin(0.01));
    CHECK(bandai.ratio == Approx(0.294).margin(0.01));
    CHECK(bvh.swing_drag_ratio <= bvh.ratio);
    CHECK(bandai.swing_drag_ratio == Approx(bandai.ratio).margin(0.02));
    // The refined variant: planted feet of real captures do not slide faster than 0.5 m/s for long.
    CHECK(bvh.refined_ratio < 0.02);
    CHECK(cmu12.refined_ratio < 0.04);
    CHECK(bandai.refined_ratio < 0.02);
    // The generator plants its feet exactly; its toe swings below 5 cm: GMD counts it, the refined
    // variant calls it stepping.
    CHECK(generated.refined_ratio == 0.0);
    CHECK(generated.refined_skating_frames == 0);
    CHECK(generated.ratio > 0.0);

    // The same take as BVH and ASF/AMC: the feet are the same bones (BVH offsets = ASF vectors).
    CHECK(amc.ratio == Approx(bvh.ratio).margin(0.002));
    CHECK(amc.refined_ratio == Approx(bvh.refined_ratio).margin(0.002));
    CHECK(amc.sliding_mm == Approx(bvh.sliding_mm).epsilon(0.01));

    // Weighted sliding per frame (measured: 0.27, 0.87, 11.5 at 30 fps, 0.94 mm).
    CHECK(bvh.sliding_mm == Approx(0.268).margin(0.02));
    CHECK(cmu12.sliding_mm == Approx(0.866).margin(0.05));
    CHECK(bandai.sliding_mm == Approx(11.48).margin(0.5));
    CHECK(generated.sliding_mm == Approx(0.942).margin(0.05));
    CHECK(bvh.sliding_mm == Approx(bvh.left_sliding_mm + bvh.right_sliding_mm));
}

TEST_CASE("GMD foot skate on constructed feet: both frames under 5 cm, faster than 0.5 m/s now and over 0.25 s",
          "[metrics]") {
    constexpr int kFrames = 101;  // 100 steps
    SECTION("a foot sliding at 0.6 m/s at 3 cm skates but for GMD's zero-padded ends") {
        // At 20 fps the average spans 5 steps; the first and last two see zeros beyond the ends
        // (0.6 x 3/5 and x 4/5, both under 0.5): 96 of 100 steps.
        const FootSkate s = skate_of(two_point_feet(sliding_x(kFrames, 0.6, 20.0), 0.03, 20.0));
        CHECK(s.skating_frames == 96);
        CHECK(s.ratio == Approx(0.96));
        CHECK(s.left_ratio == Approx(0.96));
        CHECK(s.right_ratio == 0.0);
        // The right foot stands: all of it is the swing-foot drag.
        CHECK(s.swing_drag_ratio == Approx(0.96));
        CHECK(s.swing_drag_frames == 96);
    }
    SECTION("slower than 0.5 m/s, or 6 cm up, is no skate") {
        CHECK(skate_of(two_point_feet(sliding_x(kFrames, 0.4, 20.0), 0.03, 20.0)).ratio == 0.0);
        CHECK(skate_of(two_point_feet(sliding_x(kFrames, 0.6, 20.0), 0.06, 20.0)).ratio == 0.0);
        CHECK(skate_of(two_point_feet(sliding_x(kFrames, 0.6, 20.0), 0.06, 20.0)).swing_drag_ratio == 0.0);
    }
    SECTION("a two-step spike skates only when its 5-step average beats 0.5 m/s (2 v / 5 > 0.5)") {
        const auto spike = [&](double speed, double fps) {
            std::vector<double> x(size_t(kFrames), 0.0);
            for (int t = 51; t < kFrames; ++t) x[size_t(t)] = speed / fps * std::min(t - 50, 2);
            return skate_of(two_point_feet(x, 0.03, fps));
        };
        CHECK(spike(1.0, 20.0).skating_frames == 0);  // 0.4 m/s on average
        CHECK(spike(2.0, 20.0).skating_frames == 2);  // 0.8 m/s: the two fast steps, not their neighbours
        CHECK(spike(2.0, 20.0).ratio == Approx(0.02));
        // At 30 fps the 0.25 s are 7 steps: 2 v / 7 must beat 0.5.
        CHECK(gmd_average_window_frames(0.25, 30.0) == 7);
        CHECK(spike(1.6, 30.0).skating_frames == 0);
        CHECK(spike(2.0, 30.0).skating_frames == 2);
    }
    SECTION("the other foot moving faster than 0.3 m/s is no swing-foot drag") {
        Motion both = two_point_feet(sliding_x(kFrames, 0.6, 20.0), 0.03, 20.0);
        for (int t = 0; t < kFrames; ++t) both.frames(t, 5) = 0.4 * t / 20.0;  // the right foot walks off along Z
        const FootSkate s = skate_of(both);
        CHECK(s.ratio == Approx(0.96));
        CHECK(s.swing_drag_ratio == 0.0);
    }
    SECTION("metres and seconds whatever the unit and frame rate") {
        CHECK(gmd_average_window_frames(0.25, 20.0) == 5);
        CHECK(gmd_average_window_frames(0.25, 120.0) == 31);  // 30 steps, rounded to the odd 31
        CHECK(gmd_average_window_frames(0.0, 120.0) == 1);
        for (double fps : {30.0, 120.0}) {
            const int frames = static_cast<int>(5.0 * fps) + 1;  // 5 s
            Motion m = two_point_feet(sliding_x(frames, 0.6, fps), 0.03, fps);
            const FootSkate metres = skate_of(m);
            // At each end, the steps whose zero-padded average 0.6 n / W (n steps of the window
            // inside) is not above 0.5: 2 of W = 7 at 30 fps (n <= 5), 10 of W = 31 at 120 fps (n <= 25).
            CHECK(metres.skating_frames == (fps == 30.0 ? 150 - 2 * 2 : 600 - 2 * 10));
            m.frames *= 100.0;
            m.unit = LengthUnit::centimetres();
            const FootSkate centimetres = skate_of(m);
            CHECK(centimetres.skating_frames == metres.skating_frames);
            CHECK(centimetres.swing_drag_frames == metres.swing_drag_frames);
        }
    }
}

TEST_CASE("GMD foot skate of a real walk at 120 fps and every 4th frame (30 fps) agree", "[metrics][real]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    Motion slow = walk;
    const Eigen::Index rows = (walk.frames.rows() + 3) / 4;
    slow.frames = FrameImage(rows, walk.frames.cols());
    for (Eigen::Index r = 0; r < rows; ++r) slow.frames.row(r) = walk.frames.row(4 * r);
    slow.fps = walk.fps / 4.0;
    const FootSkate fast = skate_of(walk), sampled = skate_of(slow);
    std::printf("07_05 GMD skate: 120 fps %.4f, 30 fps %.4f; swing drag %.4f, %.4f\n", fast.ratio, sampled.ratio,
                fast.swing_drag_ratio, sampled.swing_drag_ratio);
    CHECK(sampled.ratio == Approx(fast.ratio).margin(0.02));
    CHECK(sampled.swing_drag_ratio == Approx(fast.swing_drag_ratio).margin(0.02));
}

TEST_CASE("injected foot slide raises skate ratio and sliding", "[metrics][real]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    const FootSkate clean = skate_of(walk);
    double previous = clean.sliding_mm;
    for (double v : {0.5, 1.0, 2.0}) {
        const FootSkate s = skate_of(with_root_drift(walk, v));
        CHECK(s.sliding_mm > previous + 0.5 * v);  // grows with the slide
        previous = s.sliding_mm;
    }
    const FootSkate drift = skate_of(with_root_drift(walk, 1.0));
    CHECK(drift.ratio > 0.5);
    CHECK(drift.ratio > clean.ratio + 0.4);

    SECTION("a slide during the right foot's stance only shows on the right foot") {
        const Feet feet = find_feet(walk.skeleton).value();
        const FootContacts contacts = detect_contacts(walk, forward_kinematics(walk), feet);
        const FootSkate stance = skate_of(with_root_drift(walk, 1.0, contacts.right));
        std::printf("stance drift: right %.3f left %.3f\n", stance.right_ratio, stance.left_ratio);
        CHECK(stance.right_ratio > 0.2);
        CHECK(stance.right_ratio > stance.left_ratio + 0.2);
        CHECK(stance.right_sliding_mm > 3.0 * clean.right_sliding_mm);
    }
}

TEST_CASE("jerk: exact on a cubic, seams found where the jump is", "[metrics][real]") {
    SECTION("x = t^3 has jerk 6 m/s^3 everywhere, in any unit") {
        Motion cubic = cubic_point(20, 30.0);
        const Jerk j = measure_jerk(forward_kinematics(cubic), cubic.fps, 1.0);
        REQUIRE(j.per_frame.size() == 17);
        for (double v : j.per_frame) CHECK(v == Approx(6.0).epsilon(1e-6));
        CHECK(j.p99_m_s3 == Approx(6.0).epsilon(1e-6));
        cubic.frames *= 100.0;  // centimetres
        CHECK(measure_jerk(forward_kinematics(cubic), cubic.fps, 0.01).mean_m_s3 == Approx(6.0).epsilon(1e-6));
    }
    SECTION("a one-frame jump at frame k stands far above the input's p99 only at k") {
        const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
        const Jerk clean = measure_jerk(forward_kinematics(walk), walk.fps, walk.unit.metres_per_unit);
        Motion jumped = walk;
        const int x = walk.column_of(0, ChannelType::Xposition), k = 200;
        jumped.frames.col(x).tail(walk.frame_count() - k).array() += 0.05 / walk.unit.metres_per_unit;  // 5 cm
        MetricsOptions options;
        options.inputs = {&walk};
        options.seam_frames = {k, 100, 350};
        const MotionMetrics m = compute_metrics(jumped, options);
        CHECK(m.reference_p99_m_s3 == Approx(clean.p99_m_s3));
        REQUIRE(m.seams.size() == 3);
        CHECK(m.seams[0].frame == k);
        CHECK(m.seams[0].ratio > 5.0);
        // Elsewhere the clip is untouched: the windows there are the input's own.
        CHECK(m.seams[1].ratio < 1.0);
        CHECK(m.seams[2].ratio < 1.0);
        CHECK(m.seams[1].jerk_m_s3 == Approx(seam_jerks(clean, {100}, 1.0)[0].jerk_m_s3));
        for (size_t t = 0; t < clean.per_frame.size(); ++t)
            if (int(t) < k - 3 || int(t) > k) CHECK(m.jerk.per_frame[t] == Approx(clean.per_frame[t]).epsilon(1e-9));
    }
}

TEST_CASE("coverage: itself, a synthesized walk, and unrelated clips", "[metrics][real]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    const Texture input = make_texture(walk);

    const Result<Coverage> self = measure_coverage(input, {input});
    REQUIRE(self.ok());
    CHECK(self->ratio == 1.0);
    CHECK(self->windows == walk.frame_count() - 29);
    CHECK(self->median_distance == Approx(0.0).margin(1e-9));

    // The input's second half as output: its own windows are exact, most of the first half is not.
    Texture half = input;
    const int h = walk.frame_count() / 2;
    half.values = input.values.bottomRows(walk.frame_count() - h);
    const Result<Coverage> second = measure_coverage(half, {input});
    REQUIRE(second.ok());
    const double second_half_windows = double(walk.frame_count() - h - 29) / self->windows;
    CHECK(second->ratio >= second_half_windows);
    CHECK(second->ratio < 0.9);

    for (const auto& [amc, asf] :
         {std::pair{"cmu-amc/mocapPlayer/09_06-run.amc", "cmu-amc/mocapPlayer/09-run.asf"},
          std::pair{"cmu-amc/mocapPlayer/131_04-dance.amc", "cmu-amc/mocapPlayer/131-dance.asf"}}) {
        const Result<Coverage> other = measure_coverage(make_texture(load(amc, asf)), {input});
        REQUIRE(other.ok());
        CHECK(other->ratio < 0.02);
        CHECK(other->median_distance > 1.0);  // farther than two random frames of the walk
    }
}

TEST_CASE("coverage equals the brute-force window search", "[metrics]") {
    // Small random textures (seeded) of 3 plain columns, window 5.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    auto random_texture = [&](int frames) {
        Texture t;
        t.values = TextureMatrix::NullaryExpr(frames, 3, [&] { return normal(rng); });
        t.columns.assign(3, TextureColumn{});
        return t;
    };
    const std::vector<Texture> inputs = {random_texture(50), random_texture(12)};
    const Texture output = random_texture(40);
    const int n = 5;
    const Eigen::RowVectorXd w = texture_column_weights(inputs);
    Eigen::RowVectorXd mean = (inputs[0].values.colwise().sum() + inputs[1].values.colwise().sum()) / 62.0;
    double variance = 0.0;
    for (const Texture& t : inputs)
        variance += ((t.values.rowwise() - mean).array().rowwise() * w.array()).square().sum();
    const double two_s = 2.0 * variance / 62.0;
    std::vector<double> best;  // per input window, min over output windows of d / 2S
    for (const Texture& t : inputs)
        for (int i = 0; i + n <= t.frame_count(); ++i) {
            double m = INFINITY;
            for (int j = 0; j + n <= output.frame_count(); ++j) {
                double d = 0.0;
                for (int k = 0; k < n; ++k)
                    d += ((t.values.row(i + k) - output.values.row(j + k)).array() * w.array()).square().sum();
                m = std::min(m, d / n / two_s);
            }
            best.push_back(m);
        }
    std::vector<double> sorted = best;
    std::sort(sorted.begin(), sorted.end());
    const size_t k = 20;
    CoverageParams params;
    params.window_frames = n;
    params.close_fraction = 0.5 * (sorted[k - 1] + sorted[k]);  // between the 20th and 21st closest
    const Result<Coverage> c = measure_coverage(output, inputs, params);
    REQUIRE(c.ok());
    CHECK(c->windows == int(best.size()));
    CHECK(c->windows == 46 + 8);
    CHECK(c->ratio == Approx(double(k) / double(best.size())));
    CHECK(c->median_distance == Approx(sorted[size_t(0.5 * double(sorted.size() - 1) + 0.5)]).epsilon(1e-9));
    CHECK(c->threshold == Approx(params.close_fraction * two_s));
}

TEST_CASE("compute_metrics of a patch-synthesized walk", "[metrics][real]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    PatchParams settings;
    settings.frames = 1200;
    settings.seed = 3;
    const std::vector<Texture> textures = {make_texture(walk)};
    const std::vector<std::vector<Stride>> no_strides;
    RunControl control;
    Result<MethodOutput> out = synthesize_patch(MethodInput{walk.skeleton, textures, no_strides}, settings, control);
    REQUIRE(out.ok());
    Texture texture = make_texture(walk);
    texture.values = out->values;
    const Motion synthesized = make_motion(texture, walk);

    MetricsOptions options;
    options.inputs = {&walk};
    options.provenance = &out->provenance;
    options.seam_frames = out->seams;
    const MotionMetrics m = compute_metrics(synthesized, options);
    std::printf("compute_metrics of a %d-frame output (%d columns) against a %d-frame input: %.1f ms\n", m.frames,
                int(texture.values.cols()), walk.frame_count(), m.elapsed_ms);
    CHECK(m.notes.empty());
    CHECK(m.frames == 1200);
    CHECK(m.elapsed_ms < 10000.0);

    REQUIRE(m.novelty.has_value());
    CHECK(m.novelty->longest_run_frames == longest_replay_run(out->provenance));
    CHECK(m.novelty->longest_run_frames <= settings.overlap + settings.patch_frames);
    CHECK(m.novelty->longest_run_frames >= settings.patch_frames - settings.overlap);
    CHECK(m.novelty->longest_run_s == Approx(m.novelty->longest_run_frames / 120.0));

    // Pieces of the one input, sewn: most of it is reproduced, none is invented far away.
    REQUIRE(m.coverage.has_value());
    CHECK(m.coverage->ratio > 0.8);
    CHECK(m.seams.size() == out->seams.size());
    REQUIRE(m.skate.has_value());
    CHECK(m.skate->refined_ratio < 0.05);
    CHECK(m.skate->ratio < 0.041 + 0.03);  // GMD: the input's 0.041 and a little at the seams
    CHECK(m.strides.touchdown.count >= 5);
    std::printf("patch output strides: %d touchdown strides of %.3f s, autocorrelation %.3f s\n",
                m.strides.touchdown.count, m.strides.touchdown.mean_seconds, m.strides.autocorrelation.seconds);
    CHECK(m.strides.autocorrelation.seconds == Approx(1.57).margin(0.1));
}

TEST_CASE("strides of the real walks", "[metrics][real]") {
    const MotionMetrics bandai = compute_metrics(load("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"));
    CHECK(bandai.strides.touchdown.count == 7);
    CHECK(bandai.strides.touchdown.mean_seconds == Approx(1.10).margin(0.03));
    CHECK(bandai.strides.touchdown.mean_length_m == Approx(1.34).margin(0.05));
    REQUIRE(bandai.strides.autocorrelation.found);
    CHECK(bandai.strides.autocorrelation.seconds == Approx(1.10).margin(0.03));
    const MotionMetrics cmu07 = compute_metrics(without_first_frame(load("cmu-bvh/motion-viewer/07_05.bvh")));
    CHECK(cmu07.strides.touchdown.count == 2);
    CHECK(cmu07.strides.autocorrelation.seconds == Approx(1.57).margin(0.03));
}

TEST_CASE("metrics JSON has the keys with units", "[metrics][json]") {
    const Motion walk = load("cmu-amc/mocapPlayer/07_05-walk.amc", kAsf07);
    MetricsOptions options;
    options.inputs = {&walk};
    options.seam_frames = {100};
    const MotionMetrics m = compute_metrics(walk, options);
    const nlohmann::json j = metrics_json(m);
    REQUIRE(j.contains("foot_skate"));
    CHECK(j["foot_skate"]["foot_skate_ratio"].get<double>() == m.skate->ratio);
    CHECK(j["foot_skate"]["foot_sliding_mm"].get<double>() == m.skate->sliding_mm);
    CHECK(j["jerk"]["mean_jerk_m_s3"].get<double>() == m.jerk.mean_m_s3);
    CHECK(j["jerk"]["p99_jerk_m_s3"].get<double>() == m.jerk.p99_m_s3);
    CHECK(j["jerk"].contains("per_frame") == false);
    CHECK(j["seams"][0]["frame"] == 100);
    CHECK(j["seams"][0]["ratio_to_reference_p99"].get<double>() == m.seams[0].ratio);
    CHECK(j["coverage"]["coverage_ratio"].get<double>() == 1.0);
    CHECK(j["novelty"].is_null());
    CHECK(j["strides"]["touchdown"]["mean_period_s"].get<double>() == m.strides.touchdown.mean_seconds);
    CHECK(j["strides"]["touchdown"]["mean_length_m"].get<double>() == m.strides.touchdown.mean_length_m);
    CHECK(j["strides"]["autocorrelation"]["period_s"].get<double>() == m.strides.autocorrelation.seconds);
    CHECK(j["duration_s"].get<double>() == Approx(4.3));
    CHECK(j["notes"].empty());
    const Novelty nov{150, 1.25};
    CHECK(metrics_json(nov) == nlohmann::json{{"longest_replay_frames", 150}, {"longest_replay_s", 1.25}});
}
