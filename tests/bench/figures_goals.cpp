// Prints how every synthesis method stands against the quality goals (issue "Synthesis quality
// to the state of the art") on real walks: jerk against the input's, seams above the input's
// 99th percentile, the GMD foot-skate ratio, the swing-foot drag, and what the foot cleanup does to jerk. One row per
// clip, method and cleanup, the worst over the seeds. It measures and prints; the tests judge.
//
//   figures_goals [--methods pixel,joint] [--seeds N] [--frames N] [--clip SUBSTRING]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/metrics.h"
#include "core/io/motion_file.h"
#include "core/synth/synthesis.h"
#include "real_walks.h"

using namespace motex;
using motex::bench::Clip;

namespace {

// 07_05 is the walk the tests tune on; the others are held out.
const Clip kClips[] = {
    {"cmu 07_05 bvh", "cmu-bvh/motion-viewer/07_05.bvh", ""},
    {"cmu 12_01 bvh", "cmu-bvh/pybvh/cmu_12_01_walk.bvh", ""},
    {"cmu 07_01 amc", "cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"},
    {"bandai walk 2", "bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", ""},
    {"games-105 walk", "bvh-dialects/games-105/walk_forward.bvh", ""},
};

// The goals: mean jerk <= 1.3x the input's, p99 <= 1.5x, at most 5% of seams above the input's
// p99; the cleanup changes mean and p99 jerk by at most 5%; GMD skate and swing-foot drag at most
// the input's + 0.01.
constexpr double kMeanJerkGoal = 1.3, kP99JerkGoal = 1.5, kSeamShareGoal = 0.05;
constexpr double kCleanupJerkGoal = 1.05, kSkateMarginGoal = 0.01;

struct Options {
    std::vector<Method> methods{Method::Pixel, Method::Patch, Method::Tile,
                                Method::Pca,   Method::Joint, Method::Multiscale};
    int seeds = 5;
    int frames = 1200;
    std::string clip;
};

struct Worst {  // over the seeds of one clip, method and cleanup
    double mean_ratio = 0, p99_ratio = 0, seam_share = 0, skate_excess = -1, drag_excess = -1;
    double cleanup_mean = 0, cleanup_p99 = 0;  // after / before cleanup (cleanup rows only)
    double ms = 0;
    int failures = 0;
};

std::vector<Method> parse_methods(const std::string& list) {
    std::vector<Method> methods;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        Method m{};
        if (!parse_method(list.substr(begin, end - begin), m)) {
            std::fprintf(stderr, "figures_goals: unknown method '%s'\n", list.substr(begin, end - begin).c_str());
            std::exit(2);
        }
        methods.push_back(m);
        begin = end + 1;
    }
    return methods;
}

Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view flag = argv[i];
        if (flag == "--methods")
            o.methods = parse_methods(argv[i + 1]);
        else if (flag == "--seeds")
            o.seeds = std::atoi(argv[i + 1]);
        else if (flag == "--frames")
            o.frames = std::atoi(argv[i + 1]);
        else if (flag == "--clip")
            o.clip = argv[i + 1];
        else {
            std::fprintf(stderr, "figures_goals: unknown flag %s\n", argv[i]);
            std::exit(2);
        }
    }
    return o;
}

double seam_share_above(const MotionMetrics& m) {
    if (m.seams.empty()) return 0.0;
    const auto above = std::count_if(m.seams.begin(), m.seams.end(), [](const SeamJerk& s) { return s.ratio > 1.0; });
    return static_cast<double>(above) / static_cast<double>(m.seams.size());
}

MotionMetrics output_metrics(const Motion& input, const SynthesisResult& result) {
    MetricsOptions options;
    options.inputs = {&input};
    options.seam_frames = result.output.seams;
    return compute_metrics(result.motion, options);
}

Result<SynthesisResult> timed_synthesis(const Motion& input, const SynthesisSettings& settings, double& ms) {
    const auto start = std::chrono::steady_clock::now();
    Result<SynthesisResult> r = synthesize({input}, settings);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
}

void account(Worst& w, const MotionMetrics& in, const MotionMetrics& out) {
    w.mean_ratio = std::max(w.mean_ratio, out.jerk.mean_m_s3 / in.jerk.mean_m_s3);
    w.p99_ratio = std::max(w.p99_ratio, out.jerk.p99_m_s3 / in.jerk.p99_m_s3);
    w.seam_share = std::max(w.seam_share, seam_share_above(out));
    if (in.skate && out.skate) {
        w.skate_excess = std::max(w.skate_excess, out.skate->ratio - in.skate->ratio);
        w.drag_excess = std::max(w.drag_excess, out.skate->swing_drag_ratio - in.skate->swing_drag_ratio);
    }
}

bool meets(const Worst& w, bool cleanup) {
    const bool jerk = w.mean_ratio <= kMeanJerkGoal && w.p99_ratio <= kP99JerkGoal && w.seam_share <= kSeamShareGoal;
    if (!cleanup) return jerk;
    return jerk && w.skate_excess <= kSkateMarginGoal && w.drag_excess <= kSkateMarginGoal &&
           w.cleanup_mean <= kCleanupJerkGoal && w.cleanup_p99 <= kCleanupJerkGoal;
}

void print_row(const Clip& clip, Method method, bool cleanup, const Worst& w, int seeds) {
    std::printf("| %-14s | %-5s | %-3s | %5.2f | %5.2f | %5.3f | %+6.3f | %+6.3f | ", clip.name, method_name(method),
                cleanup ? "on" : "off", w.mean_ratio, w.p99_ratio, w.seam_share, w.skate_excess, w.drag_excess);
    if (cleanup)
        std::printf("%5.3f / %5.3f | ", w.cleanup_mean, w.cleanup_p99);
    else
        std::printf("              | ");
    std::printf("%7.1f | %s |\n", w.ms / seeds, w.failures ? "error" : meets(w, cleanup) ? "yes" : "no");
}

void measure_clip(const Clip& clip, const Options& o) {
    const Motion input = bench::load_walk(clip);
    const MotionMetrics in = compute_metrics(input);
    for (Method method : o.methods) {
        Worst plain, cleaned;
        for (int seed = 1; seed <= o.seeds; ++seed) {
            SynthesisSettings settings;
            settings.method = method;
            settings.frames = o.frames;
            settings.seed = static_cast<std::uint64_t>(seed);
            double ms = 0;
            Result<SynthesisResult> before = timed_synthesis(input, settings, ms);
            settings.cleanup = true;
            double cleanup_ms = 0;
            Result<SynthesisResult> after = timed_synthesis(input, settings, cleanup_ms);
            if (!before || !after) {
                std::fprintf(stderr, "%s %s seed %d: %s\n", clip.name, method_name(method), seed,
                             (!before ? before.error() : after.error()).message.c_str());
                ++plain.failures;
                ++cleaned.failures;
                continue;
            }
            const MotionMetrics b = output_metrics(input, *before), a = output_metrics(input, *after);
            account(plain, in, b);
            account(cleaned, in, a);
            cleaned.cleanup_mean = std::max(cleaned.cleanup_mean, a.jerk.mean_m_s3 / b.jerk.mean_m_s3);
            cleaned.cleanup_p99 = std::max(cleaned.cleanup_p99, a.jerk.p99_m_s3 / b.jerk.p99_m_s3);
            plain.ms += ms;
            cleaned.ms += cleanup_ms;
        }
        print_row(clip, method, false, plain, o.seeds);
        print_row(clip, method, true, cleaned, o.seeds);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse_options(argc, argv);
    std::printf(
        "Worst over seeds 1-%d, %d frames. Goals: mean jerk <= %.1fx input, p99 <= %.1fx, seams above the "
        "input's p99 <= %.0f%%; with cleanup also GMD skate and swing-foot drag <= input + %.2f and jerk after/before "
        "<= %.2f.\n\n",
        o.seeds, o.frames, kMeanJerkGoal, kP99JerkGoal, kSeamShareGoal * 100, kSkateMarginGoal, kCleanupJerkGoal);
    std::printf(
        "| clip | method | cleanup | mean jerk / input | p99 / input | seams > p99 | skate - input | "
        "swing drag - input | cleanup jerk mean / p99 | ms | meets goals "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Clip& clip : kClips)
        if (o.clip.empty() || std::string(clip.name).find(o.clip) != std::string::npos) measure_clip(clip, o);
    return 0;
}
