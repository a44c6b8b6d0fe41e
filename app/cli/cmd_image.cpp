// `motex-cli image`: the frame image (paper Fig. 1) as a PNG.
#include <fmt/format.h>

#include <memory>

#include "app/cli/commands.h"
#include "core/io/png.h"
#include "core/plot/pictures.h"
#include "core/texture.h"

namespace motex::cli {

namespace {

struct ImageOptions {
    InputOptions input;
    std::string png;
    bool texture = false;
    int column_pixels = 0;
};

int run_image(const ImageOptions& options) {
    Result<Motion> motion = load_motion(options.input.file, options.input.load_options());
    if (!motion) return report(motion.error());
    print_warnings(*motion);
    const Eigen::MatrixXd values = options.texture ? make_texture(*motion).values : Eigen::MatrixXd(motion->frames);
    const int cell = options.column_pixels > 0 ? options.column_pixels : default_channel_pixels(values.cols());
    const Picture picture = frame_image_picture(values, cell, 1);
    if (Status saved = write_png(options.png, picture.rgba, picture.width, picture.height); !saved)
        return report(saved.error());
    fmt::print("wrote {} ({}x{}: {} frames x {} {})\n", options.png, picture.width, picture.height, values.rows(),
               values.cols(), options.texture ? "texture columns" : "channels");
    return kExitOk;
}

}  // namespace

Command add_image_command(CLI::App& app) {
    auto options = std::make_shared<ImageOptions>();
    CLI::App* command = app.add_subcommand(
        "image", "The frame image as a PNG: rows frames (first on top), columns channels, each normalized, viridis");
    options->input.add_engine_options_to(*command);
    command->add_option("--png", options->png, "Output PNG")->required();
    command->add_flag("--texture", options->texture,
                      "Plot the synthesis texture (root motion as local deltas) instead of the raw channels");
    command
        ->add_option("--column-pixels", options->column_pixels,
                     "Width of each channel in pixels (default: ~600 px in all)")
        ->check(CLI::Range(1, 64));
    return {command, [options]() { return run_image(*options); }};
}

}  // namespace motex::cli
