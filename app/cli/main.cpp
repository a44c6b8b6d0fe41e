// motex-cli: the headless face of the engine, for pipelines and researchers.
#include <cstdio>

#include "app/cli/commands.h"

namespace {

int run(int argc, char** argv) {
    using namespace motex::cli;
    CLI::App app{"motex-cli: motion capture as a texture. Run `motex-cli COMMAND --help` for a command's options."};
    app.require_subcommand(1);
    app.fallthrough(false);
    const Command commands[] = {
        add_info_command(app),    add_fk_command(app),    add_convert_command(app),  add_generate_walk_command(app),
        add_analyze_command(app), add_synth_command(app), add_loop_command(app),     add_correlation_command(app),
        add_image_command(app),   add_batch_command(app), add_evaluate_command(app),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitBadUsage;
    }
    for (const Command& command : commands)
        if (command.subcommand->parsed()) return command.run();
    return kExitBadUsage;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "motex-cli: error: %s\n", e.what());
        return motex::cli::kExitBadInput;
    }
}
