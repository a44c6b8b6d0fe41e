#pragma once
// The app's command line:
//   motex [--skeletons K] [FILE]                        interactive window
//   motex --screenshot OUT.png [--frame N] [--size WxH] [--panel NAME [--export-plot PLOT.png]] [FILE]
//                                                       one frame to a PNG, then exit; --panel draws
//                                                       one panel alone (app/panel_id.h), --export-plot
//                                                       also writes that panel's plot as Export PNG does
//   motex --benchmark N [--size WxH] [--skeletons K] [FILE]  N frames offscreen, prints ms per frame;
//                                                       --skeletons draws the clip K times (a load)
//   motex --script FILE.txt [--recover] [--size WxH] [FILE]  runs UI commands (app/model/script.h), headless
//   motex --play-for S [--size WxH] [--skeletons K] [FILE]  the window plays the clip for S seconds,
//                                                       prints its frame times and exits, leaving
//                                                       settings, recent files and autosave alone
// FILE is a motion or a project (.json). --recover takes over the autosave of a session that
// did not exit cleanly; --autosave-interval S sets how often edits are autosaved (seconds).
// --msaa N (1, 2, 4 or 8 samples; default 4) sets the 3D view's samples; --render-scale S
// (0.25 to 1) fixes the scale the 3D view renders at (by default it drops below 1 only while
// the view moves and frames run over budget, in the window and --benchmark; screenshots and
// scripts render at full scale). Headless modes also take --plots (draw the docked plots
// window, which the interactive window always shows; off by default so the 3D view fills the
// picture).
#include <optional>
#include <string>
#include <vector>

#include "app/panel_id.h"
#include "core/error.h"

namespace motex::app {

struct AppOptions {
    std::string file;                       // motion to open; empty = the default asset
    std::optional<std::string> screenshot;  // PNG path: headless, one frame
    int benchmark_frames = 0;               // > 0: headless benchmark of that many frames
    int frame = 0;                          // frame shown by --screenshot (and the first of --benchmark)
    int width = 1280;                       // --size, pixels; the window size when interactive
    int height = 720;
    bool size_given = false;                 // --size was given (else the window opens at its remembered size)
    int msaa_samples = 4;                    // --msaa, samples of the 3D view's framebuffer
    std::optional<float> render_scale;       // --render-scale: the 3D view's fixed scale (0.25 to 1)
    std::optional<std::string> script;       // script of UI commands: headless, then exit
    bool recover = false;                    // take over the autosave without asking
    std::optional<PanelId> panel;            // --panel: headless modes draw only this panel
    std::optional<std::string> export_plot;  // --export-plot: the panel's plot to a PNG (with --screenshot)
    bool plots = false;                      // --plots: headless modes also draw the docked plots window
    int skeletons = 1;                       // --skeletons K: the 3D view draws the clip K times (1 to 64), every mode
    double autosave_interval = 3.0;          // seconds between autosaves while editing
    std::optional<double> play_for;          // --play-for S: the window measures S seconds of playback
    bool help = false;
    bool headless() const { return screenshot.has_value() || benchmark_frames > 0; }
};

// Parses argv[1..]. Errors say which flag or value was wrong ("expected WxH after --size ...").
Result<AppOptions> parse_command_line(const std::vector<std::string>& arguments);

// The modes and flags (printed after a command-line error too).
std::string usage_text();
// What --help prints: usage_text(), then the script's commands (app/model/script.h's table).
std::string help_text();

// FILE if given, else assets/walk.bvh under MOTEX_ASSET_DIR (not for --script: it starts empty).
std::string motion_path(const AppOptions& options);

}  // namespace motex::app
