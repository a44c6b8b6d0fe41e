#pragma once
// Quality metrics of a motion, input or output (DESIGN.md "Analysis"; issue "Synthesis
// engine", Metrics): foot skate and sliding, jerk and seam jerk, coverage and novelty,
// strides. Everything an animator needs to tell whether a synthesized walk is good.
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/contacts.h"
#include "core/analysis/diversity.h"
#include "core/analysis/feet.h"
#include "core/analysis/strides.h"
#include "core/error.h"
#include "core/fk.h"
#include "core/motion.h"
#include "core/texture.h"

namespace motex {

// Foot skate (thresholds in metres, converted with motion.unit).
struct SkateParams {
    double contact_height_m = 0.05;  // a foot joint this close to the ground counts as in contact
    double skate_speed_m_s = 0.5;    // ... and skates when it moves faster than this horizontally
    int box_filter_frames = 5;       // the per-frame skating flag is box-filtered over this many frames
    double slide_height_m = 0.033;   // H of the sliding weight 2 - 2^(h/H) (0 above H)
};

struct FootSkate {
    int skating_frames = 0;   // frames where either foot skates (after the box filter)
    double ratio = 0.0;       // skating_frames / (T - 1)
    double sliding_mm = 0.0;  // sum over frames and feet of horizontal travel x (2 - 2^(h/H)), / T x 1000
    double left_ratio = 0.0, right_ratio = 0.0;
    double left_sliding_mm = 0.0, right_sliding_mm = 0.0;
};

// The foot-skate ratio and sliding of `motion` (poses = its forward kinematics). The ground
// is estimate_ground_height (core/analysis/contacts.h). A motion of fewer than 2 frames
// gives zeros.
// Per step t-1 -> t and foot: the foot's lowest joint at frame t, the lower of ankle and toe
// (a heel strike puts the ankle down first and a push-off leaves only the toe, and an ankle
// alone stands some centimetres up with the sole flat, which would eat most of the 5 cm
// band and all of H), at height h above the ground along motion.up_axis (metres), moving
// d metres horizontally since frame t-1 (the same joint at both frames).
//   skating: h < contact_height_m and d * fps > skate_speed_m_s; the per-step flags are
//            box-filtered (majority over box_filter_frames), so one noisy frame neither
//            starts nor breaks a skate. ratio = steps where either foot skates / (T - 1).
//   sliding: sum over steps and feet of d * (2 - 2^(h/H)) for h <= H (0 above), / T x 1000:
//            millimetres of weighted slide per frame.
FootSkate measure_foot_skate(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                             const SkateParams& params = {});

// The per-step flags behind measure_foot_skate (after the box filter): flags[t - 1] is the
// step from frame t - 1 to t. What the foot cleanup pins besides the detected contacts.
struct SkatingSteps {
    std::vector<bool> left, right;  // T - 1 entries each (empty below 2 frames)
};
SkatingSteps skating_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                           const SkateParams& params = {});

// ---------------------------------------------------------------------------------------
// Smoothness, coverage, novelty, strides, and compute_metrics over all of them.
// ---------------------------------------------------------------------------------------

// Jerk: the third finite difference of every joint's world position,
//     j_t = (p[t+3] - 3 p[t+2] + 3 p[t+1] - p[t]) * fps^3 (m/s^3, via motion.unit),
// one value per window of four frames t..t+3 (T - 3 windows).
struct Jerk {
    std::vector<double> per_frame;  // per window start t: mean over joints of |j_t| (m/s^3)
    double mean_m_s3 = 0.0;         // mean over all joints and windows (= mean of per_frame)
    double p99_m_s3 = 0.0;          // 99th percentile of per_frame
    double max_m_s3 = 0.0;
};

// The jerk of a pose track of a motion at `fps` and `metres_per_unit`. Fewer than 4 frames
// (or a frame rate or unit that is not positive) gives an empty per_frame and zeros.
Jerk measure_jerk(const PoseTrack& poses, double fps, double metres_per_unit);

struct SeamJerk {
    int frame = 0;           // the seam's output frame
    double jerk_m_s3 = 0.0;  // max of per_frame over the windows that contain the frame (t in [frame-3, frame])
    double ratio = 0.0;      // jerk_m_s3 / reference p99 (0 when the reference is not positive)
};

// The jerk at each seam frame, against a reference p99 (the input's). Frames outside the
// motion give jerk 0.
std::vector<SeamJerk> seam_jerks(const Jerk& jerk, const std::vector<int>& seam_frames, double reference_p99);

// Coverage: how much of the input(s) the output reproduces somewhere. Every window of
// `window` frames of every input (all starts) is compared with every window of the output
// by the mean per-frame squared weighted texture distance
//     d = 1/n sum_k || (in[i+k] - out[j+k]) .* w ||^2, w = texture_column_weights(inputs),
// and is covered when min_j d <= close_fraction * 2 S, where S is the inputs' weighted
// variance (mean over frames of ||(x - mean) .* w||^2), so 2 S is the mean squared distance
// between two frames drawn at random from the inputs: "close" means that many times closer
// than chance, in the inputs' own scale whatever the units and channel counts. 0.05 (an RMS
// distance a fifth of chance's): a patch output of CMU 07_05 covers 88-93% of it, while
// another slow-walk take of the same subject (07_04) lies at a median 0.11 and a run or a
// dance beyond 1.
struct CoverageParams {
    int window_frames = 30;  // 1..600
    double close_fraction = 0.05;
};

struct Coverage {
    double ratio = 0.0;             // covered windows / all windows, over all inputs
    std::vector<double> per_input;  // the same per input (0 for an input shorter than the window)
    int windows = 0;                // input windows compared
    double median_distance = 0.0;   // median over input windows of min_j d / (2 S)
    double threshold = 0.0;         // close_fraction * 2 S, in weighted units squared
};

// Fails (message "expected ...") when the textures have different columns, there is no
// input, or the output is shorter than the window. Cost: one matrix product per input
// (frames_in x columns x frames_out) plus diagonal running sums, in blocks of input rows.
Result<Coverage> measure_coverage(const Texture& output, const std::vector<Texture>& inputs,
                                  const CoverageParams& params = {});

// Novelty: the longest verbatim run of the provenance (longest_replay_run, core/analysis/novelty.h).
struct Novelty {
    int longest_run_frames = 0;
    double longest_run_s = 0.0;
};

struct StrideMetrics {
    StrideStats touchdown;        // stride_statistics over the right-foot touchdown strides
    CyclePeriod autocorrelation;  // detect_cycle_period of the frame image
};

struct MetricsOptions {
    std::vector<const Motion*> inputs;       // optional: the clips synthesized from (coverage, jerk reference)
    const Provenance* provenance = nullptr;  // optional: novelty
    std::vector<int> seam_frames;            // optional: seam jerk
    double jerk_reference_p99 = 0.0;         // > 0 overrides the inputs' pooled p99
    FootNames feet;                          // overrides of the foot search
    SkateParams skate;
    ContactParams contacts;
    CoverageParams coverage;
    SingleExampleParams single_example;
};

struct MotionMetrics {
    int frames = 0;
    double fps = 0.0;
    double duration_s = 0.0;
    std::optional<FootSkate> skate;  // absent when the feet cannot be found
    Jerk jerk;
    double reference_p99_m_s3 = 0.0;  // the p99 seam ratios are against (0: none)
    std::vector<SeamJerk> seams;
    std::optional<Coverage> coverage;  // absent without inputs or when they do not fit
    std::optional<Novelty> novelty;    // absent without provenance
    StrideMetrics strides;             // touchdown count 0 when the feet cannot be found
    std::vector<std::string> notes;    // why a part is absent
    double elapsed_ms = 0.0;           // time compute_metrics took
    // GANimator's coverage and diversities against the inputs (core/analysis/diversity.h);
    // absent without inputs or when they do not fit.
    std::optional<SingleExampleMetrics> single_example;
};

// All metrics of one motion (FK once, feet found once). Never fails: a part that cannot be
// measured is left absent and `notes` says why.
MotionMetrics compute_metrics(const Motion& motion, const MetricsOptions& options = {});

}  // namespace motex
