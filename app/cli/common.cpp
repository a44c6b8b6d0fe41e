#include <cstdio>

#include "app/cli/commands.h"

namespace motex::cli {

void InputOptions::add_to(CLI::App& command) {
    command.add_option("FILE", file, "Motion file: .bvh, .amc (with its .asf), .gltf or .glb")->required();
    command.add_option("--asf", asf, "ASF skeleton for an .amc file (default: the single .asf beside it)");
    command.add_option("--fps", fps, "Frame rate of an .amc file (default 120), or glTF sampling rate (default 30)")
        ->check(CLI::PositiveNumber);
}

int report(const Error& error) {
    std::fprintf(stderr, "%s\n", error.to_string().c_str());
    return kExitBadInput;
}

}  // namespace motex::cli
