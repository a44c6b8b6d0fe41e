// `motex-cli loop`: a seamless loop of whole strides, for game engines.
#include <fmt/format.h>

#include <memory>

#include "app/cli/commands.h"
#include "core/io/frame_list.h"
#include "core/synth/loop.h"

namespace motex::cli {

namespace {

struct LoopOptions {
    InputOptions input;
    std::string output;
    int strides = 2;
    int overlap = 20;
    int blend = 4;
    std::string boundaries;
};

Result<std::vector<int>> parse_boundaries(const std::string& text, int frame_count) {
    if (text.empty()) return std::vector<int>{};
    return parse_frame_list(text, frame_count);
}

int run_loop(const LoopOptions& options) {
    Result<Motion> motion = load_motion(options.input.file, options.input.load_options());
    if (!motion) return report(motion.error());
    print_warnings(*motion);
    LoopParams params;
    params.overlap = options.overlap;
    params.seam.blend = options.blend;
    Result<std::vector<int>> boundaries = parse_boundaries(options.boundaries, motion->frame_count());
    if (!boundaries) return report(Error{options.input.file, 0, 0, "--boundaries: " + boundaries.error().message});
    params.boundaries = *boundaries;
    Result<Motion> loop = make_loop(*motion, options.strides, params);
    if (!loop) return report(Error{options.input.file, 0, 0, loop.error().message});
    if (Status saved = save_motion(*loop, options.output); !saved) return report(saved.error());
    fmt::print("wrote {}: a loop of {} strides, {} frames ({:.3f} s at {:g} fps)\n", options.output, options.strides,
               loop->frame_count(), loop->frame_count() / loop->fps, loop->fps);
    return kExitOk;
}

}  // namespace

Command add_loop_command(CLI::App& app) {
    auto options = std::make_shared<LoopOptions>();
    CLI::App* command = app.add_subcommand(
        "loop", "A seamless loop of whole strides (no duplicated frame, no jump at the wrap; root motion runs on)");
    options->input.add_engine_options_to(*command);
    command->add_option("-o,--output", options->output, "Output: .bvh, .gltf or .glb")->required();
    command->add_option("--strides", options->strides, "Strides in the loop (default 2)")->check(CLI::Range(1, 1000));
    command->add_option("--overlap", options->overlap, "Frames of the self-overlap searched and cut (default 20)")
        ->check(CLI::Range(1, 2048));
    command->add_option("--blend", options->blend, "Frames blended around each joint's cut (default 4)")
        ->check(CLI::Range(0, 2048));
    command->add_option("--boundaries", options->boundaries,
                        "Right-foot touchdown frames, e.g. 12,130,250 (default: detected)");
    return {command, [options]() { return run_loop(*options); }};
}

}  // namespace motex::cli
