#include "app/cli/quality.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/analysis/metrics_json.h"

namespace motex::cli {

MotionMetrics output_metrics(const std::vector<Motion>& inputs, const SynthesisResult& result) {
    MetricsOptions options;
    for (const Motion& input : inputs) options.inputs.push_back(&input);
    options.provenance = &result.output.provenance;
    options.seam_frames = result.output.seams;
    return compute_metrics(result.motion, options);
}

nlohmann::json cleanup_json(const CleanupReport& report) {
    const auto foot = [](const FootCleanup& f) {
        return nlohmann::json{{"contacts_locked", f.contacts_locked},
                              {"frames_changed", f.frames_changed},
                              {"unreachable_frames", f.unreachable_frames},
                              {"max_pin_error_mm", f.max_pin_error_mm},
                              {"reverted", f.reverted}};
    };
    return {{"before", metrics_json(report.before)},
            {"after", metrics_json(report.after)},
            {"jerk_mean_ratio", report.jerk_mean_ratio},
            {"jerk_p99_ratio", report.jerk_p99_ratio},
            {"smoothing_s", report.smoothing_seconds},
            {"left", foot(report.left)},
            {"right", foot(report.right)}};
}

void print_single_example(const SingleExampleMetrics& m) {
    fmt::print("  single-ex.  coverage {:.1f}%, global diversity {:.3f}, local diversity {:.3f}", 100.0 * m.coverage,
               m.global_diversity, m.local_diversity);
    if (m.inter_diversity) fmt::print(", inter diversity {:.4f}", *m.inter_diversity);
    fmt::print(" ({} joints + {} contacts at {:g} fps)\n", m.joints.size(), m.contact_joints.size(), m.fps);
}

void print_quality(const MotionMetrics& m) {
    if (m.skate)
        fmt::print(
            "  foot skate  {:.4f} of frames (GMD), swing-foot drag {:.4f}, refined {:.4f}, sliding {:.3f} mm/frame\n",
            m.skate->ratio, m.skate->swing_drag_ratio, m.skate->refined_ratio, m.skate->sliding_mm);
    fmt::print("  jerk        mean {:.1f} m/s^3, p99 {:.1f} m/s^3\n", m.jerk.mean_m_s3, m.jerk.p99_m_s3);
    if (!m.seams.empty()) {
        const auto worst = std::max_element(m.seams.begin(), m.seams.end(),
                                            [](const SeamJerk& a, const SeamJerk& b) { return a.ratio < b.ratio; });
        int above = 0;
        for (const SeamJerk& s : m.seams) above += s.ratio > 1.0 ? 1 : 0;
        fmt::print("  seams       {}, worst jerk {:.2f}x the input's p99 (frame {}), {} above it\n", m.seams.size(),
                   worst->ratio, worst->frame, above);
    }
    if (m.coverage) fmt::print("  coverage    {:.3f} of the input's 30-frame windows\n", m.coverage->ratio);
    if (m.single_example) print_single_example(*m.single_example);
    if (m.novelty)
        fmt::print("  verbatim    longest run {} frames ({:.2f} s)\n", m.novelty->longest_run_frames,
                   m.novelty->longest_run_s);
    const StrideStats& s = m.strides.touchdown;
    fmt::print("  strides     {} of {:.1f} frames, {:.3f} m\n", s.count, s.mean_frames, s.mean_length_m);
    for (const std::string& note : m.notes) fmt::print("  note        {}\n", note);
}

}  // namespace motex::cli
