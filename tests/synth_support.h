#pragma once
// What the tests of the per-sample methods (pixel, joint) measure alike on an output.
#include <algorithm>
#include <catch2/catch.hpp>

#include "core/analysis/metrics.h"
#include "core/synth/method_output.h"
#include "core/synth/synthesis.h"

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

// The transition the tests' jerk figures were measured with (the default is off).
constexpr double kTransitionSeconds = 0.2;

// Jerk of a walk grown from `input` (default settings, 1200 frames, seed 1) with `transition`
// seconds, against the input's: mean and 99th percentile as ratios, and the share of seams above
// the input's p99.
struct JerkFigures {
    double mean_ratio = 0.0, p99_ratio = 0.0, seams_above = 0.0;
};

inline JerkFigures walk_jerk(const Motion& input, Method method, double transition) {
    SynthesisSettings settings;
    settings.method = method;
    settings.transition = transition;
    const Result<SynthesisResult> result = synthesize({input}, settings);
    REQUIRE(result.ok());
    const MotionMetrics in = compute_metrics(input);
    MetricsOptions options;
    options.inputs = {&input};
    options.seam_frames = result->output.seams;
    const MotionMetrics out = compute_metrics(result->motion, options);
    const auto above =
        std::count_if(out.seams.begin(), out.seams.end(), [](const SeamJerk& s) { return s.ratio > 1.0; });
    return {out.jerk.mean_m_s3 / in.jerk.mean_m_s3, out.jerk.p99_m_s3 / in.jerk.p99_m_s3,
            out.seams.empty() ? 0.0 : static_cast<double>(above) / static_cast<double>(out.seams.size())};
}

}  // namespace motex::test
