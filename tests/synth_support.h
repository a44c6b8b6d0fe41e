#pragma once
// What the tests of the per-sample methods (pixel, joint) measure alike on an output.
#include "core/synth/method_output.h"

namespace motex::test {

// How often a column's source does not continue, per 100 output frames after the seed block,
// averaged over the columns.
inline double column_jumps_per_100_frames(const MethodOutput& o, int seed_frames) {
    long long jumps = 0;
    const Provenance& p = o.provenance;
    for (Eigen::Index c = 0; c < p.frame.cols(); ++c)
        for (Eigen::Index t = seed_frames; t < p.frame.rows(); ++t)
            jumps += p.clip(t, c) != p.clip(t - 1, c) || p.frame(t, c) != p.frame(t - 1, c) + 1 ? 1 : 0;
    return 100.0 * static_cast<double>(jumps) / static_cast<double>(p.frame.cols() * (p.frame.rows() - seed_frames));
}

}  // namespace motex::test
