// Times the overlap search of patch synthesis (core/synth/join.h) over all subject-07 walks
// (cmu-amc/mocapPlayer/07_*-walk.amc, about 3500 frames at 120 fps) and over the same set
// repeated 2x, 4x, 8x, to show how it grows with input size. Budget: <= 20 ms per search at 1x.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/motion_file.h"
#include "core/synth/join.h"
#include "core/synth/patch.h"

using namespace motex;

namespace {

const char* const kSubject07[] = {"07_01", "07_02", "07_04", "07_05", "07_06", "07_07", "07_08", "07_09", "07_10"};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main() {
    const std::string dir = std::string(MOTEX_MOCAP_DIR) + "/cmu-amc/mocapPlayer/";
    std::vector<Texture> walks;
    for (const char* name : kSubject07) {
        Result<Motion> m = load_motion(dir + name + "-walk.amc", {dir + "07-walk.asf"});
        if (!m) {
            std::fprintf(stderr, "%s\n", m.error().to_string().c_str());
            return 1;
        }
        walks.push_back(make_texture(*m));
    }
    const int overlap = PatchParams{}.overlap;
    std::printf("overlap search, n = %d frames, %d columns\n", overlap, walks.front().column_count());
    std::printf("%6s %8s %12s %12s %10s\n", "size", "frames", "build ms", "search ms", "ratio");
    double base = 0.0;
    for (int copies : {1, 2, 4, 8}) {
        std::vector<Texture> inputs;
        for (int c = 0; c < copies; ++c) inputs.insert(inputs.end(), walks.begin(), walks.end());
        int frames = 0;
        for (const Texture& t : inputs) frames += t.frame_count();

        const auto t0 = std::chrono::steady_clock::now();
        OverlapSearch search(inputs, texture_column_weights(inputs), overlap);
        const auto t1 = std::chrono::steady_clock::now();
        // Tails from different places, as patch synthesis asks for them.
        std::vector<double> times;
        double checksum = 0.0;
        for (int i = 0; i < 50; ++i) {
            const Texture& from = walks[static_cast<size_t>(i) % walks.size()];
            const int at = (i * 37) % (from.frame_count() - overlap);
            const auto s0 = std::chrono::steady_clock::now();
            const std::vector<Eigen::VectorXd>& d = search.search(from.values.middleRows(at, overlap));
            const auto s1 = std::chrono::steady_clock::now();
            checksum += d.front()[0];
            times.push_back(std::chrono::duration<double, std::milli>(s1 - s0).count());
        }
        const double ms = median(times);
        if (copies == 1) base = ms;
        std::printf("%5dx %8d %12.2f %12.3f %10.2f%s\n", copies, frames,
                    std::chrono::duration<double, std::milli>(t1 - t0).count(), ms, ms / base,
                    copies == 1 ? (ms <= 20.0 ? "   (<= 20 ms: ok)" : "   (OVER the 20 ms budget)") : "");
        if (checksum < 0.0) std::printf("negative distance?\n");
    }
    return 0;
}
