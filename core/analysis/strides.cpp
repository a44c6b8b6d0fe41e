#include "core/analysis/strides.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/feet.h"
#include "core/fk.h"
#include "core/root_motion.h"

namespace motex {

namespace {

// Ok when the marks are ascending frames of the clip.
Status check_boundaries(const std::vector<int>& marks, int frames, size_t clip) {
    const std::string which = "clip " + std::to_string(clip + 1);
    for (size_t i = 0; i < marks.size(); ++i) {
        if (marks[i] < 0 || marks[i] >= frames)
            return engine_error("expected stride boundaries of " + which + " in [0, " + std::to_string(frames) +
                                "), got " + std::to_string(marks[i]));
        if (i > 0 && marks[i] <= marks[i - 1]) return engine_error("expected ascending stride boundaries in " + which);
    }
    return Ok{};
}

// Channels whose spread is below this (in their own unit) carry no cycle: left out.
constexpr double kConstantSpread = 1e-9;

// Columns of the texture standardised to zero mean and unit variance, constant ones left
// out. The texture replaces the root's absolute travel (which grows without repeating and
// would dominate every lag) by its per-frame deltas.
Eigen::MatrixXd standardized_channels(const Motion& motion) {
    const Texture texture = make_texture(motion);
    const Eigen::Index n = texture.values.rows();
    std::vector<Eigen::Index> keep;
    for (Eigen::Index c = 0; c < texture.values.cols(); ++c) {
        const auto col = texture.values.col(c);
        const double mean = col.mean();
        const double spread = std::sqrt((col.array() - mean).square().sum() / double(n));
        if (spread > kConstantSpread * std::max(1.0, std::abs(mean)) && std::isfinite(spread)) keep.push_back(c);
    }
    Eigen::MatrixXd z(n, static_cast<Eigen::Index>(keep.size()));
    for (size_t k = 0; k < keep.size(); ++k) {
        const auto col = texture.values.col(keep[k]);
        const double mean = col.mean();
        const double spread = std::sqrt((col.array() - mean).square().sum() / double(n));
        z.col(static_cast<Eigen::Index>(k)) = (col.array() - mean) / spread;
    }
    return z;
}

// Mean over channels of the Pearson correlation between the clip and itself shifted by
// `lag` frames (frames [0, n-lag) against [lag, n)): normalised per lag, so a long lag with
// little overlap is not penalised for having fewer terms.
double mean_autocorrelation(const Eigen::MatrixXd& z, Eigen::Index lag) {
    const Eigen::Index n = z.rows() - lag;
    if (n < 2 || z.cols() == 0) return 0.0;
    double sum = 0.0;
    int counted = 0;
    for (Eigen::Index c = 0; c < z.cols(); ++c) {
        const auto a = z.col(c).head(n);
        const auto b = z.col(c).segment(lag, n);
        const double ma = a.mean(), mb = b.mean();
        const double va = (a.array() - ma).square().sum(), vb = (b.array() - mb).square().sum();
        if (va <= 0.0 || vb <= 0.0) continue;  // flat over this overlap: no evidence either way
        sum += ((a.array() - ma) * (b.array() - mb)).sum() / std::sqrt(va * vb);
        ++counted;
    }
    return counted > 0 ? sum / counted : 0.0;
}

// Vertex of the parabola through three samples one frame apart, as an offset in [-0.5, 0.5].
double parabolic_offset(double left, double centre, double right) {
    const double curvature = left - 2.0 * centre + right;
    if (!(curvature < 0.0)) return 0.0;
    return std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
}

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

// World position of `joint` at frame t (FK of that one frame).
Vec3 joint_position(const Motion& motion, int joint, int t, std::vector<JointTransform>& scratch) {
    world_transforms(motion.skeleton, frame_span(motion.frames, t), scratch);
    return scratch[size_t(joint)].position;
}

}  // namespace

std::vector<Stride> strides_from_boundaries(const std::vector<int>& boundaries) {
    std::vector<int> sorted = boundaries;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::vector<Stride> out;
    for (size_t i = 0; i + 1 < sorted.size(); ++i) out.push_back({sorted[i], sorted[i + 1] - 1});
    return out;
}

std::vector<int> stride_boundaries(const FootContacts& contacts) { return touchdowns(contacts.right); }

CyclePeriod detect_cycle_period(const Motion& motion, double min_s, double max_s) {
    CyclePeriod out;
    if (!(motion.fps > 0.0) || !(min_s > 0.0) || !(max_s >= min_s) || motion.frame_count() < 4) return out;
    const Eigen::Index n = motion.frame_count();
    if (!(min_s * motion.fps < double(n))) return out;  // also keeps the casts below in range
    const Eigen::Index lo = std::max<Eigen::Index>(2, static_cast<Eigen::Index>(std::floor(min_s * motion.fps)));
    // Two samples of overlap at the very least; the score is still the mean correlation.
    const Eigen::Index hi = static_cast<Eigen::Index>(std::min(double(n - 3), std::ceil(max_s * motion.fps)));
    if (hi < lo) return out;
    const Eigen::MatrixXd z = standardized_channels(motion);
    if (z.cols() == 0) return out;
    // One lag beyond each end so that a peak at the bounds can be recognised as one.
    std::vector<double> r(static_cast<size_t>(hi - lo + 3));
    for (Eigen::Index lag = lo - 1; lag <= hi + 1; ++lag) r[size_t(lag - lo + 1)] = mean_autocorrelation(z, lag);
    // The highest local maximum: the autocorrelation falls from lag 0, so the value at the
    // lower bound is high without being a repetition. A step (half a stride) repeats
    // the root and spine but mirrors the legs and arms, so its peak is lower than the
    // stride's, which repeats everything.
    double best = -INFINITY;
    Eigen::Index best_lag = -1;
    for (Eigen::Index lag = lo; lag <= hi; ++lag) {
        const size_t i = size_t(lag - lo + 1);
        if (r[i] >= r[i - 1] && r[i] >= r[i + 1] && r[i] > best) {
            best = r[i];
            best_lag = lag;
        }
    }
    if (best_lag < 0) return out;
    const size_t i = size_t(best_lag - lo + 1);
    out.frames = double(best_lag) + parabolic_offset(r[i - 1], r[i], r[i + 1]);
    out.seconds = out.frames / motion.fps;
    out.score = best;
    out.found = true;
    return out;
}

StrideStats stride_statistics(const Motion& motion, const std::vector<Stride>& strides) {
    StrideStats stats;
    const int frames = motion.frame_count();
    std::vector<double> lengths_frames, lengths_m;
    std::vector<JointTransform> scratch(size_t(motion.skeleton.joint_count()));
    const int root = frames > 0 ? root_motion_joint(motion) : 0;
    const Vec3 up = up_vector(motion.up_axis);
    for (const Stride& s : strides) {
        if (s.first < 0 || s.last < s.first || s.last >= frames) continue;  // not a stride of this clip
        lengths_frames.push_back(double(s.length()));
        // Travel to the next stride's first frame where the clip has it: a stride of L
        // frames spans L frame intervals.
        const int end = std::min(s.last + 1, frames - 1);
        Vec3 d = joint_position(motion, root, end, scratch) - joint_position(motion, root, s.first, scratch);
        d -= glm::dot(d, up) * up;
        lengths_m.push_back(glm::length(d) * motion.unit.metres_per_unit);
    }
    stats.count = static_cast<int>(lengths_frames.size());
    if (stats.count == 0) return stats;
    auto mean_std = [](const std::vector<double>& v, double& mean, double& std_dev) {
        double sum = 0.0;
        for (double x : v) sum += x;
        mean = sum / double(v.size());
        double ss = 0.0;
        for (double x : v) ss += (x - mean) * (x - mean);
        std_dev = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0.0;
    };
    mean_std(lengths_frames, stats.mean_frames, stats.std_frames);
    mean_std(lengths_m, stats.mean_length_m, stats.std_length_m);
    stats.mean_seconds = motion.fps > 0.0 ? stats.mean_frames / motion.fps : 0.0;
    return stats;
}

Result<std::vector<std::vector<Stride>>> clip_strides(const std::vector<Motion>& clips,
                                                      const std::vector<std::vector<int>>& boundaries) {
    std::vector<std::vector<Stride>> out;
    if (!boundaries.empty()) {
        if (boundaries.size() != clips.size())
            return engine_error("expected stride boundaries for " + std::to_string(clips.size()) + " clips, got " +
                                std::to_string(boundaries.size()));
        for (size_t k = 0; k < clips.size(); ++k) {
            if (Status ok = check_boundaries(boundaries[k], clips[k].frame_count(), k); !ok) return ok.error();
            out.push_back(strides_from_boundaries(boundaries[k]));
        }
        return out;
    }
    for (const Motion& clip : clips) {
        Result<Feet> feet = find_feet(clip.skeleton);
        if (!feet) return feet.error();
        const PoseTrack poses = forward_kinematics(clip);
        out.push_back(strides_from_boundaries(stride_boundaries(detect_contacts(clip, poses, *feet))));
    }
    return out;
}

Result<std::vector<PlacedStride>> strides_in_clip_order(const std::vector<Texture>& inputs,
                                                        const std::vector<std::vector<Stride>>& strides) {
    if (strides.size() != inputs.size())
        return engine_error("expected strides for " + std::to_string(inputs.size()) + " clips, got " +
                            std::to_string(strides.size()));

    std::vector<PlacedStride> all;
    for (size_t k = 0; k < strides.size(); ++k)
        for (const Stride& s : strides[k]) {
            if (s.first < 0 || s.last < s.first || s.last >= inputs[k].frame_count())
                return engine_error("expected strides inside clip " + std::to_string(k + 1) + " (" +
                                    std::to_string(inputs[k].frame_count()) + " frames), got " +
                                    std::to_string(s.first) + ".." + std::to_string(s.last));
            all.push_back({static_cast<int>(k), s});
        }
    if (all.empty()) return engine_error("expected at least one whole stride in the input clips");
    return all;
}

}  // namespace motex
