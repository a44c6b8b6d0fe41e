// The synthesis facade on real walks: every method through one call, as the CLI and the app
// use it; cleanup against the input's foot skate; clips of one skeleton; refusals.
#include <catch2/catch.hpp>

#include "core/analysis/feet.h"
#include "core/analysis/metrics.h"
#include "core/analysis/novelty.h"
#include "core/analysis/strides.h"
#include "core/io/motion_file.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

Motion load_walk(const std::string& relative, const std::string& asf = "") {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    if (!asf.empty()) options.asf = mocap(asf);
    Result<Motion> m = load_motion(mocap(relative), options);
    if (!m) FAIL(m.error().to_string());
    return std::move(*m);
}

double skate_ratio(const Motion& m) {
    Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    return measure_foot_skate(m, forward_kinematics(m), *feet).ratio;
}

double refined_skate_ratio(const Motion& m) {
    const Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    return measure_foot_skate(m, forward_kinematics(m), *feet).refined_ratio;
}

constexpr Method kMethods[] = {Method::Pixel, Method::Patch, Method::Tile,
                               Method::Pca,   Method::Joint, Method::Multiscale};

}  // namespace

TEST_CASE("method names round-trip and unknown names are refused") {
    for (Method m : kMethods) {
        Method parsed = Method::Patch;
        REQUIRE(parse_method(method_name(m), parsed));
        CHECK(parsed == m);
    }
    Method unused = Method::Tile;
    CHECK_FALSE(parse_method("quilting", unused));
    CHECK(unused == Method::Tile);
    Weighting w = Weighting::Physical;
    CHECK(parse_weighting("correlation", w));
    CHECK(w == Weighting::Correlation);
    CHECK_FALSE(parse_weighting("Correlation", w));
}

TEST_CASE("every method grows a walk from 07_05 and Bandai; cleanup leaves no more skate than the input has") {
    for (const char* file :
         {"cmu-bvh/motion-viewer/07_05.bvh", "bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"}) {
        const Motion input = load_walk(file);
        const double input_refined_skate = refined_skate_ratio(input);
        for (Method method : kMethods) {
            INFO(file << " " << method_name(method));
            SynthesisSettings s;
            s.method = method;
            s.frames = static_cast<int>(8.0 * input.fps);  // 8 s
            s.seed = 11;
            s.cleanup = true;
            Result<SynthesisResult> r = synthesize({input}, s);
            REQUIRE(r.ok());
            CHECK(r->motion.frame_count() == s.frames);
            CHECK(r->motion.frames.allFinite());
            CHECK(r->motion.fps == input.fps);
            CHECK(r->output.values.rows() == s.frames);
            REQUIRE(r->cleanup.has_value());
            CHECK(r->cleanup->after.ratio <= r->cleanup->before.ratio);
            // GMD's ratio counts the swing foot's toe near the floor, which the cleanup does not
            // pin (it would stop the step); the refined variant, what pins fix, is about the
            // input's, unless the jerk guard restored both legs (pixel and joint walks, 4 times as
            // jerky as their input, where pins would add more than 4%).
            const bool restored = r->cleanup->left.reverted && r->cleanup->right.reverted;
            if (!restored) CHECK(r->cleanup->after.refined_ratio <= input_refined_skate + 0.01);
            CHECK(r->cleanup->jerk_mean_ratio <= 1.05);
            CHECK(r->cleanup->jerk_p99_ratio <= 1.05);
            CHECK(skate_ratio(r->motion) == Approx(r->cleanup->after.ratio).margin(1e-12));
            CHECK(r->timings_ms.count("method_ms") == 1);
            if (method == Method::Pixel || method == Method::Joint)  // not a replay: below one stride
                CHECK(longest_replay_run(r->output.provenance) < detect_cycle_period(input).frames);
        }
    }
}

TEST_CASE("the facade is deterministic for a seed and differs for another") {
    // Bandai's 7 strides leave the tile order room to differ between seeds.
    const Motion input = load_walk("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh");
    for (Method method : kMethods) {
        INFO(method_name(method));
        SynthesisSettings s;
        s.method = method;
        s.frames = 300;
        s.seed = 4;
        Result<SynthesisResult> a = synthesize({input}, s), b = synthesize({input}, s);
        s.seed = 5;
        Result<SynthesisResult> c = synthesize({input}, s);
        REQUIRE(a.ok());
        REQUIRE(b.ok());
        REQUIRE(c.ok());
        CHECK(a->motion.frames == b->motion.frames);
        CHECK(a->motion.frames != c->motion.frames);
    }
}

TEST_CASE("several clips of subject 07 synthesize together; clips of different skeletons do not") {
    std::vector<Motion> clips;
    for (const char* take : {"07_01", "07_02", "07_04", "07_06"})
        clips.push_back(
            load_walk(std::string("cmu-amc/mocapPlayer/") + take + "-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"));
    SynthesisSettings s;
    s.method = Method::Tile;
    s.frames = 1500;
    Result<SynthesisResult> r = synthesize(clips, s);
    REQUIRE(r.ok());
    CHECK(r->motion.frame_count() == 1500);
    // Strides come from more than one clip.
    std::vector<bool> used(clips.size(), false);
    for (Eigen::Index t = 0; t < r->output.provenance.clip.rows(); ++t) {
        const int clip = r->output.provenance.clip(t, 0);
        if (clip >= 0) used[size_t(clip)] = true;
    }
    CHECK(std::count(used.begin(), used.end(), true) >= 2);

    clips.push_back(load_walk("cmu-bvh/motion-viewer/07_05.bvh"));
    Result<SynthesisResult> mixed = synthesize(clips, s);
    REQUIRE_FALSE(mixed.ok());
    CHECK(mixed.error().message.find("motion 5") != std::string::npos);
}

TEST_CASE("the facade refuses what cannot work, without throwing") {
    const Motion input = load_walk("cmu-bvh/motion-viewer/07_05.bvh");
    SynthesisSettings s;
    CHECK_FALSE(synthesize({}, s).ok());
    s.method = Method::Pixel;
    s.neighborhood = 900;  // longer than the clip
    Result<SynthesisResult> r = synthesize({input}, s);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("neighborhood") != std::string::npos);
    s = {};
    s.method = Method::Tile;
    s.boundaries = {{400, 100}};  // out of order
    CHECK_FALSE(synthesize({input}, s).ok());
    RunControl control;
    control.cancel();
    s = {};
    Result<SynthesisResult> cancelled = synthesize({input}, s, &control);
    REQUIRE_FALSE(cancelled.ok());
    CHECK(is_cancelled(cancelled.error()));
}
