// Prints the quality metrics (core/analysis/metrics.h) of five real walks: the GMD foot-skate
// ratio, the swing-foot drag, motex's refined skate, sliding, the joints that stand for the feet, mean and 99th
// percentile jerk, and the time compute_metrics took. It measures and prints, it does not judge (tests/test_metrics.cpp
// asserts the behaviour).
#include <cstdio>
#include <string>

#include "core/analysis/metrics.h"
#include "core/io/motion_file.h"

using namespace motex;

namespace {

struct Clip {
    const char* path;
    const char* asf;
    bool tpose;  // the 2008 cgspeed conversions start with a synthetic T-pose frame (mocap README, Traps)
};

const Clip kClips[] = {
    {"cmu-bvh/motion-viewer/07_05.bvh", "", true},
    {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", "", true},
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", "", false},
    {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", false},
    {"bvh-dialects/games-105/walk_forward.bvh", "", false},
};

const char* joint_name(const Motion& motion, int joint) {
    return joint >= 0 ? motion.skeleton.joints[size_t(joint)].name.c_str() : "-";
}

std::string mocap(const std::string& relative) { return std::string(MOTEX_MOCAP_DIR) + "/" + relative; }

}  // namespace

int main() {
    for (const Clip& clip : kClips) {
        LoadOptions options;
        if (*clip.asf) options.asf = mocap(clip.asf);
        Result<Motion> loaded = load_motion(mocap(clip.path), options);
        if (!loaded) {
            std::fprintf(stderr, "%s\n", loaded.error().to_string().c_str());
            return 1;
        }
        Motion& motion = *loaded;
        if (clip.tpose) motion.frames = FrameImage(motion.frames.bottomRows(motion.frames.rows() - 1));
        const MotionMetrics r = compute_metrics(motion);
        if (!r.skate) {
            std::printf("%s: no feet found, jerk mean %.0f p99 %.0f m/s^3, %.1f ms\n", clip.path, r.jerk.mean_m_s3,
                        r.jerk.p99_m_s3, r.elapsed_ms);
            continue;
        }
        const Result<Feet> feet = find_feet(motion.skeleton);
        std::printf(
            "%s (%.0f fps, feet %s/%s): GMD skate %.4f swing drag %.4f refined skate %.4f sliding %.3f mm mean jerk "
            "%.0f p99 %.0f m/s^3, %.1f ms\n",
            clip.path, motion.fps, joint_name(motion, feet->left.toe), joint_name(motion, feet->right.toe),
            r.skate->ratio, r.skate->swing_drag_ratio, r.skate->refined_ratio, r.skate->sliding_mm, r.jerk.mean_m_s3,
            r.jerk.p99_m_s3, r.elapsed_ms);
    }
    return 0;
}
