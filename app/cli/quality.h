#pragma once
// The metrics motex-cli reports for inputs and outputs (core/analysis/metrics.h), as JSON and text.
#include <nlohmann/json.hpp>
#include <vector>

#include "core/analysis/metrics.h"
#include "core/synth/synthesis.h"

namespace motex::cli {

// The metrics of a synthesized motion: against its inputs (coverage, the inputs' jerk p99
// for the seams), with its provenance (novelty) and seams.
MotionMetrics output_metrics(const std::vector<Motion>& inputs, const SynthesisResult& result);

// The cleanup's before/after skate and what it locked.
nlohmann::json cleanup_json(const CleanupReport& report);

// One line: GANimator's coverage and global, local (and inter) diversity, with the joint set.
void print_single_example(const SingleExampleMetrics& metrics);

// A few lines: skate, sliding, jerk, seams, coverage, novelty, strides.
void print_quality(const MotionMetrics& metrics);

}  // namespace motex::cli
