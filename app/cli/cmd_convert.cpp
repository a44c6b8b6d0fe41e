// `motex-cli convert`: between formats, optionally at another frame rate.
#include <fmt/format.h>

#include <memory>

#include "app/cli/commands.h"
#include "core/resample.h"

namespace motex::cli {

namespace {

struct ConvertOptions {
    InputOptions input;
    std::string output;
    double resample_fps = 0.0;
};

int run_convert(const ConvertOptions& options) {
    Result<Motion> motion = load_motion(options.input.file, options.input.load_options());
    if (!motion) return report(motion.error());
    print_warnings(*motion);
    Motion out = options.resample_fps > 0.0 ? resample(*motion, options.resample_fps) : std::move(*motion);
    if (Status saved = save_motion(out, options.output); !saved) return report(saved.error());
    fmt::print("wrote {} ({} frames at {:g} fps)\n", options.output, out.frame_count(), out.fps);
    return kExitOk;
}

}  // namespace

Command add_convert_command(CLI::App& app) {
    auto options = std::make_shared<ConvertOptions>();
    CLI::App* command =
        app.add_subcommand("convert", "Convert a motion to .bvh, .gltf or .glb (chosen by OUT's extension)");
    options->input.add_to(*command);
    command->add_option("OUT", options->output, "Output file: .bvh, .gltf (+ .bin) or .glb")->required();
    command
        ->add_option("--resample", options->resample_fps, "Output frame rate (rotations interpolated as quaternions)")
        ->check(CLI::PositiveNumber);
    return {command, [options]() { return run_convert(*options); }};
}

}  // namespace motex::cli
