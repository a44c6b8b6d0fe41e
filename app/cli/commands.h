#pragma once
// motex-cli's commands. Each registers its subcommand and options on the CLI11 app and
// returns the function that runs it once the arguments are parsed.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/motion_file.h"

namespace motex::cli {

// Exit codes shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;  // a file could not be read, parsed or written
constexpr int kExitBadUsage = 2;  // the arguments make no sense

// A registered subcommand and what runs it.
struct Command {
    CLI::App* subcommand = nullptr;
    std::function<int()> run;
};

// Options every command that reads a motion takes.
struct InputOptions {
    std::string file;
    std::string asf;
    double fps = 0.0;
    bool keep_rest_frame = true;  // engine commands leave out a synthetic rest frame unless asked

    void add_to(CLI::App& command);
    // Also --keep-rest-frame, and the synthetic rest frame is left out by default.
    void add_engine_options_to(CLI::App& command);
    LoadOptions load_options() const { return {asf, fps, !keep_rest_frame}; }
};

// Options of a command that reads one or several clips (of one skeleton, for synthesis).
struct ClipsOptions {
    std::vector<std::string> files;
    std::string asf;
    double fps = 0.0;
    bool keep_rest_frame = false;

    void add_to(CLI::App& command);
    LoadOptions load_options() const { return {asf, fps, !keep_rest_frame}; }
};

// Loads every file of `options`; on the first failure prints it and returns the error.
Result<std::vector<Motion>> load_clips(const ClipsOptions& options);

// Pixels per channel for a plot PNG of `channels` channels: about 600 pixels in all, since
// one pixel per channel is too narrow to read (1 to 32).
int default_channel_pixels(long channels);

// Prints "FILE:LINE:COL: error: ..." to stderr and returns kExitBadInput.
int report(const Error& error);

// Prints a loaded clip's warnings, one a line ("FILE:LINE: warning: ..."): to stderr, or to
// stdout where stderr is kept for the errors (batch).
void print_warnings(const Motion& motion, std::FILE* to = stderr);

// The engine's errors name no file: one about the clips `files` names the clip ("input 2"
// in its message picks the second), or all of them when it is about none in particular.
Error about_clips(Error error, const std::vector<std::string>& files);

Command add_info_command(CLI::App& app);
Command add_fk_command(CLI::App& app);
Command add_convert_command(CLI::App& app);
Command add_generate_walk_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);
Command add_synth_command(CLI::App& app);
Command add_loop_command(CLI::App& app);
Command add_correlation_command(CLI::App& app);
Command add_image_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
Command add_evaluate_command(CLI::App& app);

}  // namespace motex::cli
