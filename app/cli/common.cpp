#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>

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

void print_warnings(const Motion& motion, std::FILE* to) {
    for (const std::string& warning : motion.warnings) std::fprintf(to, "%s\n", warning.c_str());
}

namespace {
// The clip an engine message names as "input N" (1-based), if it names one of `count`.
std::optional<size_t> named_input(const std::string& message, size_t count) {
    const std::string word = "input ";
    for (size_t at = message.find(word); at != std::string::npos; at = message.find(word, at + 1)) {
        const size_t digits = at + word.size();
        size_t end = digits;
        while (end < message.size() && end - digits < 9 && std::isdigit(static_cast<unsigned char>(message[end])))
            ++end;
        if (end == digits) continue;
        const size_t n = std::stoul(message.substr(digits, end - digits));
        if (n >= 1 && n <= count) return n - 1;
    }
    return std::nullopt;
}
}  // namespace

Error about_clips(Error error, const std::vector<std::string>& files) {
    if (!error.file.empty() || files.empty()) return error;
    if (files.size() == 1) {
        error.file = files.front();
    } else if (const std::optional<size_t> clip = named_input(error.message, files.size())) {
        error.file = files[*clip];
    } else {
        for (const std::string& file : files) error.file += (error.file.empty() ? "" : ", ") + file;
    }
    return error;
}

int report(const Error& error) {
    std::fprintf(stderr, "%s\n", error.to_string().c_str());
    return kExitBadInput;
}

}  // namespace motex::cli
