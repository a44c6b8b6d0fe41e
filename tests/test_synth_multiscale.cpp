// multiscale synthesis (core/synth/multiscale.h), on the CMU 07_05 walk and two subject-07 takes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <utility>

#include "cancel_support.h"
#include "core/analysis/diversity.h"
#include "core/analysis/metrics.h"
#include "core/io/motion_file.h"
#include "core/synth/multiscale.h"
#include "core/synth/settings.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;

namespace {

const Motion& walk_0705() {
    static const Motion walk = [] {
        LoadOptions options;
        options.drop_synthetic_rest_frame = true;
        Result<Motion> m = load_motion(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"), options);
        REQUIRE(m.ok());
        return std::move(*m);
    }();
    return walk;
}

Motion subject07(const char* take) {
    Result<Motion> m = load_motion(test::mocap(std::string("cmu-amc/mocapPlayer/") + take + "-walk.amc"),
                                   {test::mocap("cmu-amc/mocapPlayer/07-walk.asf")});
    REQUIRE(m.ok());
    return std::move(*m);
}

const std::vector<std::vector<Stride>> kNoStrides;

Result<MethodOutput> run_multiscale(const std::vector<Motion>& clips, const MultiscaleParams& params,
                                    RunControl& control) {
    std::vector<Texture> textures;
    for (const Motion& clip : clips) textures.push_back(make_texture(clip));
    return synthesize_multiscale(MethodInput{clips.front().skeleton, textures, kNoStrides}, params, control);
}

Result<MethodOutput> run_multiscale(const std::vector<Motion>& clips, const MultiscaleParams& params) {
    RunControl control;
    return run_multiscale(clips, params, control);
}

MultiscaleParams params_for(std::uint64_t seed, int frames = 1000) {
    MultiscaleParams p;
    p.seed = seed;
    p.frames = frames;
    return p;
}

SynthesisSettings multiscale_settings(std::uint64_t seed) {
    SynthesisSettings s;
    s.method = Method::Multiscale;
    s.frames = 1000;
    s.seed = seed;
    return s;
}

}  // namespace

TEST_CASE("multiscale refuses bad parameters, naming them", "[synth][multiscale]") {
    const std::vector<Motion> one = {walk_0705()};
    const auto fails_with = [&](const MultiscaleParams& p, const std::string& text) {
        Result<MethodOutput> r = run_multiscale(one, p);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    MultiscaleParams p = params_for(1);
    p.frames = 0;
    fails_with(p, "expected frames");
    p = params_for(1);
    p.patch_seconds = 0.01;
    fails_with(p, "expected patch_seconds");
    p.patch_seconds = std::nan("");
    fails_with(p, "expected patch_seconds");
    p = params_for(1);
    p.coarse_patches = 0;
    fails_with(p, "expected coarse_patches");
    p = params_for(1);
    p.rounds = 0;
    fails_with(p, "expected rounds");
    p.rounds = kMaxRounds + 1;
    fails_with(p, "expected rounds");
    p = params_for(1);
    p.alpha = 0.0;
    fails_with(p, "expected alpha");
    // 07_05 is 4.3 s long: no patch of 5 s fits.
    p = params_for(1);
    p.patch_seconds = 5.0;
    fails_with(p, "expected an input clip of at least 600 frames");
    // The facade refuses the same through the table.
    SynthesisSettings s = multiscale_settings(1);
    s.alpha = -1.0;
    Result<SynthesisResult> r = synthesize(one, s);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("expected alpha between 0.001 and 1000"));
}

TEST_CASE("multiscale: length, finiteness, one walk per seed, provenance", "[synth][multiscale]") {
    const std::vector<Motion> one = {walk_0705()};
    Result<MethodOutput> out = run_multiscale(one, params_for(1));
    REQUIRE(out.ok());
    const int columns = make_texture(walk_0705()).column_count();
    CHECK(out->values.rows() == 1000);
    CHECK(out->values.cols() == columns);
    CHECK(out->values.allFinite());

    Result<MethodOutput> again = run_multiscale(one, params_for(1));
    REQUIRE(again.ok());
    CHECK(again->values == out->values);
    CHECK(again->provenance.frame == out->provenance.frame);
    Result<MethodOutput> other = run_multiscale(one, params_for(2));
    REQUIRE(other.ok());
    CHECK((other->values - out->values).cwiseAbs().maxCoeff() > 1.0);

    // Every frame names a real source frame; the seams are where that source jumps.
    const Provenance& p = out->provenance;
    CHECK(p.clip.minCoeff() == 0);
    CHECK(p.clip.maxCoeff() == 0);
    CHECK(p.frame.minCoeff() >= 0);
    CHECK(p.frame.maxCoeff() < walk_0705().frame_count());
    for (int seam : out->seams) CHECK(p.frame(seam, 0) != p.frame(seam - 1, 0) + 1);
    // Neither a copy nor noise: the source jumps (46 times for seed 1) but runs 15 frames
    // (an eighth of a second) between jumps on average.
    CHECK(out->seams.size() >= 10);
    CHECK(out->seams.size() <= 1000 / 15);

    // The shortest output is one patch, cut to length.
    Result<MethodOutput> tiny = run_multiscale(one, params_for(1, 5));
    REQUIRE(tiny.ok());
    CHECK(tiny->values.rows() == 5);
}

TEST_CASE("multiscale takes patches from several clips", "[synth][multiscale]") {
    const std::vector<Motion> two = {subject07("07_04"), subject07("07_05")};
    Result<MethodOutput> out = run_multiscale(two, params_for(3, 2000));
    REQUIRE(out.ok());
    CHECK(out->values.rows() == 2000);
    CHECK(out->values.allFinite());
    std::set<int> clips(out->provenance.clip.data(), out->provenance.clip.data() + out->provenance.clip.size());
    CHECK(clips == std::set<int>{0, 1});
}

TEST_CASE("a cancel in the middle of a long multiscale run returns within 20 ms", "[synth][multiscale]") {
    const std::vector<Motion> one = {walk_0705()};
    const double best = test::best_cancel_latency_ms(
        [&](RunControl& control) { return run_multiscale(one, params_for(1, 20000), control); }, 0.3, 3,
        [](const test::CancelledRun& run) {
            WARN("cancelled at " << run.progress_at_cancel << ", " << run.latency_ms << " ms");
        });
    CHECK(best <= test::kCancelBoundMs);
}

TEST_CASE("multiscale on 07_05 covers the walk, varies it and keeps it smooth", "[synth][multiscale][real]") {
    const Motion& input = walk_0705();
    std::vector<Motion> outputs;
    for (std::uint64_t seed : {1, 2, 3}) {
        Result<SynthesisResult> r = synthesize({input}, multiscale_settings(seed));
        REQUIRE(r.ok());
        outputs.push_back(std::move(r->motion));
    }
    std::vector<const Motion*> output_pointers;
    for (const Motion& m : outputs) output_pointers.push_back(&m);
    Result<SingleExampleMetrics> suite = measure_single_example({&input}, output_pointers);
    REQUIRE(suite.ok());
    WARN("coverage " << suite->coverage << ", global diversity " << suite->global_diversity << ", local "
                     << suite->local_diversity);
    CHECK(suite->coverage >= 0.95);
    CHECK(suite->global_diversity >= 0.4);

    const MotionMetrics in = compute_metrics(input);
    for (const Motion& out : outputs) {
        MetricsOptions options;
        options.inputs = {&input};
        const MotionMetrics m = compute_metrics(out, options);
        WARN("jerk mean " << m.jerk.mean_m_s3 / in.jerk.mean_m_s3 << "x input, p99 "
                          << m.jerk.p99_m_s3 / in.jerk.p99_m_s3 << "x; texture coverage "
                          << (m.coverage ? m.coverage->ratio : -1.0));
        CHECK(m.jerk.mean_m_s3 <= 1.3 * in.jerk.mean_m_s3);
        CHECK(m.jerk.p99_m_s3 <= 1.5 * in.jerk.p99_m_s3);
        REQUIRE(m.coverage);
        CHECK(m.coverage->ratio >= 0.9);
    }
}
