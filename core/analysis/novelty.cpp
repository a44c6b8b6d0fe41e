#include "core/analysis/novelty.h"

#include <algorithm>

namespace motex {

int longest_replay_run(const Provenance& provenance) {
    const Eigen::Index frames = provenance.frame.rows();
    if (frames == 0) return 0;
    int best = 1, run = 1;
    for (Eigen::Index t = 1; t < frames; ++t) {
        bool advances = true;
        for (Eigen::Index x = 0; x < provenance.frame.cols() && advances; ++x)
            advances = provenance.clip(t, x) >= 0 && provenance.clip(t, x) == provenance.clip(t - 1, x) &&
                       provenance.frame(t, x) == provenance.frame(t - 1, x) + 1;
        run = advances ? run + 1 : 1;
        best = std::max(best, run);
    }
    return best;
}

}  // namespace motex
