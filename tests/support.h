#pragma once
// Shared helpers for the tests: where the real files are, running the CLI.
#include <array>
#include <string>
#include <vector>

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

// A PNG read back as RGB8 (empty when the file is missing or not a PNG).
struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;  // top row first
    std::array<int, 3> at(int x, int y) const {
        const unsigned char* p =
            rgb.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
        return {p[0], p[1], p[2]};
    }
};
RgbImage load_png(const std::string& path);

// The whole file as bytes (empty when it cannot be read).
std::string read_file(const std::string& path);

}  // namespace motex::test
