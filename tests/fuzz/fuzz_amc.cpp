// libFuzzer target: AMC text -> parse_amc against one fixed real skeleton, the CMU subject
// 07 ASF (or the file MOTEX_FUZZ_ASF names), read once at start-up.
#include <cstdlib>
#include <optional>

#include "core/io/asf_amc.h"
#include "fuzz_support.h"

using namespace motex;

namespace {

std::optional<AsfSkeleton> g_skeleton;

std::string skeleton_path() {
    if (const char* path = std::getenv("MOTEX_FUZZ_ASF")) return path;
    return std::string(MOTEX_MOCAP_DIR) + "/cmu-amc/mocapPlayer/07-walk.asf";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const std::string path = skeleton_path();
    Result<AsfSkeleton> asf = load_asf(path);
    if (!asf) {
        std::fprintf(stderr, "fuzz_amc: %s\n", asf.error().to_string().c_str());
        std::exit(2);
    }
    g_skeleton = std::move(asf).value();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Result<Motion> motion = parse_amc(fuzz::as_text(data, size), "fuzz.amc", *g_skeleton);
    if (!motion) {
        fuzz::expect(!motion.error().message.empty(), "an error without a message");
        return 0;
    }
    fuzz::expect(motion->validate().ok(), "parse_amc accepted an invalid motion");
    fuzz::expect(motion->frame_count() >= 1, "parse_amc accepted a motion without frames");
    fuzz::expect(motion->frames.allFinite(), "parse_amc gave non-finite values");
    return 0;
}
