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

// Foot skate, three figures (thresholds in metres and seconds, converted with motion.unit and
// motion.fps, so a clip in centimetres at 120 fps reads like one in metres at 30 fps).
//
// GMD foot-skate ratio (Guided Motion Diffusion, Karunratanakul et al. 2023, the
// calculate_skating_ratio of their evaluation code), exactly: per step t -> t+1 and foot, the
// foot joint is in contact when it is below contact_height_m at both frames, and skates when in
// contact and its horizontal speed |p[t+1] - p[t]| * fps exceeds skate_speed_m_s both at that
// step and averaged over a centred window of steps (zeros beyond the ends, as their
// uniform_filter1d in 'constant' mode). ratio = steps where either foot skates / (T - 1). No
// exceptions: a swing foot that travels along the floor counts.
//   The foot joint: GMD takes SMPL's joints 10 and 11 ("left_foot", "right_foot"), which sit at
//   the ball of the foot below the ankles (7, 8). motex's skeletons name that joint the toe
//   (CMU "LeftToeBase", ASF "ltoes", Bandai "Toes_L", games-105 "lToeJoint": FootJoints::toe),
//   so the toe stands for the foot; a skeleton without a toe falls back to its ankle.
//   Heights are above estimate_ground_height (core/analysis/contacts.h): GMD's HumanML3D
//   motions stand on y = 0, motex's files on whatever floor they were captured on.
//   The window: GMD averages 5 frames at HumanML3D's 20 fps, 0.25 s; motex keeps the 0.25 s
//   (average_window_s), as the odd number of frames nearest it at the motion's rate (5 at
//   20 fps, 7 at 30 fps, 29 at 120 fps), so the figure does not depend on the frame rate.
//
// Swing-foot drag: steps where one foot skates by the GMD test while the other stands (its
// horizontal speed at that step below stand_speed_m_s). The case motex's refined variant calls
// stepping and GMD counts: a swing foot dragged along the floor past the standing one.
//
// Refined skate (motex's own variant, kept for comparison): per step the lower of ankle and toe,
// under contact_height_m and faster than skate_speed_m_s at that frame, not stepping (a foot
// faster than the other by more than the skate speed), the flags box-filtered (majority over
// box_filter_frames). Sliding: the weighted slide 2 - 2^(h/H) of the same joint.
struct SkateParams {
    double contact_height_m = 0.05;  // a foot joint this close to the ground counts as in contact
    double skate_speed_m_s = 0.5;    // ... and skates when it moves faster than this horizontally
    double average_window_s = 0.25;  // GMD's 5 frames at 20 fps
    double stand_speed_m_s = 0.3;    // swing drag: the other foot stands below this speed
    int box_filter_frames = 5;       // refined: the per-frame flag is box-filtered over this many frames
    double slide_height_m = 0.033;   // H of the sliding weight 2 - 2^(h/H) (0 above H)
};

struct FootSkate {
    int skating_frames = 0;  // GMD: steps where either foot skates
    double ratio = 0.0;      // GMD: skating_frames / (T - 1)
    double left_ratio = 0.0, right_ratio = 0.0;
    int swing_drag_frames = 0;      // steps where one foot skates while the other stands
    double swing_drag_ratio = 0.0;  // swing_drag_frames / (T - 1)
    int refined_skating_frames = 0;
    double refined_ratio = 0.0;  // motex's refined variant, refined_skating_frames / (T - 1)
    double left_refined_ratio = 0.0, right_refined_ratio = 0.0;
    double sliding_mm = 0.0;  // sum over frames and feet of horizontal travel x (2 - 2^(h/H)), / T x 1000
    double left_sliding_mm = 0.0, right_sliding_mm = 0.0;
};

// The three skate figures of `motion` (poses = its forward kinematics). The ground is
// estimate_ground_height. A motion of fewer than 2 frames gives zeros.
FootSkate measure_foot_skate(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                             const SkateParams& params = {});

// Per-step flags of one figure: flags[t - 1] is the step from frame t - 1 to t.
struct SkatingSteps {
    std::vector<bool> left, right;  // T - 1 entries each (empty below 2 frames)
};
// The GMD skating steps of each foot (what the foot cleanup pins besides the detected contacts).
SkatingSteps gmd_skating_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                               const SkateParams& params = {});
// The swing-drag steps of each foot: that foot skates (GMD) while the other stands.
SkatingSteps swing_drag_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                              const SkateParams& params = {});
// The refined variant's steps (after its box filter).
SkatingSteps refined_skating_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                                   const SkateParams& params = {});

// The odd window of steps GMD's average spans at `fps` (at least 1).
int gmd_average_window_frames(double window_s, double fps);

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
