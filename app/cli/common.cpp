#include <algorithm>
#include <cstdio>

#include "app/cli/commands.h"

namespace motex::cli {

void InputOptions::add_to(CLI::App& command) {
    command.add_option("FILE", file, "Motion file: .bvh, .amc (with its .asf), .gltf or .glb")->required();
    command.add_option("--asf", asf, "ASF skeleton for an .amc file (default: the single .asf beside it)");
    command.add_option("--fps", fps, "Frame rate of an .amc file (default 120), or glTF sampling rate (default 30)")
        ->check(CLI::PositiveNumber);
}

namespace {
void add_keep_rest_frame_flag(CLI::App& command, bool& keep) {
    keep = false;
    command.add_flag("--keep-rest-frame", keep,
                     "Keep a synthetic rest-pose first frame (cgspeed CMU BVH conversions); left out by default");
}
}  // namespace

void InputOptions::add_engine_options_to(CLI::App& command) {
    add_to(command);
    add_keep_rest_frame_flag(command, keep_rest_frame);
}

void ClipsOptions::add_to(CLI::App& command) {
    command.add_option("FILE", files, "Motion files of one skeleton: .bvh, .amc (with its .asf), .gltf or .glb")
        ->required();
    command.add_option("--asf", asf, "ASF skeleton for .amc files (default: the single .asf beside each)");
    command.add_option("--fps", fps, "Frame rate of .amc files (default 120), or glTF sampling rate (default 30)")
        ->check(CLI::PositiveNumber);
    add_keep_rest_frame_flag(command, keep_rest_frame);
}

Result<std::vector<Motion>> load_clips(const ClipsOptions& options) {
    std::vector<Motion> clips;
    clips.reserve(options.files.size());
    for (const std::string& file : options.files) {
        Result<Motion> motion = load_motion(file, options.load_options());
        if (!motion) return motion.error();
        clips.push_back(std::move(*motion));
    }
    return clips;
}

int default_channel_pixels(long channels) {
    return static_cast<int>(std::clamp(600L / std::max(1L, channels), 1L, 32L));
}

int report(const Error& error) {
    std::fprintf(stderr, "%s\n", error.to_string().c_str());
    return kExitBadInput;
}

}  // namespace motex::cli
