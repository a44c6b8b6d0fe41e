// libFuzzer target: BVH text -> parse_bvh. An accepted file must give a valid motion that
// writes and reads back with the same shape and names (the writer walks the same hierarchy).
#include "core/io/bvh.h"
#include "fuzz_support.h"

using namespace motex;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Result<Motion> motion = parse_bvh(fuzz::as_text(data, size), "fuzz.bvh");
    if (!motion) {
        fuzz::expect(!motion.error().message.empty(), "an error without a message");
        return 0;
    }
    fuzz::expect(motion->validate().ok(), "parse_bvh accepted an invalid motion");
    fuzz::expect(motion->frames.cols() == motion->skeleton.channel_count(), "frame image width != channel count");
    // Whatever the reader accepts, the writer writes and the reader takes back unchanged.
    fuzz::expect(check_bvh_writable(*motion).ok(), "parse_bvh accepted a motion save_bvh refuses");
    Result<Motion> back = parse_bvh(write_bvh(*motion), "fuzz-written.bvh");
    fuzz::expect(back.ok(), "write_bvh wrote a file parse_bvh rejects");
    for (int j = 0; j < motion->skeleton.joint_count() && j < back->skeleton.joint_count(); ++j)
        fuzz::expect(back->skeleton.joints[j].name == motion->skeleton.joints[j].name,
                     "BVH round trip changed a joint name");
    fuzz::expect(back->skeleton.joint_count() == motion->skeleton.joint_count(),
                 "BVH round trip changed the joint count");
    fuzz::expect(back->frame_count() == motion->frame_count(), "BVH round trip changed the frame count");
    fuzz::expect(back->channel_count() == motion->channel_count(), "BVH round trip changed the channel count");
    return 0;
}
