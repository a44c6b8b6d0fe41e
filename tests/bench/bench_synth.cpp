// Speed of the pixel and joint methods on CMU 07_05 (517 frames, 97 texture columns).
// Prints: the headline run (pixel, correlation weighting, n = 20, 1200 frames), how time grows
// with input length (the clip given 1, 2, 4, 8 times) and output length (1x..8x of 1200
// frames), and the fast path against the brute-force reference on the same short run.
// Then the headline run against the brute-force reference over all 1200 frames (about 40 s of
// the reference's scan; --no-full-reference skips it). Last, multiscale against patch in the
// same run: 1000 output frames, and two clips (07_05 twice) (--multiscale-only: only that).
// --multiscale-quality prints instead the single-example suite (core/analysis/diversity.h) of
// multiscale on 07_05, held-out walks and two clips at once, output twice the input, seeds 1-5.
//   bench_synth [repetitions] [--no-full-reference] [--multiscale-only] [--multiscale-quality]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/diversity.h"
#include "core/io/motion_file.h"
#include "core/synth/joint.h"
#include "core/synth/multiscale.h"
#include "core/synth/patch.h"
#include "core/synth/pixel.h"
#include "core/synth/synthesis.h"
#include "core/texture.h"

using namespace motex;

namespace {

int g_repetitions = 3;
const Skeleton* g_skeleton = nullptr;  // 07_05's, set by main
const std::vector<std::vector<Stride>> g_no_strides;

Result<MethodOutput> run_pixel(const std::vector<Texture>& in, const PixelParams& p) {
    RunControl control;
    return synthesize_pixel(MethodInput{*g_skeleton, in, g_no_strides}, p, control);
}

Result<MethodOutput> run_joint(const std::vector<Texture>& in, const JointParams& p) {
    RunControl control;
    return synthesize_joint(MethodInput{*g_skeleton, in, g_no_strides}, p, control);
}

double clock_ms(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Timing {
    double cpu = 1e300, wall = 1e300;  // best of the repetitions, each
};

// Best process CPU time and best wall time (ms) of `repetitions` calls. On a shared 2-core
// machine wall time mostly measures the other jobs, so single-threaded runs are judged by CPU
// time; the pixel fast path splits its distances over threads, so its CPU time is the sum of
// both cores' and its wall time is its time (quiet machine assumed).
Timing timed(const std::function<void()>& run, int repetitions = g_repetitions) {
    Timing best;
    for (int i = 0; i < repetitions; ++i) {
        const double cpu = clock_ms(CLOCK_PROCESS_CPUTIME_ID), wall = clock_ms(CLOCK_MONOTONIC);
        run();
        best.cpu = std::min(best.cpu, clock_ms(CLOCK_PROCESS_CPUTIME_ID) - cpu);
        best.wall = std::min(best.wall, clock_ms(CLOCK_MONOTONIC) - wall);
    }
    return best;
}

double best_ms(const std::function<void()>& run, int repetitions = g_repetitions) {
    return timed(run, repetitions).cpu;
}

MethodOutput pixel(const std::vector<Texture>& in, const PixelParams& p) {
    Result<MethodOutput> out = run_pixel(in, p);
    if (!out.ok()) {
        std::fprintf(stderr, "pixel failed: %s\n", out.error().to_string().c_str());
        std::exit(1);
    }
    return std::move(*out);
}

PixelParams pixel_params_for(Weighting weighting, int top_k, int frames, bool brute_force = false, int threads = 1) {
    PixelParams p;
    p.threads = threads;
    p.weighting = weighting;
    p.top_k = top_k;
    p.frames = frames;
    p.brute_force = brute_force;
    p.seed = 1;
    return p;
}

bool same_output(const MethodOutput& a, const MethodOutput& b) {
    return a.values == b.values && a.provenance.frame == b.provenance.frame && a.provenance.clip == b.provenance.clip;
}

// The target's ratio as measured, not scaled from a short run: the headline's 1200 frames by
// the fast path (1 and 2 threads) and once by the reference, outputs compared value for value.
void compare_full_run(const std::vector<Texture>& one) {
    const PixelParams ref_p = pixel_params_for(Weighting::Correlation, 0, 1200, true);
    MethodOutput ref, fast1, fast2;
    const Timing t_ref = timed([&] { ref = pixel(one, ref_p); }, 1);
    const Timing t1 = timed([&] { fast1 = pixel(one, pixel_params_for(Weighting::Correlation, 0, 1200, false, 1)); });
    const Timing t2 = timed([&] { fast2 = pixel(one, pixel_params_for(Weighting::Correlation, 0, 1200, false, 2)); });
    std::printf("\nfull run: pixel, correlation (all channels), n=20, 1200 frames, fast vs brute-force reference\n");
    std::printf("  %-22s %12s %12s %10s %10s\n", "", "fast ms", "ref ms", "ratio", "identical");
    std::printf("  %-22s %12.1f %12.0f %9.0fx %10s\n", "1 thread (CPU)", t1.cpu, t_ref.cpu, t_ref.cpu / t1.cpu,
                same_output(fast1, ref) ? "yes" : "NO");
    std::printf("  %-22s %12.1f %12.0f %9.0fx %10s\n", "2 threads (wall)", t2.wall, t_ref.wall, t_ref.wall / t2.wall,
                same_output(fast2, ref) ? "yes" : "NO");
}

}  // namespace

// multiscale's cost is its exact nearest-neighbour search; patch, the cheapest method, is the
// baseline measured in the same run. Single-threaded both, so CPU time is their time.
void compare_multiscale(const std::vector<Texture>& one) {
    std::printf("\nmultiscale against patch, same run, CPU ms%17s %10s %10s\n", "multiscale", "patch", "ratio");
    for (int clips : {1, 2}) {
        const std::vector<Texture> inputs(static_cast<std::size_t>(clips), one.front());
        for (int frames : {1000, 4000}) {
            MultiscaleParams m;
            m.frames = frames;
            PatchParams p;
            p.frames = frames;
            RunControl control;
            const MethodInput input{*g_skeleton, inputs, g_no_strides};
            const double multiscale_ms = best_ms([&] { (void)synthesize_multiscale(input, m, control); });
            const double patch_ms = best_ms([&] { (void)synthesize_patch(input, p, control); });
            const std::string name = std::to_string(clips) + " clip(s), " + std::to_string(frames) + " frames";
            std::printf("  %-40s %10.1f %10.1f %9.1fx\n", name.c_str(), multiscale_ms, patch_ms,
                        multiscale_ms / patch_ms);
        }
    }
}

Motion load_or_exit(const std::string& file, const std::string& asf = "") {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    if (!asf.empty()) options.asf = std::string(MOTEX_MOCAP_DIR) + "/" + asf;
    Result<Motion> m = load_motion(std::string(MOTEX_MOCAP_DIR) + "/" + file, options);
    if (!m.ok()) {
        std::fprintf(stderr, "%s\n", m.error().to_string().c_str());
        std::exit(1);
    }
    return std::move(*m);
}

void multiscale_quality() {
    struct Case {
        const char* name;
        std::vector<Motion> clips;
    };
    const std::string asf = "cmu-amc/mocapPlayer/07-walk.asf";
    const Case cases[] = {
        {"cmu 07_05 bvh", {load_or_exit("cmu-bvh/motion-viewer/07_05.bvh")}},
        {"cmu 12_01 bvh", {load_or_exit("cmu-bvh/pybvh/cmu_12_01_walk.bvh")}},
        {"bandai dataset-2 walk", {load_or_exit("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh")}},
        {"cmu 07_04 + 07_05 amc",
         {load_or_exit("cmu-amc/mocapPlayer/07_04-walk.amc", asf),
          load_or_exit("cmu-amc/mocapPlayer/07_05-walk.amc", asf)}},
    };
    std::printf("multiscale, single-example suite at 30 fps, output twice the inputs' frames, seeds 1-5\n");
    std::printf("| input | frames out | coverage | global diversity | local diversity | inter diversity | ms |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
        SynthesisSettings settings;
        settings.method = Method::Multiscale;
        settings.frames = 0;
        for (const Motion& clip : c.clips) settings.frames += 2 * clip.frame_count();
        std::vector<Motion> outputs;
        double ms = 0.0;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            settings.seed = seed;
            Result<SynthesisResult> r = synthesize(c.clips, settings);
            if (!r.ok()) {
                std::fprintf(stderr, "%s: %s\n", c.name, r.error().to_string().c_str());
                std::exit(1);
            }
            ms += r->timings_ms["method_ms"] / 5.0;
            outputs.push_back(std::move(r->motion));
        }
        std::vector<const Motion*> inputs, outs;
        for (const Motion& m : c.clips) inputs.push_back(&m);
        for (const Motion& m : outputs) outs.push_back(&m);
        Result<SingleExampleMetrics> suite = measure_single_example(inputs, outs);
        if (!suite.ok()) {
            std::fprintf(stderr, "%s: %s\n", c.name, suite.error().to_string().c_str());
            std::exit(1);
        }
        std::printf("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.1f |\n", c.name, settings.frames, suite->coverage,
                    suite->global_diversity, suite->local_diversity, suite->inter_diversity.value_or(0.0), ms);
    }
}

int main(int argc, char** argv) {
    bool full_reference = true, multiscale_only = false;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--no-full-reference")
            full_reference = false;
        else if (std::string(argv[i]) == "--multiscale-only")
            multiscale_only = true;
        else if (std::string(argv[i]) == "--multiscale-quality") {
            multiscale_quality();
            return 0;
        } else
            g_repetitions = std::max(1, std::atoi(argv[i]));
    }
    Result<Motion> loaded = load_motion(std::string(MOTEX_MOCAP_DIR) + "/cmu-bvh/motion-viewer/07_05.bvh");
    if (!loaded.ok()) {
        std::fprintf(stderr, "%s\n", loaded.error().to_string().c_str());
        return 1;
    }
    Motion walk = *loaded;
    walk.frames = FrameImage(walk.frames.bottomRows(walk.frame_count() - 1));  // drop the T-pose
    g_skeleton = &walk.skeleton;
    const Texture texture = make_texture(walk);
    const std::vector<Texture> one{texture};
    std::printf("input: CMU 07_05, %d frames x %d texture columns, %.0f fps; best of %d, CPU ms\n\n",
                texture.frame_count(), texture.column_count(), texture.fps, g_repetitions);
    if (multiscale_only) {
        compare_multiscale(one);
        return 0;
    }

    {
        // The headline, on one thread (the default) and on two.
        const PixelParams all = pixel_params_for(Weighting::Correlation, 0, 1200, false, 2);
        const PixelParams single = pixel_params_for(Weighting::Correlation, 0, 1200, false, 1);
        const Timing t_all = timed([&] { pixel(one, all); }), t_one = timed([&] { pixel(one, single); });
        std::printf("headline: pixel, correlation (all channels), n=20, 1200 frames\n");
        std::printf("  %-30s %10.1f ms wall %10.1f ms CPU\n", "2 threads", t_all.wall, t_all.cpu);
        std::printf("  %-30s %10.1f ms wall %10.1f ms CPU\n\n", "1 thread", t_one.wall, t_one.cpu);
    }
    // Each neighbourhood against all channels in the same run (issue 16: top-k and physical no
    // slower than all channels), each the best of the repetitions.
    std::printf("%-44s %10s %14s\n", "pixel (1 thread), n=20, 1200 output frames", "CPU ms", "vs all chans");
    struct Variant {
        const char* name;
        Weighting weighting;
        int top_k;
    };
    const Variant variants[] = {{"correlation (all 97 channels)", Weighting::Correlation, 0},
                                {"correlation top-k 16", Weighting::Correlation, 16},
                                {"correlation top-k 8", Weighting::Correlation, 8},
                                {"physical radius 2", Weighting::Physical, 0}};
    double all_channels_ms = 0.0;
    for (const Variant& v : variants) {
        const PixelParams p = pixel_params_for(v.weighting, v.top_k, 1200);
        const double ms = best_ms([&] { pixel(one, p); });
        if (v.top_k == 0 && v.weighting == Weighting::Correlation) all_channels_ms = ms;
        std::printf("%-44s %10.1f %13.2fx\n", v.name, ms, ms / all_channels_ms);
    }

    std::printf("\ngrowth, pixel correlation (all), ms\n%-10s %12s %12s %12s %12s\n", "", "1x", "2x", "4x", "8x");
    std::printf("%-10s", "input");
    for (int copies : {1, 2, 4, 8}) {
        const std::vector<Texture> many(static_cast<std::size_t>(copies), texture);
        const PixelParams p = pixel_params_for(Weighting::Correlation, 0, 1200);
        std::printf(" %12.1f", best_ms([&] { pixel(many, p); }, copies > 2 ? 1 : g_repetitions));
    }
    std::printf("   (the clip given 1..8 times; 1200 output frames)\n%-10s", "output");
    for (int factor : {1, 2, 4, 8}) {
        const PixelParams p = pixel_params_for(Weighting::Correlation, 0, 1200 * factor);
        std::printf(" %12.1f", best_ms([&] { pixel(one, p); }, factor > 2 ? 1 : g_repetitions));
    }
    std::printf("   (1200..9600 output frames; 517 input frames)\n");

    // The reference scans every candidate for every channel with the definition: far too
    // slow for 1200 frames, so both run the same short output and the ratio is per frame.
    std::printf("\nfast vs brute-force reference (same run, %s)\n", "n=20");
    std::printf("%-32s %8s %12s %12s %10s %10s\n", "", "frames", "fast ms", "ref ms", "ratio", "identical");
    for (const Variant& v : {variants[0], variants[2], variants[3]}) {
        const int frames = v.weighting == Weighting::Physical ? 260 : 60;
        const PixelParams fast_p = pixel_params_for(v.weighting, v.top_k, frames);
        const PixelParams ref_p = pixel_params_for(v.weighting, v.top_k, frames, true);
        MethodOutput fast, ref;
        const double fast_ms = best_ms([&] { fast = pixel(one, fast_p); });
        const double ref_ms = best_ms([&] { ref = pixel(one, ref_p); }, 1);
        const bool same = same_output(fast, ref);
        std::printf("%-32s %8d %12.2f %12.1f %9.0fx %10s\n", v.name, frames, fast_ms, ref_ms, ref_ms / fast_ms,
                    same ? "yes" : "NO");
        const double full_fast = best_ms([&] { pixel(one, pixel_params_for(v.weighting, v.top_k, 1200)); }, 1);
        const double per_frame_ref = ref_ms / (frames - 20);
        std::printf("%-32s %8d %12.1f %12.0f %9.0fx %10s\n", "  scaled to 1200 frames", 1200, full_fast,
                    per_frame_ref * 1180, per_frame_ref * 1180 / full_fast, "(est.)");
    }

    if (full_reference) compare_full_run(one);

    // Joint (issue 16: at most 100 ms on a quiet machine) beside pixel's all channels, timed
    // again here so that both see the same load.
    const PixelParams all_p = pixel_params_for(Weighting::Correlation, 0, 1200);
    const double pixel_ms = best_ms([&] { pixel(one, all_p); });
    std::printf("\njoint, n=20, 1200 output frames%13s %14s\n", "CPU ms", "vs pixel all");
    std::printf("%-44s %10.1f %13.2fx\n", "pixel, correlation (all channels)", pixel_ms, 1.0);
    for (Weighting w : {Weighting::Correlation, Weighting::Physical}) {
        JointParams p;
        p.weighting = w;
        p.frames = 1200;
        const double ms = best_ms([&] { (void)run_joint(one, p); });
        std::printf("%-44s %10.1f %13.2fx\n",
                    w == Weighting::Correlation ? "joint, RV-coefficient weights" : "joint, physical (tree steps)", ms,
                    ms / pixel_ms);
    }
    compare_multiscale(one);
    return 0;
}
