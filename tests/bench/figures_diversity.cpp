// The README's table of the single-example suite (core/analysis/diversity.h): every method of
// the parameter table's `method` choices on real walks, output twice the input's length, over
// seeds 1..N: the mean and spread of coverage, global, local and inter diversity, and the
// time per synthesis; then the figures GenMM, GANimator and SinMDM published (on their own
// data). It measures and prints; the tests judge.
//
//   figures_diversity [--seeds N] [--clip SUBSTRING] [--methods pixel,patch]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/diversity.h"
#include "core/io/motion_file.h"
#include "core/synth/settings.h"
#include "core/synth/synthesis.h"
#include "real_walks.h"

using namespace motex;
using motex::bench::Clip;

namespace {

const Clip kClips[] = {
    {"cmu 07_05 bvh", "cmu-bvh/motion-viewer/07_05.bvh", ""},
    {"cmu 12_01 bvh", "cmu-bvh/pybvh/cmu_12_01_walk.bvh", ""},
    {"bandai walk 2", "bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", ""},
    {"cmu 07_01 amc", "cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"},
};

struct Options {
    int seeds = 20;
    std::string clip;
    std::string methods;  // comma-separated; empty: all
};

Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view flag = argv[i];
        if (flag == "--seeds")
            o.seeds = std::max(1, std::atoi(argv[i + 1]));
        else if (flag == "--clip")
            o.clip = argv[i + 1];
        else if (flag == "--methods")
            o.methods = "," + std::string(argv[i + 1]) + ",";
        else {
            std::fprintf(stderr, "figures_diversity: unknown flag %s\n", argv[i]);
            std::exit(2);
        }
    }
    return o;
}

// Every method the parameter table offers, so a new method appears by itself.
std::vector<Method> table_methods(const Options& o) {
    std::vector<Method> methods;
    const Parameter* method = find_parameter("method");
    if (method == nullptr) return methods;
    for (const std::string_view name : method->choices) {
        Method m{};
        const bool wanted = o.methods.empty() || o.methods.find("," + std::string(name) + ",") != std::string::npos;
        if (wanted && parse_method(std::string(name), m)) methods.push_back(m);
    }
    return methods;
}

struct Spread {
    std::vector<double> values;
    double mean() const {
        double s = 0.0;
        for (const double v : values) s += v;
        return values.empty() ? 0.0 : s / double(values.size());
    }
    double stddev() const {
        const double m = mean();
        double s = 0.0;
        for (const double v : values) s += (v - m) * (v - m);
        return values.empty() ? 0.0 : std::sqrt(s / double(values.size()));
    }
};

void measure(const Clip& clip, Method method, const Motion& input, int seeds) {
    std::vector<Motion> outputs;
    Spread ms;
    for (int seed = 1; seed <= seeds; ++seed) {
        SynthesisSettings settings;
        settings.method = method;
        settings.frames = 2 * input.frame_count();
        settings.seed = static_cast<std::uint64_t>(seed);
        const auto start = std::chrono::steady_clock::now();
        Result<SynthesisResult> r = synthesize({input}, settings);
        ms.values.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        if (!r) {
            std::fprintf(stderr, "%s %s seed %d: %s\n", clip.name, method_name(method), seed,
                         r.error().to_string().c_str());
            return;
        }
        outputs.push_back(std::move(r->motion));
    }
    std::vector<const Motion*> pointers;
    for (const Motion& m : outputs) pointers.push_back(&m);
    const Result<SingleExampleMetrics> m = measure_single_example({&input}, pointers);
    if (!m) {
        std::fprintf(stderr, "%s %s: %s\n", clip.name, method_name(method), m.error().to_string().c_str());
        return;
    }
    Spread coverage, global, local;
    for (const SingleExampleScores& s : m->per_output) {
        coverage.values.push_back(100.0 * s.coverage);
        global.values.push_back(s.global_diversity);
        local.values.push_back(s.local_diversity);
    }
    std::printf("| %-13s | %-10s | %5.1f%% ± %4.1f | %5.3f ± %5.3f | %5.3f ± %5.3f | %6.4f | %7.1f ± %5.1f |\n",
                clip.name, method_name(method), coverage.mean(), coverage.stddev(), global.mean(), global.stddev(),
                local.mean(), local.stddev(), m->inter_diversity.value_or(0.0), ms.mean(), ms.stddev());
}

// A still pose twice the input's length: what the papers' threshold lets through on this walk
// (a row of 100% says the threshold lies above chance here).
void measure_still_pose(const Clip& clip, const Motion& input) {
    Motion still = input;
    still.frames = FrameImage(2 * input.frame_count(), input.frames.cols());
    for (int t = 0; t < still.frame_count(); ++t) still.frames.row(t) = input.frames.row(input.frame_count() / 2);
    const Result<SingleExampleMetrics> m = measure_single_example({&input}, {&still});
    if (!m) return;
    std::printf("| %-13s | still pose | %5.1f%%        | %5.3f         | %5.3f         | —      | —               |\n",
                clip.name, 100.0 * m->coverage, m->global_diversity, m->local_diversity);
}

void print_published() {
    // Mixamo clips (24 joints + 4 contacts), not these walks: the threshold and the costs
    // grow with the joint count and the data's range of motion, so compare with care.
    std::printf(
        "| published, own data | GenMM (its paper) | 99.9%% | 0.22 | — | — | 0.2 s on a laptop CPU |\n"
        "| published, own data | GenMM (SinMDM's table) | 98.7%% | 0.40 | — | — | — |\n"
        "| published, own data | GANimator (SinMDM's table) | 94.3%% | 1.24 | — | — | hours of training |\n");
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse_options(argc, argv);
    std::printf(
        "Single-example suite (GANimator's evaluation: 6D local rotations + foot contacts at 30 fps, coverage "
        "under 2.0 on 30-frame windows), output twice the input's length, seeds 1-%d: mean ± standard deviation over "
        "the seeds; inter diversity across all seeds' outputs; ms per synthesis.\n\n",
        o.seeds);
    std::printf(
        "| clip | method | coverage | global diversity | local diversity | inter diversity | ms |\n"
        "|---|---|---|---|---|---|---|\n");
    const std::vector<Method> methods = table_methods(o);
    for (const Clip& clip : kClips) {
        if (!o.clip.empty() && std::string(clip.name).find(o.clip) == std::string::npos) continue;
        const Motion input = bench::load_walk(clip);
        for (const Method method : methods) measure(clip, method, input, o.seeds);
        measure_still_pose(clip, input);
    }
    print_published();
    return 0;
}
