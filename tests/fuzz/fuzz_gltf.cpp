// libFuzzer target: glTF JSON or GLB bytes -> parse_gltf (tinygltf, then the skin and
// animation import). Relative buffer URIs resolve in the folder MOTEX_FUZZ_GLTF_DIR names
// (scripts/fuzz.sh: the real .gltf + .bin samples), else in one that does not exist.
#include <cstdlib>
#include <string>

#include "core/io/gltf.h"
#include "fuzz_support.h"

using namespace motex;

namespace {

std::string input_path() {
    const char* folder = std::getenv("MOTEX_FUZZ_GLTF_DIR");
    return std::string(folder ? folder : "/nonexistent-motex-fuzz") + "/fuzz-input.gltf";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = input_path();
    Result<Motion> motion = parse_gltf(fuzz::as_text(data, size), path);
    if (!motion) {
        fuzz::expect(!motion.error().message.empty(), "an error without a message");
        return 0;
    }
    fuzz::expect(motion->validate().ok(), "parse_gltf accepted an invalid motion");
    fuzz::expect(motion->frame_count() >= 1, "parse_gltf gave a motion without frames");
    return 0;
}
