// motex: the GUI app. See app/command_line.h for the modes.
#include <cstdio>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "app/runners.h"

int main(int argc, char** argv) {
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    const motex::Result<motex::app::AppOptions> options = motex::app::parse_command_line(arguments);
    if (!options) {
        std::fprintf(stderr, "%s\n%s", options.error().to_string().c_str(), motex::app::usage_text().c_str());
        return 2;
    }
    if (options->help) {
        std::fputs(motex::app::help_text().c_str(), stdout);
        return 0;
    }
    if (options->script) return motex::app::run_script_mode(*options);
    return options->headless() ? motex::app::run_headless(*options) : motex::app::run_interactive(*options);
}
