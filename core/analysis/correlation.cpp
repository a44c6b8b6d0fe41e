#include "core/analysis/correlation.h"

#include <algorithm>
#include <cmath>

#include "core/root_motion.h"

namespace motex {

namespace {

// A centred column whose norm is this small relative to its values is constant up to
// rounding: it would divide noise by noise, so it correlates 0.
constexpr double kConstantRelative = 1e-10;

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

// Horizontal velocity (units per frame) of `joint` by central differences; the two ends
// use one-sided differences. Empty if the joint is not in the track.
std::vector<Vec3> horizontal_velocity(const PoseTrack& poses, int joint, int frames, const Vec3& up) {
    std::vector<Vec3> v;
    if (joint < 0 || joint >= poses.joint_count() || frames < 2) return v;
    v.resize(size_t(frames));
    for (int t = 0; t < frames; ++t) {
        const int a = std::max(0, t - 1), b = std::min(frames - 1, t + 1);
        Vec3 d = (poses.at(b, joint).position - poses.at(a, joint).position) / double(b - a);
        v[size_t(t)] = d - glm::dot(d, up) * up;
    }
    return v;
}

// Pearson correlation of two horizontal velocity series over frames [first, last]: both
// horizontal components of a frame count as samples, each component centred on its own
// window mean, so the result compares how the two velocities change, in any direction.
double window_correlation(const std::vector<Vec3>& f, const std::vector<Vec3>& r, int first, int last) {
    const double count = double(last - first + 1);
    Vec3 mf(0.0), mr(0.0);
    for (int t = first; t <= last; ++t) {
        mf += f[size_t(t)];
        mr += r[size_t(t)];
    }
    mf /= count;
    mr /= count;
    double sfr = 0.0, sff = 0.0, srr = 0.0, scale = 0.0;
    for (int t = first; t <= last; ++t) {
        const Vec3 a = f[size_t(t)] - mf, b = r[size_t(t)] - mr;
        sfr += glm::dot(a, b);
        sff += glm::dot(a, a);
        srr += glm::dot(b, b);
        scale = std::max({scale, glm::length(f[size_t(t)]), glm::length(r[size_t(t)])});
    }
    const double floor = kConstantRelative * scale * scale * count;
    if (sff <= floor || srr <= floor) return 0.0;
    return std::clamp(sfr / std::sqrt(sff * srr), -1.0, 1.0);
}

// The foot's velocity: the mean of its ankle and toe, the two points that carry it.
std::vector<Vec3> foot_velocity(const PoseTrack& poses, const FootJoints& foot, int frames, const Vec3& up) {
    std::vector<Vec3> ankle = horizontal_velocity(poses, foot.ankle, frames, up);
    const std::vector<Vec3> toe = horizontal_velocity(poses, foot.toe, frames, up);
    if (ankle.empty()) return toe;
    if (!toe.empty())
        for (size_t t = 0; t < ankle.size(); ++t) ankle[t] = 0.5 * (ankle[t] + toe[t]);
    return ankle;
}

std::vector<double> sliding_correlation(const std::vector<Vec3>& foot, const std::vector<Vec3>& root, int frames,
                                        int window) {
    std::vector<double> out(size_t(std::max(frames, 0)), 0.0);
    if (foot.empty() || root.empty()) return out;
    const int before = (window - 1) / 2, after = window - 1 - before;
    for (int t = 0; t < frames; ++t) {
        const int first = std::max(0, t - before), last = std::min(frames - 1, t + after);
        if (last - first >= 2) out[size_t(t)] = window_correlation(foot, root, first, last);
    }
    return out;
}

}  // namespace

Eigen::MatrixXd pearson_correlation(const Eigen::Ref<const Eigen::MatrixXd>& values) {
    const Eigen::Index n = values.rows(), m = values.cols();
    Eigen::MatrixXd z(n, m);
    for (Eigen::Index c = 0; c < m; ++c) {
        const auto col = values.col(c);
        const double mean = n > 0 ? col.mean() : 0.0;
        z.col(c) = col.array() - mean;
        const double norm = z.col(c).norm();
        const double scale = n > 0 ? col.cwiseAbs().maxCoeff() : 0.0;
        if (!(norm > kConstantRelative * std::sqrt(double(n)) * std::max(scale, 1e-300)) || !std::isfinite(norm))
            z.col(c).setZero();
        else
            z.col(c) /= norm;
    }
    // One matrix product of the centred, unit-norm columns gives every rho at once.
    Eigen::MatrixXd rho = z.transpose() * z;
    rho = rho.cwiseMax(-1.0).cwiseMin(1.0);
    rho.diagonal().setOnes();
    return rho;
}

std::vector<CorrelationPair> top_correlations(const Eigen::MatrixXd& rho, int count) {
    std::vector<CorrelationPair> pairs;
    if (count <= 0 || rho.rows() != rho.cols()) return pairs;
    const int m = static_cast<int>(rho.rows());
    pairs.reserve(size_t(m) * size_t(std::max(m - 1, 0)) / 2);
    for (int a = 0; a < m; ++a)
        for (int b = a + 1; b < m; ++b) pairs.push_back({a, b, rho(a, b)});
    const size_t keep = std::min(pairs.size(), size_t(count));
    auto stronger = [](const CorrelationPair& x, const CorrelationPair& y) {
        if (std::abs(x.rho) != std::abs(y.rho)) return std::abs(x.rho) > std::abs(y.rho);
        return x.a != y.a ? x.a < y.a : x.b < y.b;  // ties in a fixed order, for determinism
    };
    std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(keep), pairs.end(), stronger);
    pairs.resize(keep);
    return pairs;
}

FootSlideSignal foot_slide_correlation(const Motion& motion, const PoseTrack& poses, const Feet& feet, int window) {
    FootSlideSignal out;
    const int frames = std::min(motion.frame_count(), poses.frame_count());
    window = std::max(window, 3);
    const Vec3 up = up_vector(motion.up_axis);
    const std::vector<Vec3> root =
        frames > 0 ? horizontal_velocity(poses, root_motion_joint(motion), frames, up) : std::vector<Vec3>{};
    out.left = sliding_correlation(foot_velocity(poses, feet.left, frames, up), root, frames, window);
    out.right = sliding_correlation(foot_velocity(poses, feet.right, frames, up), root, frames, window);
    return out;
}

}  // namespace motex
