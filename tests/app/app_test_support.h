#pragma once
// Running the app binary in the app tests, under a virtual X server when there is no display.
#include <cstdlib>
#include <string>

#include "support.h"

namespace motex::test {

// `environment` is prefixed to the command line ("XDG_STATE_HOME=/x ").
inline CommandResult run_app(const std::string& arguments, const std::string& environment = "") {
    const char* display = std::getenv("DISPLAY");
    const std::string prefix =
        (display == nullptr || *display == '\0') ? "xvfb-run -a -s " + shell_quote("-screen 0 1280x800x24") + " " : "";
#ifdef MOTEX_SANITIZED
    // Mesa's llvmpipe leaves 112 bytes from an unloaded module at exit, which LeakSanitizer
    // cannot attribute or suppress by name; address and UB checks stay on for the app.
    const std::string sanitizer = "ASAN_OPTIONS=detect_leaks=0 ";
#else
    const std::string sanitizer;
#endif
    return run_command(sanitizer + environment + prefix + shell_quote(MOTEX_APP_PATH) + " " + arguments);
}

}  // namespace motex::test
