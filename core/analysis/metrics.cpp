#include "core/analysis/metrics.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/analysis/contacts.h"
#include "core/analysis/novelty.h"
#include "core/percentile.h"

namespace motex {

namespace {

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

bool valid_joint(const PoseTrack& poses, int joint) { return joint >= 0 && joint < poses.joint_count(); }

// The joint of `foot` that touches the floor at frame t: the lower of ankle and toe. A heel
// strike lowers the ankle first, a push-off leaves only the toe down, so neither joint alone
// sees the whole stance; and the ankle alone rides several centimetres above the floor with
// the sole flat, which would eat most of the 5 cm contact band and all of H = 3.3 cm.
int lowest_foot_joint(const PoseTrack& poses, const FootJoints& foot, int t, const Vec3& up) {
    const bool ankle = valid_joint(poses, foot.ankle), toe = valid_joint(poses, foot.toe);
    if (!ankle) return toe ? foot.toe : -1;
    if (!toe) return foot.ankle;
    return glm::dot(poses.at(t, foot.toe).position, up) < glm::dot(poses.at(t, foot.ankle).position, up) ? foot.toe
                                                                                                         : foot.ankle;
}

// One foot's lowest joint per step t-1 -> t (T-1 entries): height at t above the ground and
// horizontal travel since t-1, metres.
struct FootSteps {
    std::vector<double> height_m;
    std::vector<double> travel_m;
    bool valid = false;
};

// Majority vote over a centred window: the box filter of a 0/1 flag, thresholded at one
// half, so a lone noisy frame neither starts nor breaks a skate. Windows clip at the ends.
std::vector<bool> box_filter_flags(const std::vector<bool>& flags, int width) {
    if (width <= 1) return flags;
    const int n = static_cast<int>(flags.size()), half = width / 2;
    std::vector<int> prefix(size_t(n) + 1, 0);
    for (int t = 0; t < n; ++t) prefix[size_t(t) + 1] = prefix[size_t(t)] + (flags[size_t(t)] ? 1 : 0);
    std::vector<bool> out(size_t(n), false);
    for (int t = 0; t < n; ++t) {
        const int a = std::max(0, t - half), b = std::min(n, t + half + 1);
        out[size_t(t)] = 2 * (prefix[size_t(b)] - prefix[size_t(a)]) > b - a;
    }
    return out;
}

FootSteps foot_steps(const Motion& motion, const PoseTrack& poses, const FootJoints& foot, int frames, double ground) {
    FootSteps steps;
    const int n = std::max(0, frames - 1);
    steps.height_m.assign(size_t(n), INFINITY);
    steps.travel_m.assign(size_t(n), 0.0);
    const Vec3 up = up_vector(motion.up_axis);
    const double metres = motion.unit.metres_per_unit;
    for (int t = 1; t < frames; ++t) {
        const int joint = lowest_foot_joint(poses, foot, t, up);
        if (joint < 0) return steps;
        // The same joint at both frames: switching joints between frames is no travel.
        Vec3 d = poses.at(t, joint).position - poses.at(t - 1, joint).position;
        d -= glm::dot(d, up) * up;
        steps.travel_m[size_t(t - 1)] = glm::length(d) * metres;
        steps.height_m[size_t(t - 1)] = (glm::dot(poses.at(t, joint).position, up) - ground) * metres;
    }
    steps.valid = true;
    return steps;
}

// Raw (unfiltered) skating flags of `foot`: low, faster than the skate speed, and not
// stepping. A foot moving faster than the other foot by more than the skate speed is
// stepping: the swing foot of a real walk passes through the 5 cm band at 2-6 m/s (CMU
// 12_01's toe at 4.5 cm and 2.2 m/s; the generated walk's toe never rises above 5 cm),
// while sliding that comes from the body (a drifting root, a stride stretched in time)
// moves both feet alike. The price: one foot sliding while the other stands still reads as
// a step (the weighted sliding below still counts its travel).
std::vector<bool> raw_skating(const FootSteps& foot, const FootSteps& other, double fps, const SkateParams& params) {
    std::vector<bool> flags(foot.height_m.size(), false);
    if (!foot.valid) return flags;
    for (size_t t = 0; t < flags.size(); ++t) {
        const double speed = foot.travel_m[t] * fps;
        const double other_speed = other.valid ? other.travel_m[t] * fps : 0.0;
        const bool stepping = speed > other_speed + params.skate_speed_m_s;
        flags[t] = foot.height_m[t] < params.contact_height_m && speed > params.skate_speed_m_s && !stepping;
    }
    return flags;
}

// Horizontal travel weighted by 2 - 2^(h/H) where h <= H, metres.
double weighted_sliding_m(const FootSteps& foot, const SkateParams& params) {
    double sum = 0.0;
    if (!(params.slide_height_m > 0.0)) return sum;
    for (size_t t = 0; t < foot.height_m.size(); ++t)
        if (foot.height_m[t] <= params.slide_height_m)
            sum += foot.travel_m[t] * (2.0 - std::exp2(foot.height_m[t] / params.slide_height_m));
    return sum;
}

// One foot joint per frame for the GMD figure: the toe (SMPL's "foot" joint, the ball of the
// foot), the ankle where there is none. Heights per frame, horizontal travel per step, metres.
struct FootTrack {
    std::vector<double> height_m;  // T entries
    std::vector<double> travel_m;  // T - 1 entries: step t -> t+1
    bool valid = false;
};

FootTrack gmd_track(const Motion& motion, const PoseTrack& poses, const FootJoints& foot, int frames, double ground) {
    FootTrack track;
    const int joint = valid_joint(poses, foot.toe) ? foot.toe : foot.ankle;
    if (!valid_joint(poses, joint)) return track;
    const Vec3 up = up_vector(motion.up_axis);
    const double metres = motion.unit.metres_per_unit;
    track.height_m.resize(size_t(frames));
    track.travel_m.resize(size_t(std::max(0, frames - 1)));
    for (int t = 0; t < frames; ++t) {
        const Vec3 p = poses.at(t, joint).position;
        track.height_m[size_t(t)] = (glm::dot(p, up) - ground) * metres;
        if (t + 1 < frames) {
            Vec3 d = poses.at(t + 1, joint).position - p;
            d -= glm::dot(d, up) * up;
            track.travel_m[size_t(t)] = glm::length(d) * metres;
        }
    }
    track.valid = true;
    return track;
}

// The centred mean over `window` entries, entries beyond the ends counting as 0 (GMD's
// uniform_filter1d in 'constant' mode), so a skate at the very end needs a faster foot.
std::vector<double> zero_padded_mean(const std::vector<double>& v, int window) {
    const int n = static_cast<int>(v.size()), half = window / 2;
    std::vector<double> prefix(size_t(n) + 1, 0.0);
    for (int t = 0; t < n; ++t) prefix[size_t(t) + 1] = prefix[size_t(t)] + v[size_t(t)];
    std::vector<double> out(static_cast<size_t>(n));
    for (int t = 0; t < n; ++t)
        out[size_t(t)] = (prefix[size_t(std::min(n, t + half + 1))] - prefix[size_t(std::max(0, t - half))]) / window;
    return out;
}

// GMD's test per step: below the height at both frames, faster than the speed now and on average.
std::vector<bool> gmd_skating(const FootTrack& foot, double fps, int window, const SkateParams& params) {
    std::vector<bool> flags(foot.travel_m.size(), false);
    if (!foot.valid) return flags;
    std::vector<double> speed(foot.travel_m.size());
    for (size_t t = 0; t < speed.size(); ++t) speed[t] = foot.travel_m[t] * fps;
    const std::vector<double> average = zero_padded_mean(speed, window);
    for (size_t t = 0; t < flags.size(); ++t) {
        const bool contact =
            foot.height_m[t] < params.contact_height_m && foot.height_m[t + 1] < params.contact_height_m;
        flags[t] = contact && speed[t] > params.skate_speed_m_s && average[t] > params.skate_speed_m_s;
    }
    return flags;
}

int count_true(const std::vector<bool>& flags) {
    return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

constexpr double kJerkPercentile = 0.99;

// Input rows per block of the coverage cross products, and a cap on one block's size
// (doubles) so a long output cannot make the block allocate without bound.
constexpr Eigen::Index kCoverageBlockStarts = 256;
constexpr Eigen::Index kCoverageBlockDoubles = Eigen::Index(8) << 20;
// A block holds at least window x output-frames doubles; this bounds what a bad window asks for.
constexpr int kMaxCoverageWindow = 600;

Status check_coverage_inputs(const Texture& output, const std::vector<Texture>& inputs, const CoverageParams& params) {
    if (inputs.empty()) return engine_error("expected at least one input texture for coverage");
    if (params.window_frames < 1 || params.window_frames > kMaxCoverageWindow)
        return engine_error("expected a coverage window of 1 to " + std::to_string(kMaxCoverageWindow) +
                            " frames, got " + std::to_string(params.window_frames));
    if (!(params.close_fraction >= 0.0) || !std::isfinite(params.close_fraction))
        return engine_error("expected a non-negative coverage close_fraction");
    if (output.frame_count() < params.window_frames)
        return engine_error("expected an output of at least " + std::to_string(params.window_frames) +
                            " frames for coverage, got " + std::to_string(output.frame_count()));
    if (!output.values.allFinite()) return engine_error("expected finite values in the output texture");
    for (size_t i = 0; i < inputs.size(); ++i) {
        const Texture& t = inputs[i];
        const std::string which = "input " + std::to_string(i + 1);
        if (t.values.cols() != output.values.cols() || t.columns.size() != output.columns.size())
            return engine_error("expected " + which + " to have the output's " + std::to_string(output.values.cols()) +
                                " texture columns, got " + std::to_string(t.values.cols()));
        for (size_t c = 0; c < t.columns.size(); ++c)
            if (t.columns[c].root_delta != output.columns[c].root_delta ||
                t.columns[c].is_angle != output.columns[c].is_angle)
                return engine_error("expected " + which + " to have the same texture columns as the output");
        if (!t.values.allFinite()) return engine_error("expected finite values in " + which);
    }
    return Ok{};
}

// Sums of n consecutive entries of `v` (v.size() - n + 1 of them).
Eigen::VectorXd window_sums(const Eigen::VectorXd& v, Eigen::Index n) {
    Eigen::VectorXd prefix(v.size() + 1);
    prefix[0] = 0.0;
    for (Eigen::Index i = 0; i < v.size(); ++i) prefix[i + 1] = prefix[i] + v[i];
    return prefix.tail(v.size() - n + 1) - prefix.head(v.size() - n + 1);
}

// For every window start of `a` (weighted, centred rows), the smallest summed squared
// distance to a window of `b` over n frames: ||a_w||^2 + ||b_w||^2 - 2 sum_k a[i+k].b[j+k],
// the cross term a diagonal running sum of the product a b^T, taken in blocks of rows.
Eigen::VectorXd best_window_distances(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::Index n) {
    const Eigen::Index starts_a = a.rows() - n + 1, starts_b = b.rows() - n + 1;
    Eigen::VectorXd best = Eigen::VectorXd::Constant(std::max<Eigen::Index>(starts_a, 0), INFINITY);
    if (starts_a <= 0 || starts_b <= 0) return best;
    const Eigen::VectorXd norms_a = window_sums(a.rowwise().squaredNorm(), n);
    const Eigen::VectorXd norms_b = window_sums(b.rowwise().squaredNorm(), n);
    const Eigen::Index block = std::clamp<Eigen::Index>(
        kCoverageBlockDoubles / std::max<Eigen::Index>(b.rows(), 1) - n + 1, 1, kCoverageBlockStarts);
    Eigen::MatrixXd cross;
    Eigen::VectorXd window(block);
    for (Eigen::Index i0 = 0; i0 < starts_a; i0 += block) {
        const Eigen::Index starts = std::min(block, starts_a - i0), rows = starts + n - 1;
        cross.noalias() = a.middleRows(i0, rows) * b.transpose();
        // Running sums down each diagonal: cross(r, j) += cross(r-1, j-1), column by column.
        for (Eigen::Index j = 1; j < cross.cols(); ++j) cross.col(j).tail(rows - 1) += cross.col(j - 1).head(rows - 1);
        for (Eigen::Index j = 0; j < starts_b; ++j) {
            auto w = window.head(starts);
            w = cross.col(j + n - 1).segment(n - 1, starts);
            if (j > 0 && starts > 1) w.tail(starts - 1) -= cross.col(j - 1).head(starts - 1);
            best.segment(i0, starts).array() =
                best.segment(i0, starts).array().min((norms_a.segment(i0, starts) - 2.0 * w).array() + norms_b[j]);
        }
    }
    return best.cwiseMax(0.0);  // rounding of the expansion may dip below an exact match's 0
}

// The inputs' pooled mean row, for centring (distances do not change; rounding does).
Eigen::RowVectorXd pooled_mean(const std::vector<Texture>& inputs) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(inputs.front().values.cols());
    double count = 0.0;
    for (const Texture& t : inputs) {
        sum += t.values.colwise().sum();
        count += double(t.frame_count());
    }
    return count > 0.0 ? Eigen::RowVectorXd(sum / count) : sum;
}

Eigen::MatrixXd centred_weighted(const TextureMatrix& values, const Eigen::RowVectorXd& mean,
                                 const Eigen::RowVectorXd& weights) {
    return ((values.rowwise() - mean).array().rowwise() * weights.array()).matrix();
}

double pooled_reference_p99(const std::vector<const Motion*>& inputs) {
    std::vector<double> pooled;
    for (const Motion* m : inputs) {
        if (m == nullptr) continue;
        const Jerk jerk = measure_jerk(forward_kinematics(*m), m->fps, m->unit.metres_per_unit);
        pooled.insert(pooled.end(), jerk.per_frame.begin(), jerk.per_frame.end());
    }
    return percentile(std::move(pooled), kJerkPercentile);
}

}  // namespace

namespace {

struct SkateInputs {
    bool valid = false;
    int frames = 0;
    double fps = 0.0;
    FootSteps left, right;          // refined: the lower of ankle and toe
    FootTrack left_gmd, right_gmd;  // GMD: the toe (the ankle without one)
};

SkateInputs skate_inputs(const Motion& motion, const PoseTrack& poses, const Feet& feet) {
    SkateInputs in;
    in.frames = std::min(motion.frame_count(), poses.frame_count());
    if (in.frames < 2 || !(motion.unit.metres_per_unit > 0.0) || !(motion.fps > 0.0) || !std::isfinite(motion.fps))
        return in;
    const double ground = estimate_ground_height(motion, poses, feet);
    in.fps = motion.fps;
    in.left = foot_steps(motion, poses, feet.left, in.frames, ground);
    in.right = foot_steps(motion, poses, feet.right, in.frames, ground);
    in.left_gmd = gmd_track(motion, poses, feet.left, in.frames, ground);
    in.right_gmd = gmd_track(motion, poses, feet.right, in.frames, ground);
    in.valid = true;
    return in;
}

SkatingSteps refined_of(const SkateInputs& in, const SkateParams& params) {
    if (!in.valid) return {};
    return {box_filter_flags(raw_skating(in.left, in.right, in.fps, params), params.box_filter_frames),
            box_filter_flags(raw_skating(in.right, in.left, in.fps, params), params.box_filter_frames)};
}

SkatingSteps gmd_of(const SkateInputs& in, const SkateParams& params) {
    if (!in.valid) return {};
    const int window = gmd_average_window_frames(params.average_window_s, in.fps);
    return {gmd_skating(in.left_gmd, in.fps, window, params), gmd_skating(in.right_gmd, in.fps, window, params)};
}

// Steps where `foot` skates while `other` stands (slower than stand_speed_m_s at that step).
std::vector<bool> dragging(const std::vector<bool>& foot_skates, const FootTrack& other, double fps,
                           const SkateParams& params) {
    std::vector<bool> out(foot_skates.size(), false);
    if (!other.valid) return out;
    for (size_t t = 0; t < out.size(); ++t) out[t] = foot_skates[t] && other.travel_m[t] * fps < params.stand_speed_m_s;
    return out;
}

SkatingSteps swing_drag_of(const SkateInputs& in, const SkatingSteps& gmd, const SkateParams& params) {
    if (!in.valid) return {};
    return {dragging(gmd.left, in.right_gmd, in.fps, params), dragging(gmd.right, in.left_gmd, in.fps, params)};
}

int either(const SkatingSteps& s) {
    int n = 0;
    for (size_t t = 0; t < s.left.size(); ++t) n += (s.left[t] || s.right[t]) ? 1 : 0;
    return n;
}

}  // namespace

int gmd_average_window_frames(double window_s, double fps) {
    if (!(window_s > 0.0) || !(fps > 0.0) || !std::isfinite(window_s * fps)) return 1;
    const double half = std::round((std::min(window_s * fps, 1e6) - 1.0) / 2.0);
    return 2 * static_cast<int>(std::max(half, 0.0)) + 1;
}

SkatingSteps gmd_skating_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                               const SkateParams& params) {
    return gmd_of(skate_inputs(motion, poses, feet), params);
}

SkatingSteps swing_drag_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                              const SkateParams& params) {
    const SkateInputs in = skate_inputs(motion, poses, feet);
    return swing_drag_of(in, gmd_of(in, params), params);
}

SkatingSteps refined_skating_steps(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                                   const SkateParams& params) {
    return refined_of(skate_inputs(motion, poses, feet), params);
}

FootSkate measure_foot_skate(const Motion& motion, const PoseTrack& poses, const Feet& feet,
                             const SkateParams& params) {
    FootSkate out;
    const SkateInputs in = skate_inputs(motion, poses, feet);
    if (!in.valid) return out;
    const double steps = double(in.frames - 1);
    const SkatingSteps gmd = gmd_of(in, params);
    out.skating_frames = either(gmd);
    out.ratio = out.skating_frames / steps;
    out.left_ratio = count_true(gmd.left) / steps;
    out.right_ratio = count_true(gmd.right) / steps;
    out.swing_drag_frames = either(swing_drag_of(in, gmd, params));
    out.swing_drag_ratio = out.swing_drag_frames / steps;
    const SkatingSteps refined = refined_of(in, params);
    out.refined_skating_frames = either(refined);
    out.refined_ratio = out.refined_skating_frames / steps;
    out.left_refined_ratio = count_true(refined.left) / steps;
    out.right_refined_ratio = count_true(refined.right) / steps;
    out.left_sliding_mm = weighted_sliding_m(in.left, params) / double(in.frames) * 1000.0;
    out.right_sliding_mm = weighted_sliding_m(in.right, params) / double(in.frames) * 1000.0;
    out.sliding_mm = out.left_sliding_mm + out.right_sliding_mm;
    return out;
}

Jerk measure_jerk(const PoseTrack& poses, double fps, double metres_per_unit) {
    Jerk out;
    const int windows = poses.frame_count() - 3, joints = poses.joint_count();
    if (windows < 1 || joints < 1 || !(fps > 0.0) || !(metres_per_unit > 0.0) || !std::isfinite(fps)) return out;
    const double scale = fps * fps * fps * metres_per_unit;
    out.per_frame.assign(size_t(windows), 0.0);
    for (int t = 0; t < windows; ++t) {
        double sum = 0.0;
        for (int j = 0; j < joints; ++j) {
            const Vec3 d3 = poses.at(t + 3, j).position - 3.0 * poses.at(t + 2, j).position +
                            3.0 * poses.at(t + 1, j).position - poses.at(t, j).position;
            sum += glm::length(d3);
        }
        out.per_frame[size_t(t)] = sum * scale / joints;
    }
    double total = 0.0;
    for (double v : out.per_frame) total += v;
    out.mean_m_s3 = total / windows;
    out.max_m_s3 = *std::max_element(out.per_frame.begin(), out.per_frame.end());
    out.p99_m_s3 = percentile(out.per_frame, kJerkPercentile);
    return out;
}

std::vector<SeamJerk> seam_jerks(const Jerk& jerk, const std::vector<int>& seam_frames, double reference_p99) {
    std::vector<SeamJerk> out;
    out.reserve(seam_frames.size());
    const int windows = static_cast<int>(jerk.per_frame.size());
    for (int frame : seam_frames) {
        SeamJerk s;
        s.frame = frame;
        // The windows t..t+3 that hold the frame: a jump there shows in each of them.
        const int first = std::max(0, frame - 3), last = std::min(windows - 1, frame);
        for (int t = first; t <= last; ++t) s.jerk_m_s3 = std::max(s.jerk_m_s3, jerk.per_frame[size_t(t)]);
        s.ratio = reference_p99 > 0.0 ? s.jerk_m_s3 / reference_p99 : 0.0;
        out.push_back(s);
    }
    return out;
}

Result<Coverage> measure_coverage(const Texture& output, const std::vector<Texture>& inputs,
                                  const CoverageParams& params) {
    if (Status ok = check_coverage_inputs(output, inputs, params); !ok) return ok.error();
    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    const Eigen::RowVectorXd mean = pooled_mean(inputs);
    const Eigen::Index n = params.window_frames;
    const Eigen::MatrixXd out_w = centred_weighted(output.values, mean, weights);

    std::vector<Eigen::MatrixXd> in_w;
    double variance_sum = 0.0, frames = 0.0;
    for (const Texture& t : inputs) {
        in_w.push_back(centred_weighted(t.values, mean, weights));
        variance_sum += in_w.back().squaredNorm();
        frames += double(t.frame_count());
    }
    const double two_s = frames > 0.0 ? 2.0 * variance_sum / frames : 0.0;
    Coverage cov;
    cov.threshold = params.close_fraction * two_s;
    std::vector<double> normalized;
    int covered_all = 0;
    for (const Eigen::MatrixXd& a : in_w) {
        const Eigen::VectorXd best = best_window_distances(a, out_w, n) / double(n);
        int covered = 0;
        for (Eigen::Index i = 0; i < best.size(); ++i) {
            // <= so that a still input (S = 0) matched exactly still counts as covered
            covered += best[i] <= cov.threshold ? 1 : 0;
            normalized.push_back(two_s > 0.0 ? best[i] / two_s : 0.0);
        }
        cov.per_input.push_back(best.size() > 0 ? double(covered) / double(best.size()) : 0.0);
        covered_all += covered;
        cov.windows += static_cast<int>(best.size());
    }
    cov.ratio = cov.windows > 0 ? double(covered_all) / cov.windows : 0.0;
    cov.median_distance = percentile(std::move(normalized), 0.5);
    return cov;
}

MotionMetrics compute_metrics(const Motion& motion, const MetricsOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    MotionMetrics m;
    m.frames = motion.frame_count();
    m.fps = motion.fps;
    m.duration_s = motion.duration();
    if (Status valid = motion.validate(); !valid) {
        m.notes.push_back("motion not measured: " + valid.error().message);
        return m;
    }
    const PoseTrack poses = forward_kinematics(motion);
    m.jerk = measure_jerk(poses, motion.fps, motion.unit.metres_per_unit);

    const Result<Feet> feet = find_feet(motion.skeleton, options.feet);
    if (feet) {
        m.skate = measure_foot_skate(motion, poses, *feet, options.skate);
        const FootContacts contacts = detect_contacts(motion, poses, *feet, options.contacts);
        m.strides.touchdown = stride_statistics(motion, strides_from_boundaries(stride_boundaries(contacts)));
    } else {
        m.notes.push_back("no foot skate or touchdown strides: " + feet.error().message);
    }
    m.strides.autocorrelation = detect_cycle_period(motion);

    std::vector<const Motion*> inputs;
    for (const Motion* in : options.inputs)
        if (in != nullptr && in->validate().ok()) inputs.push_back(in);
    if (inputs.size() != options.inputs.size()) m.notes.push_back("some inputs were missing or invalid and left out");

    m.reference_p99_m_s3 = options.jerk_reference_p99 > 0.0 ? options.jerk_reference_p99 : pooled_reference_p99(inputs);
    m.seams = seam_jerks(m.jerk, options.seam_frames, m.reference_p99_m_s3);

    if (!inputs.empty()) {
        std::vector<Texture> textures;
        for (const Motion* in : inputs) textures.push_back(make_texture(*in));
        Result<Coverage> cov = measure_coverage(make_texture(motion), textures, options.coverage);
        if (cov)
            m.coverage = std::move(cov).value();
        else
            m.notes.push_back("no coverage: " + cov.error().message);
        Result<SingleExampleMetrics> single = measure_single_example(inputs, {&motion}, options.single_example);
        if (single)
            m.single_example = std::move(single).value();
        else
            m.notes.push_back("no single-example metrics: " + single.error().message);
    }
    if (options.provenance != nullptr) {
        Novelty nov;
        nov.longest_run_frames = longest_replay_run(*options.provenance);
        nov.longest_run_s = motion.fps > 0.0 ? nov.longest_run_frames / motion.fps : 0.0;
        m.novelty = nov;
    }
    m.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return m;
}

}  // namespace motex
