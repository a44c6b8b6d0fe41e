#pragma once
// The two ways the app runs: an interactive window, or headless (one screenshot, or a
// benchmark of many frames) into an offscreen framebuffer of a hidden window. Both return
// the process exit code: 0 on success, 1 on a bad file or a failed render.
#include "app/command_line.h"

namespace motex::app {

int run_interactive(const AppOptions& options);
int run_headless(const AppOptions& options);

}  // namespace motex::app
