// bench_memory: makes the very long inputs of issue 5 "Under load" (scripts/memory.sh measures
// what motex-cli does with them).
//   bench_memory long-walk OUT.bvh [--minutes M]
// writes a walk of M minutes (default 60) at 120 fps: the CMU subject-07 BVH walks (07_01,
// 07_03, 07_05; rest frames left out) one after another, over and over, with the root
// continuing (their textures, root motion as local deltas, are concatenated and integrated
// again), so the character keeps walking instead of jumping back to each take's start.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/motion_file.h"
#include "core/resample.h"
#include "core/texture.h"

using namespace motex;

namespace {

constexpr double kFps = 120.0;
const char* const kWalks[] = {"07_01", "07_03", "07_05"};

Result<std::vector<Texture>> load_walk_textures() {
    std::vector<Texture> textures;
    for (const char* name : kWalks) {
        const std::string path = std::string(MOTEX_MOCAP_DIR) + "/cmu-bvh/motion-viewer/" + name + ".bvh";
        Result<Motion> walk = load_motion(path, LoadOptions{"", 0.0, true});
        if (!walk) return walk.error();
        textures.push_back(make_texture(walk->fps == kFps ? *walk : resample(*walk, kFps)));
    }
    return textures;
}

// `frames` rows of the walks' textures in turn, starting where the first walk starts.
Texture concatenate(const std::vector<Texture>& walks, long frames) {
    Texture out = walks.front();
    out.values.resize(frames, walks.front().column_count());
    long row = 0;
    for (std::size_t w = 0; row < frames; w = (w + 1) % walks.size()) {
        const long take = std::min<long>(walks[w].frame_count(), frames - row);
        out.values.middleRows(row, take) = walks[w].values.topRows(take);
        row += take;
    }
    return out;
}

int make_long_walk(const std::string& output, double minutes) {
    Result<std::vector<Texture>> walks = load_walk_textures();
    if (!walks) {
        std::fprintf(stderr, "%s\n", walks.error().to_string().c_str());
        return 1;
    }
    Result<Motion> first =
        load_motion(std::string(MOTEX_MOCAP_DIR) + "/cmu-bvh/motion-viewer/07_01.bvh", LoadOptions{"", 0.0, true});
    if (!first) return 1;
    first->fps = kFps;
    const long frames = std::lround(minutes * 60.0 * kFps);
    Motion motion = make_motion(concatenate(*walks, frames), *first);
    motion.unwrap_angles();  // the joins between takes may step by a turn
    motion.warnings.clear();
    if (Status saved = save_motion(motion, output); !saved) {
        std::fprintf(stderr, "%s\n", saved.error().to_string().c_str());
        return 1;
    }
    std::printf("wrote %s: %d frames (%.1f min) at %.0f fps, %d channels\n", output.c_str(), motion.frame_count(),
                motion.duration() / 60.0, motion.fps, motion.channel_count());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 3 && std::strcmp(argv[1], "long-walk") == 0) {
        double minutes = 60.0;
        if (argc >= 5 && std::strcmp(argv[3], "--minutes") == 0) minutes = std::atof(argv[4]);
        if (!(minutes > 0.0 && minutes <= 600.0)) {
            std::fprintf(stderr, "bench_memory: expected --minutes between 0 and 600\n");
            return 2;
        }
        return make_long_walk(argv[2], minutes);
    }
    std::fprintf(stderr, "usage: bench_memory long-walk OUT.bvh [--minutes M]\n");
    return 2;
}
