#pragma once
// The single-example evaluation of GANimator (Li et al. 2022), SinMDM (Raab et al. 2024) and
// GenMM (Li et al. 2023), as their evaluation code computes it (issue 16, "Metrics faithful
// to their papers"): coverage, global, local and inter-sample diversity of outputs
// synthesized from one or a few input clips.
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct SingleExampleParams {
    double fps = 30.0;                // evaluation rate: a clip is taken every round(fps_clip / fps)-th frame
    int coverage_window = 30;         // frames of the input windows coverage looks for
    double coverage_threshold = 2.0;  // a window is covered when its best match costs less (per frame)
    int min_segment = 30;             // global diversity: shortest segment copied from an input
    int local_window = 15;            // local diversity: frames of the output windows
    // Foot contact channel: 1 when the foot joint moved less than this since the previous
    // evaluated frame (GANimator: 0.018 m per frame at 30 fps).
    double contact_speed_m_s = 0.54;
};

// The figures of one output.
struct SingleExampleScores {
    double coverage = 0.0;          // share of the inputs' windows matched below the threshold
    double global_diversity = 0.0;  // cheapest split into copied segments, cost per frame
    double local_diversity = 0.0;   // mean best-match cost per frame of the output's windows
};

struct SingleExampleMetrics {
    double coverage = 0.0;  // means over the outputs of their scores
    double global_diversity = 0.0;
    double local_diversity = 0.0;
    std::optional<double> inter_diversity;  // with two outputs or more
    std::vector<SingleExampleScores> per_output;
    std::vector<std::string> joints;          // the joints whose rotations are compared
    std::vector<std::string> contact_joints;  // the foot joints whose contact channels are added
    int features = 0;                         // per-frame feature count: 6 per joint + contacts
    double fps = 0.0;                         // the rate of the evaluated frames (of the first output)
    std::vector<int> input_frames;            // evaluated frames per input
    std::vector<int> output_frames;           // evaluated frames per output
};

// The per-frame features: for every joint (end sites excepted) the first two rows of its
// local rotation matrix, then a contact channel (0 or 1) per foot joint motex finds (ankle
// and toe of each foot; none when find_feet fails); the root position is dropped. One row per
// evaluated frame (every `step`-th frame). GANimator's MotionData with repr6d and contacts.
Eigen::MatrixXd single_example_features(const Motion& motion, int step, double contact_speed_m_s);

// Every metric of the outputs against the inputs (all motions on one skeleton: the same
// joint names in the same order). With L output frames, L_k frames of input k and F
// features, per frame cost c(t, s) = || out_t - in_s || (plain L2, not squared), a window's
// cost the mean of c along its aligned diagonal:
//   coverage: share of the input windows of coverage_window frames (starts 0 .. L_k - w - 1,
//             the reference code's range) whose best match anywhere in the output costs
//             less than coverage_threshold.
//   global diversity: the cheapest split of the output into segments of at least
//             min_segment frames, each copied from a stretch of one input, the total cost
//             of the segments divided by L (the reference's dynamic programme, computed
//             here with an alignment-end recurrence in O(L x L_k) time and memory instead
//             of the reference's O(L^2 x L_k)).
//   local diversity: mean over the output windows of local_window frames (starts 0 .. L -
//             w - 1) of their best match in any input.
//   inter diversity: mean over outputs i of || S_i - S_{i-1} ||_F / frames (cyclic, as
//             SinMDM's evaluation takes it), over the frames all outputs have.
// Matches never span two inputs (the reference concatenates them). Fails when there is no
// input or output, a skeleton differs, or a motion is shorter than a window at the
// evaluation rate.
Result<SingleExampleMetrics> measure_single_example(const std::vector<const Motion*>& inputs,
                                                    const std::vector<const Motion*>& outputs,
                                                    const SingleExampleParams& params = {});

// The frame step that brings `clip_fps` closest to `fps` (at least 1): 120 -> 30 gives 4.
int evaluation_step(double clip_fps, double fps);

}  // namespace motex
