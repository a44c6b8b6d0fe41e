#pragma once
// Correlation between degrees of freedom (paper Sec. 4) and the foot-slide detector the
// paper proposes (Sec. 6).
#include <vector>

#include "core/analysis/feet.h"
#include "core/eigen.h"
#include "core/fk.h"

namespace motex {

// Pearson correlation of every pair of columns of `values` (frames x columns). A constant
// column correlates 0 with everything (1 with itself), never NaN. Symmetric, unit diagonal.
Eigen::MatrixXd pearson_correlation(const Eigen::Ref<const Eigen::MatrixXd>& values);

struct CorrelationPair {
    int a = 0, b = 0;
    double rho = 0.0;
};
// The `count` pairs (a < b) with the largest |rho|.
std::vector<CorrelationPair> top_correlations(const Eigen::MatrixXd& rho, int count);

// The paper's proposed detector: per frame, the Pearson correlation between the horizontal
// velocity of a foot and that of the root over a centred window of `window` frames. A foot
// in stance moves against the root (correlation low or negative); a sliding planted foot
// drifts with it. Returns one value per frame for each foot.
struct FootSlideSignal {
    std::vector<double> left, right;
};
FootSlideSignal foot_slide_correlation(const Motion& motion, const PoseTrack& poses, const Feet& feet, int window = 15);

}  // namespace motex
