#pragma once
// The metrics as JSON (nlohmann::json) for the CLI's reports and the app's metrics panel.
// Keys are snake_case and carry their unit: "foot_sliding_mm", "mean_jerk_m_s3", "_s",
// "_frames", "_m"; ratios are plain numbers in [0, 1] (or a multiple, for seam ratios).
#include <nlohmann/json.hpp>

#include "core/analysis/metrics.h"

namespace motex {

nlohmann::json metrics_json(const FootSkate& skate);
// Without the per-frame series (that is a plot, not a figure).
nlohmann::json metrics_json(const Jerk& jerk);
nlohmann::json metrics_json(const SeamJerk& seam);
nlohmann::json metrics_json(const Coverage& coverage);
// "coverage", "global_diversity", "local_diversity", "inter_diversity" (with several outputs),
// the joint set, frames and fps.
nlohmann::json metrics_json(const SingleExampleMetrics& single);
nlohmann::json metrics_json(const Novelty& novelty);
nlohmann::json metrics_json(const StrideStats& strides);
nlohmann::json metrics_json(const CyclePeriod& period);
nlohmann::json metrics_json(const StrideMetrics& strides);
// Every part; absent parts are null, and "notes" says why.
nlohmann::json metrics_json(const MotionMetrics& metrics);

}  // namespace motex
