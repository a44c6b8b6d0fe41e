#pragma once
// Running the app binary in the app tests, under a virtual X server when there is no display.
#include <cstdlib>
#include <string>

#include "support.h"

namespace motex::test {

// `environment` is prefixed to the command line ("XDG_STATE_HOME=/x ").
// "xvfb-run ... " when there is no display to run the app on, else empty.
inline std::string virtual_display_prefix() {
    const char* display = std::getenv("DISPLAY");
    return (display == nullptr || *display == '\0') ? "xvfb-run -a -s " + shell_quote("-screen 0 1280x800x24") + " " : "";
}

// The environment the app runs with in the sanitizer build (empty otherwise).
inline std::string app_sanitizer_environment() {
#ifdef MOTEX_SANITIZED
    // Mesa's llvmpipe leaves 112 bytes from an unloaded module at exit, which LeakSanitizer
    // cannot attribute or suppress by name; address and UB checks stay on for the app.
    return "ASAN_OPTIONS=detect_leaks=0 ";
#else
    return "";
#endif
}

inline CommandResult run_app(const std::string& arguments, const std::string& environment = "") {
    return run_command(app_sanitizer_environment() + environment + virtual_display_prefix() + shell_quote(MOTEX_APP_PATH) +
                       " " + arguments);
}

}  // namespace motex::test
