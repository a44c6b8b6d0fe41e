// libFuzzer target: ASF text -> parse_asf. An accepted skeleton must be valid (parents
// before children, unique names, columns in order).
#include "core/io/asf_amc.h"
#include "fuzz_support.h"

using namespace motex;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Result<AsfSkeleton> asf = parse_asf(fuzz::as_text(data, size), "fuzz.asf");
    if (!asf) {
        fuzz::expect(!asf.error().message.empty(), "an error without a message");
        return 0;
    }
    fuzz::expect(asf->skeleton.validate().ok(), "parse_asf accepted an invalid skeleton");
    fuzz::expect(asf->skeleton.joint_count() >= 1, "parse_asf gave a skeleton without a root");
    return 0;
}
