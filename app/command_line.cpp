#include "app/command_line.h"

#include <charconv>

#include "app/model/script.h"

namespace motex::app {

namespace {

constexpr int kMaxImageSide = 16384;

bool parse_int(const std::string& text, int& out) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

bool parse_size(const std::string& text, int& width, int& height) {
    const size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return false;
    return parse_int(text.substr(0, x), width) && parse_int(text.substr(x + 1), height) && width > 0 && height > 0 &&
           width <= kMaxImageSide && height <= kMaxImageSide;
}

bool parse_render_scale(const std::string& text, std::optional<float>& out) {
    float scale = 0.0f;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, scale);
    if (ec != std::errc() || ptr != end || !(scale >= 0.25f && scale <= 1.0f)) return false;
    out = scale;
    return true;
}

bool parse_seconds(const std::string& text, double& out) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && out >= 0.0 && out <= 3600.0;
}

Error flag_error(const std::string& message) { return make_error("motex", message); }

}  // namespace

std::string usage_text() {
    return "usage: motex [--skeletons K] [FILE]\n"
           "       motex --screenshot OUT.png [--frame N] [--size WxH] [--msaa N] [--render-scale S] [--panel NAME] "
           "[--export-plot PLOT.png] [FILE]\n"
           "       motex --benchmark N [--size WxH] [--msaa N] [--render-scale S] [--skeletons K] [FILE]\n"
           "       motex --script SCRIPT [--recover] [--autosave-interval S] [--size WxH] [FILE]\n"
           "       motex --play-for S [--size WxH] [--msaa N] [--render-scale S] [--skeletons K] [FILE]\n"
           "FILE is a BVH, ASF/AMC or glTF motion, or a project (.json); without it motex opens\n"
           "assets/walk.bvh. --recover takes over the autosave of a session that did not exit cleanly.\n"
           "--panel NAME (headless modes) draws one panel alone: " +
           panel_names_text() +
           ".\n"
           "--plots (headless modes) also draws the docked plots window.\n"
           "--skeletons K draws the clip K times side by side (1 to 64), to load and time frames.\n"
           "--msaa N sets the 3D view's MSAA samples (1 to 8, default 4); --render-scale S (0.25 to 1)\n"
           "renders the 3D view at that scale always (default: below 1 only while it moves and\n"
           "frames run over budget; screenshots at full scale).\n"
           "--play-for S plays the clip in the window for S seconds, prints its frame times and\n"
           "exits without saving settings.\n";
}

std::string help_text() {
    return usage_text() +
           "\n--script SCRIPT runs one command a line (# comments; a word with spaces in double quotes):\n" +
           script_help_text() + "An error names the script's file and line, and the exit code is 1.\n";
}

Result<AppOptions> parse_command_line(const std::vector<std::string>& arguments) {
    AppOptions options;
    for (size_t i = 0; i < arguments.size(); ++i) {
        const std::string& arg = arguments[i];
        const bool has_value = i + 1 < arguments.size();
        if (arg == "-h" || arg == "--help") {
            options.help = true;
        } else if (arg == "--screenshot") {
            if (!has_value) return flag_error("expected a PNG path after --screenshot");
            options.screenshot = arguments[++i];
        } else if (arg == "--frame") {
            if (!has_value || !parse_int(arguments[i + 1], options.frame) || options.frame < 0)
                return flag_error("expected a frame number (0 or more) after --frame");
            ++i;
        } else if (arg == "--size") {
            if (!has_value || !parse_size(arguments[i + 1], options.width, options.height))
                return flag_error("expected WxH (each 1 to 16384) after --size, e.g. 1280x720");
            options.size_given = true;
            ++i;
        } else if (arg == "--msaa") {
            if (!has_value || !parse_int(arguments[i + 1], options.msaa_samples) || options.msaa_samples < 1 ||
                options.msaa_samples > 8)
                return flag_error("expected a sample count (1 to 8) after --msaa");
            ++i;
        } else if (arg == "--render-scale") {
            if (!has_value || !parse_render_scale(arguments[i + 1], options.render_scale))
                return flag_error("expected a render scale (0.25 to 1) after --render-scale");
            ++i;
        } else if (arg == "--benchmark") {
            if (!has_value || !parse_int(arguments[i + 1], options.benchmark_frames) || options.benchmark_frames < 1 ||
                options.benchmark_frames > 1000000)
                return flag_error("expected a frame count (1 to 1000000) after --benchmark");
            ++i;
        } else if (arg == "--script") {
            if (!has_value) return flag_error("expected a script path after --script");
            options.script = arguments[++i];
        } else if (arg == "--panel") {
            if (!has_value || !(options.panel = parse_panel_name(arguments[i + 1])))
                return flag_error("expected a panel name (" + panel_names_text() + ") after --panel");
            ++i;
        } else if (arg == "--skeletons") {
            if (!has_value || !parse_int(arguments[i + 1], options.skeletons) || options.skeletons < 1 ||
                options.skeletons > 64)
                return flag_error("expected a skeleton count (1 to 64) after --skeletons");
            ++i;
        } else if (arg == "--plots") {
            options.plots = true;
        } else if (arg == "--export-plot") {
            if (!has_value) return flag_error("expected a PNG path after --export-plot");
            options.export_plot = arguments[++i];
        } else if (arg == "--recover") {
            options.recover = true;
        } else if (arg == "--play-for") {
            double seconds = 0.0;
            if (!has_value || !parse_seconds(arguments[i + 1], seconds) || seconds <= 0.0)
                return flag_error("expected seconds (above 0, up to 3600) after --play-for");
            options.play_for = seconds;
            ++i;
        } else if (arg == "--autosave-interval") {
            if (!has_value || !parse_seconds(arguments[i + 1], options.autosave_interval))
                return flag_error("expected seconds (0 to 3600) after --autosave-interval");
            ++i;
        } else if (arg.size() > 1 && arg[0] == '-') {
            return flag_error(
                "expected one of --screenshot, --frame, --size, --msaa, --render-scale, --benchmark, --skeletons, "
                "--script, --panel, --plots, --export-plot, "
                "--recover, "
                "--autosave-interval, --play-for, --help; got " +
                arg);
        } else if (options.file.empty()) {
            options.file = arg;
        } else {
            return flag_error("expected a single FILE, got a second one: " + arg);
        }
    }
    if (int(options.screenshot.has_value()) + int(options.benchmark_frames > 0) + int(options.script.has_value()) > 1)
        return flag_error("expected one of --screenshot, --benchmark and --script, not several");
    if (options.play_for && (options.headless() || options.script))
        return flag_error(
            "expected --play-for without --screenshot, --benchmark and --script (it measures the window)");
    if (options.export_plot && (!options.panel || !options.screenshot))
        return flag_error("expected --export-plot with --screenshot and --panel");
    return options;
}

std::string motion_path(const AppOptions& options) {
    return options.file.empty() ? std::string(MOTEX_ASSET_DIR) + "/walk.bvh" : options.file;
}

}  // namespace motex::app
