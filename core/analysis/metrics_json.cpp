#include "core/analysis/metrics_json.h"

namespace motex {

namespace {

template <class T>
nlohmann::json optional_json(const std::optional<T>& part) {
    return part ? metrics_json(*part) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json metrics_json(const FootSkate& skate) {
    return {
        {"foot_skate_ratio", skate.ratio},
        {"skating_frames", skate.skating_frames},
        {"left_foot_skate_ratio", skate.left_ratio},
        {"right_foot_skate_ratio", skate.right_ratio},
        {"swing_foot_drag_ratio", skate.swing_drag_ratio},
        {"swing_drag_frames", skate.swing_drag_frames},
        {"foot_skate_refined_ratio", skate.refined_ratio},
        {"refined_skating_frames", skate.refined_skating_frames},
        {"left_foot_skate_refined_ratio", skate.left_refined_ratio},
        {"right_foot_skate_refined_ratio", skate.right_refined_ratio},
        {"foot_sliding_mm", skate.sliding_mm},
        {"left_foot_sliding_mm", skate.left_sliding_mm},
        {"right_foot_sliding_mm", skate.right_sliding_mm},
    };
}

nlohmann::json metrics_json(const Jerk& jerk) {
    return {
        {"mean_jerk_m_s3", jerk.mean_m_s3},
        {"p99_jerk_m_s3", jerk.p99_m_s3},
        {"max_jerk_m_s3", jerk.max_m_s3},
        {"jerk_windows", jerk.per_frame.size()},
    };
}

nlohmann::json metrics_json(const SeamJerk& seam) {
    return {{"frame", seam.frame}, {"jerk_m_s3", seam.jerk_m_s3}, {"ratio_to_reference_p99", seam.ratio}};
}

nlohmann::json metrics_json(const Coverage& coverage) {
    return {
        {"coverage_ratio", coverage.ratio},
        {"per_input_coverage_ratio", coverage.per_input},
        {"windows", coverage.windows},
        {"median_distance_to_chance", coverage.median_distance},
        {"threshold_weighted_sq", coverage.threshold},
    };
}

nlohmann::json metrics_json(const Novelty& novelty) {
    return {{"longest_replay_frames", novelty.longest_run_frames}, {"longest_replay_s", novelty.longest_run_s}};
}

nlohmann::json metrics_json(const StrideStats& strides) {
    return {
        {"count", strides.count},
        {"mean_period_frames", strides.mean_frames},
        {"std_period_frames", strides.std_frames},
        {"mean_period_s", strides.mean_seconds},
        {"mean_length_m", strides.mean_length_m},
        {"std_length_m", strides.std_length_m},
    };
}

nlohmann::json metrics_json(const CyclePeriod& period) {
    return {
        {"found", period.found},
        {"period_frames", period.frames},
        {"period_s", period.seconds},
        {"score", period.score},
    };
}

nlohmann::json metrics_json(const StrideMetrics& strides) {
    return {{"touchdown", metrics_json(strides.touchdown)}, {"autocorrelation", metrics_json(strides.autocorrelation)}};
}

nlohmann::json metrics_json(const SingleExampleMetrics& single) {
    nlohmann::json per_output = nlohmann::json::array();
    for (const SingleExampleScores& s : single.per_output)
        per_output.push_back({{"coverage", s.coverage},
                              {"global_diversity", s.global_diversity},
                              {"local_diversity", s.local_diversity}});
    nlohmann::json json = {
        {"coverage", single.coverage},
        {"global_diversity", single.global_diversity},
        {"local_diversity", single.local_diversity},
        {"per_output", per_output},
        {"joints", {{"count", single.joints.size()}, {"names", single.joints}}},
        {"contact_joints", single.contact_joints},
        {"features", single.features},
        {"frames", {{"inputs", single.input_frames}, {"outputs", single.output_frames}}},
        {"fps", single.fps},
    };
    if (single.inter_diversity) json["inter_diversity"] = *single.inter_diversity;
    return json;
}

nlohmann::json metrics_json(const MotionMetrics& metrics) {
    nlohmann::json seams = nlohmann::json::array();
    for (const SeamJerk& s : metrics.seams) seams.push_back(metrics_json(s));
    return {
        {"frames", metrics.frames},
        {"fps", metrics.fps},
        {"duration_s", metrics.duration_s},
        {"foot_skate", optional_json(metrics.skate)},
        {"jerk", metrics_json(metrics.jerk)},
        {"reference_p99_jerk_m_s3", metrics.reference_p99_m_s3},
        {"seams", seams},
        {"coverage", optional_json(metrics.coverage)},
        {"single_example", optional_json(metrics.single_example)},
        {"novelty", optional_json(metrics.novelty)},
        {"strides", metrics_json(metrics.strides)},
        {"notes", metrics.notes},
        {"elapsed_ms", metrics.elapsed_ms},
    };
}

}  // namespace motex
