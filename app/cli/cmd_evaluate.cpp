// `motex-cli evaluate`: the single-example suite of GANimator, SinMDM and GenMM
// (core/analysis/diversity.h) of synthesized motions against the clips they came from.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/quality.h"
#include "core/analysis/diversity.h"
#include "core/analysis/metrics_json.h"

namespace motex::cli {

namespace {

struct EvaluateOptions {
    std::vector<std::string> inputs;
    std::vector<std::string> outputs;
    std::string asf;
    double amc_fps = 0.0;
    bool keep_rest_frame = false;
    bool json = false;
    SingleExampleParams params;

    LoadOptions load_options() const { return {asf, amc_fps, !keep_rest_frame}; }
};

Result<std::vector<Motion>> load_all(const std::vector<std::string>& files, const EvaluateOptions& options) {
    std::vector<Motion> motions;
    for (const std::string& file : files) {
        Result<Motion> motion = load_motion(file, options.load_options());
        if (!motion) return motion.error();
        motions.push_back(std::move(*motion));
    }
    return motions;
}

// Every motion checked against the first input, so an error names its file.
Status check_all(const Motion& reference, const std::vector<Motion>& motions, const std::vector<std::string>& files,
                 const SingleExampleParams& params) {
    for (size_t i = 0; i < motions.size(); ++i)
        if (Status fits = fits_single_example(reference, motions[i], params); !fits)
            return make_error(files[i], fits.error().message);
    return Ok{};
}

std::vector<const Motion*> pointers(const std::vector<Motion>& motions) {
    std::vector<const Motion*> out;
    for (const Motion& m : motions) out.push_back(&m);
    return out;
}

void print_text(const EvaluateOptions& options, const SingleExampleMetrics& m) {
    fmt::print("{} output(s) against {} input(s), {:.4g} fps\n", options.outputs.size(), options.inputs.size(), m.fps);
    fmt::print("  coverage          {:.1f}% (30-frame input windows matched under {:g})\n", 100.0 * m.coverage,
               options.params.coverage_threshold);
    fmt::print("  global diversity  {:.4f}\n", m.global_diversity);
    fmt::print("  local diversity   {:.4f}\n", m.local_diversity);
    if (m.inter_diversity) fmt::print("  inter diversity   {:.4f}\n", *m.inter_diversity);
    for (size_t o = 0; o < m.per_output.size(); ++o)
        fmt::print("  {}: coverage {:.1f}%, global {:.4f}, local {:.4f}, {} frames\n", options.outputs[o],
                   100.0 * m.per_output[o].coverage, m.per_output[o].global_diversity, m.per_output[o].local_diversity,
                   m.output_frames[o]);
    fmt::print("  features          {} joints x 6 + {} contacts ({})\n", m.joints.size(), m.contact_joints.size(),
               fmt::join(m.contact_joints, ", "));
}

int run_evaluate(const EvaluateOptions& options) {
    Result<std::vector<Motion>> inputs = load_all(options.inputs, options);
    if (!inputs) return report(inputs.error());
    Result<std::vector<Motion>> outputs = load_all(options.outputs, options);
    if (!outputs) return report(outputs.error());
    const Motion& reference = inputs->front();
    if (Status s = check_all(reference, *inputs, options.inputs, options.params); !s) return report(s.error());
    if (Status s = check_all(reference, *outputs, options.outputs, options.params); !s) return report(s.error());
    Result<SingleExampleMetrics> metrics =
        measure_single_example(pointers(*inputs), pointers(*outputs), options.params);
    if (!metrics) return report(metrics.error());
    if (options.json) {
        nlohmann::json json = metrics_json(*metrics);
        json["inputs"] = options.inputs;
        json["outputs"] = options.outputs;
        fmt::print("{}\n", json.dump(2));
    } else {
        print_text(options, *metrics);
    }
    return kExitOk;
}

}  // namespace

Command add_evaluate_command(CLI::App& app) {
    auto options = std::make_shared<EvaluateOptions>();
    CLI::App* command = app.add_subcommand(
        "evaluate", "Coverage, global, local and inter diversity of outputs against their inputs (GANimator's suite)");
    command->add_option("INPUT", options->inputs, "The clips synthesized from (one skeleton)")->required();
    command->add_option("--output", options->outputs, "Synthesized motions to evaluate (several: inter diversity)")
        ->required();
    command->add_flag("--json", options->json, "Print JSON instead of text");
    command
        ->add_option("--fps", options->params.fps, "Evaluation rate: every round(clip fps / F)-th frame (default 30)")
        ->check(CLI::PositiveNumber);
    command->add_option("--asf", options->asf, "ASF skeleton for .amc files (default: the single .asf beside each)");
    command->add_option("--amc-fps", options->amc_fps, "Frame rate of .amc files (default 120)")
        ->check(CLI::PositiveNumber);
    command->add_flag("--keep-rest-frame", options->keep_rest_frame,
                      "Keep a synthetic rest-pose first frame (cgspeed CMU BVH conversions); left out by default");
    return {command, [options]() { return run_evaluate(*options); }};
}

}  // namespace motex::cli
