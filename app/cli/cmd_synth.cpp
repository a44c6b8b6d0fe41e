// `motex-cli synth`: grow a new walk from one or several clips with any of the methods.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/parameter_flags.h"
#include "app/cli/progress.h"
#include "app/cli/quality.h"
#include "core/analysis/metrics_json.h"
#include "core/io/atomic_file.h"
#include "core/io/frame_list.h"
#include "core/synth/settings_json.h"
#include "core/synth/synthesis.h"

namespace motex::cli {

namespace {

struct SynthOptions {
    ClipsOptions clips;
    ParameterFlags parameters;
    double seconds = 0.0;
    std::vector<std::string> boundaries;
    std::string output;
    std::string report;
};

// The settings of the flags; the clips are needed for --seconds and --boundaries.
Result<SynthesisSettings> resolve_settings(const SynthOptions& options, const std::vector<Motion>& clips) {
    SynthesisSettings s;
    if (Status set = options.parameters.apply(s); !set) return set.error();
    if (options.seconds > 0.0) s.frames = static_cast<int>(std::lround(options.seconds * clips.front().fps));
    if (!options.boundaries.empty() && options.boundaries.size() != clips.size())
        return Error{"", 0, 0,
                     fmt::format("expected one --boundaries list per clip ({}), got {}", clips.size(),
                                 options.boundaries.size())};
    for (std::size_t c = 0; c < options.boundaries.size(); ++c) {
        Result<std::vector<int>> frames = parse_frame_list(options.boundaries[c], clips[c].frame_count());
        if (!frames) return Error{options.clips.files[c], 0, 0, "--boundaries: " + frames.error().message};
        s.boundaries.push_back(*frames);
    }
    if (Status valid = validate(s); !valid) return valid.error();  // --seconds may give too many frames
    return s;
}

nlohmann::json synth_report(const SynthOptions& options, const SynthesisSettings& settings,
                            const std::vector<Motion>& clips, const SynthesisResult& result,
                            const MotionMetrics& output, std::map<std::string, double> timings) {
    nlohmann::json inputs = nlohmann::json::array();
    for (std::size_t c = 0; c < clips.size(); ++c) {
        const MotionMetrics metrics = compute_metrics(clips[c]);
        timings["metrics_ms"] += metrics.elapsed_ms;
        inputs.push_back({{"file", options.clips.files[c]}, {"metrics", metrics_json(metrics)}});
    }
    timings["metrics_ms"] += output.elapsed_ms;
    nlohmann::json report = {
        {"parameters", settings_json(settings)},
        {"inputs", inputs},
        {"output",
         {{"file", options.output}, {"frames", result.motion.frame_count()}, {"metrics", metrics_json(output)}}},
        {"notes", result.output.notes},
        {"timings_ms", timings},
    };
    if (result.cleanup) report["cleanup"] = cleanup_json(*result.cleanup);
    return report;
}

int run_synth(const SynthOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Result<std::vector<Motion>> clips = load_clips(options.clips);
    if (!clips) return report(clips.error());
    Result<SynthesisSettings> settings = resolve_settings(options, *clips);
    if (!settings) {
        const Error& error = settings.error();
        std::fprintf(stderr, "motex-cli synth: %s\n",
                     error.file.empty() ? ("error: " + error.message).c_str() : error.to_string().c_str());
        return kExitBadUsage;
    }
    for (const Motion& clip : *clips) print_warnings(clip);
    const auto loaded = std::chrono::steady_clock::now();
    Result<SynthesisResult> result = synthesize_with_progress(*clips, *settings, "synthesizing");
    if (!result) return report(about_clips(result.error(), options.clips.files));
    if (Status saved = save_motion(result->motion, options.output); !saved) return report(saved.error());
    std::map<std::string, double> timings = result->timings_ms;
    timings["load_ms"] = std::chrono::duration<double, std::milli>(loaded - start).count();
    fmt::print("wrote {}: {} frames ({:.2f} s) by {} from {} clip(s) in {:.1f} ms\n", options.output,
               result->motion.frame_count(), result->motion.duration(), method_name(settings->method), clips->size(),
               timings["method_ms"]);
    for (const std::string& note : result->output.notes) fmt::print("  {}\n", note);
    const MotionMetrics metrics = output_metrics(*clips, *result);
    print_quality(metrics);
    if (result->cleanup)
        fmt::print("  cleanup     skate {:.4f} -> {:.4f}, sliding {:.3f} -> {:.3f} mm/frame\n",
                   result->cleanup->before.ratio, result->cleanup->after.ratio, result->cleanup->before.sliding_mm,
                   result->cleanup->after.sliding_mm);
    if (!options.report.empty()) {
        const nlohmann::json json = synth_report(options, *settings, *clips, *result, metrics, timings);
        if (Status saved = write_file_atomic(options.report, json.dump(2) + "\n"); !saved) return report(saved.error());
        fmt::print("wrote {}\n", options.report);
    }
    return kExitOk;
}

void add_method_options(CLI::App& command, SynthOptions& o) {
    o.parameters.add_to(command);
    command.add_option("--seconds", o.seconds, "Output length in seconds (instead of --frames)")
        ->check(CLI::PositiveNumber);
    command.add_option("--boundaries", o.boundaries,
                       "Stride boundaries (right touchdowns) of each clip, e.g. 12,130,250; once per clip");
}

}  // namespace

Command add_synth_command(CLI::App& app) {
    auto options = std::make_shared<SynthOptions>();
    CLI::App* command = app.add_subcommand("synth", "Synthesize a new walk from clips of one skeleton");
    options->clips.add_to(*command);
    add_method_options(*command, *options);
    command->add_option("-o,--output", options->output, "Output: .bvh, .gltf or .glb")->required();
    command->add_option("--report", options->report,
                        "JSON report: parameters, metrics of the inputs and the output, timings");
    return {command, [options]() { return run_synth(*options); }};
}

}  // namespace motex::cli
