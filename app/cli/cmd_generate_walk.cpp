// `motex-cli generate-walk`: the procedural walk that becomes assets/walk.bvh.
#include <fmt/format.h>

#include <memory>

#include "app/cli/commands.h"
#include "core/gen/walk_generator.h"

namespace motex::cli {

namespace {

struct GenerateWalkOptions {
    WalkParams params;
    std::string output;
};

int run_generate_walk(const GenerateWalkOptions& options) {
    if (const Status valid = check_walk_params(options.params); !valid) {
        fmt::print(stderr, "motex-cli generate-walk: error: {}\n", valid.error().message);
        return kExitBadUsage;
    }
    const Motion walk = generate_walk(options.params);
    if (Status saved = save_motion(walk, options.output); !saved) return report(saved.error());
    fmt::print("wrote {}: {} strides, {} frames at {:g} fps ({:.1f} s)\n", options.output, options.params.strides,
               walk.frame_count(), walk.fps, walk.duration());
    return kExitOk;
}

}  // namespace

Command add_generate_walk_command(CLI::App& app) {
    auto options = std::make_shared<GenerateWalkOptions>();
    WalkParams& p = options->params;
    CLI::App* command = app.add_subcommand(
        "generate-walk",
        "Write the procedural walk (CMU-like 31-joint skeleton, planted feet) that motex bundles as assets/walk.bvh");
    command->add_option("-o,--output", options->output, "Output file: .bvh, .gltf or .glb")->required();
    command->add_option("--strides", p.strides, "Number of strides (right touchdown to right touchdown)")
        ->capture_default_str();
    command->add_option("--seed", p.seed, "Random seed of the stride-to-stride variation")->capture_default_str();
    command->add_option("--fps", p.fps, "Frame rate")->capture_default_str();
    command->add_option("--stride-length", p.stride_length_m, "Mean stride length, metres")->capture_default_str();
    command->add_option("--stride-duration", p.stride_duration_s, "Mean stride duration, seconds")
        ->capture_default_str();
    command->add_option("--variation", p.variation, "Coefficient of variation of stride length, duration and arm swing")
        ->capture_default_str();
    command->add_option("--arm-swing", p.arm_swing_deg, "Shoulder swing amplitude, degrees")->capture_default_str();
    return {command, [options]() { return run_generate_walk(*options); }};
}

}  // namespace motex::cli
