#pragma once
// The ways the app runs: an interactive window; headless (one screenshot, or a benchmark of
// many frames) into an offscreen framebuffer of a hidden window; or a script of UI commands
// (headless too). Each returns the process exit code: 0 on success, 1 on a bad file, a failed
// render or a failed script line.
#include "app/command_line.h"

namespace motex::app {

int run_interactive(const AppOptions& options);
int run_headless(const AppOptions& options);
int run_script_mode(const AppOptions& options);

}  // namespace motex::app
