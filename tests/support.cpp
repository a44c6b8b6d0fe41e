#include "support.h"

#include <stb_image.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace motex::test {

std::string scratch_dir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(MOTEX_BUILD_DIR) / "test-scratch" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'')
            out += "'\\''";
        else
            out += c;
    }
    return out + "'";
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

RgbImage load_png(const std::string& path) {
    RgbImage image;
    int channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
    if (pixels == nullptr) return {};
    image.rgb.assign(pixels, pixels + static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3);
    stbi_image_free(pixels);
    return image;
}

CommandResult run_command(const std::string& command_line) {
    static int counter = 0;
    const std::string base = scratch_dir("cmd-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    const std::string out_path = base + "/stdout", err_path = base + "/stderr";
    const std::string full =
        command_line + " >" + shell_quote(out_path) + " 2>" + shell_quote(err_path) + " </dev/null";
    const int status = std::system(full.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.out = read_file(out_path);
    r.err = read_file(err_path);
    std::filesystem::remove_all(base);
    return r;
}

CommandResult run_cli(const std::string& arguments) {
    return run_command(shell_quote(MOTEX_CLI_PATH) + " " + arguments);
}

}  // namespace motex::test
