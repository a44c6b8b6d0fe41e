#pragma once
// Shared helpers for the tests: where the real files are, running the CLI.
#include <string>

namespace motex::test {

inline std::string mocap(const std::string& relative) { return std::string(MOTEX_MOCAP_DIR) + "/" + relative; }
inline std::string data(const std::string& relative) { return std::string(MOTEX_TEST_DATA_DIR) + "/" + relative; }

// A fresh empty folder under the build tree for one test's outputs.
std::string scratch_dir(const std::string& name);

struct CommandResult {
    int exit_code = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};
// Runs a shell command line, capturing stdout and stderr.
CommandResult run_command(const std::string& command_line);
// Runs motex-cli with the given (already shell-quoted) arguments.
CommandResult run_cli(const std::string& arguments);
std::string shell_quote(const std::string& s);

}  // namespace motex::test
