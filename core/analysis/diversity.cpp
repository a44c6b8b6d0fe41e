#include "core/analysis/diversity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/feet.h"
#include "core/fk.h"

namespace motex {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::vector<int> compared_joints(const Skeleton& skeleton) {
    std::vector<int> joints;
    for (int j = 0; j < skeleton.joint_count(); ++j)
        if (!skeleton.joints[size_t(j)].is_end_site) joints.push_back(j);
    return joints;
}

std::vector<int> contact_joints(const Skeleton& skeleton) {
    const Result<Feet> feet = find_feet(skeleton);
    if (!feet) return {};
    std::vector<int> joints;
    for (const int j : {feet->left.ankle, feet->right.ankle, feet->left.toe, feet->right.toe})
        if (j >= 0) joints.push_back(j);
    return joints;
}

// GANimator's repr6d: the first two rows of the rotation matrix (glm is column-major).
void write_6d(const Quat& q, Eigen::MatrixXd& features, Eigen::Index row, Eigen::Index first_column) {
    const glm::dmat3 m = glm::mat3_cast(q);
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c) features(row, first_column + r * 3 + c) = m[c][r];
}

std::vector<int> evaluated_frames(const Motion& motion, int step) {
    std::vector<int> frames;
    for (int t = 0; t < motion.frame_count(); t += step) frames.push_back(t);
    return frames;
}

// Contact as GANimator's foot_contact: the joint moved less than the threshold since the
// previous evaluated frame; the first frame is never in contact.
void write_contacts(const Motion& motion, const std::vector<int>& frames, const std::vector<int>& joints,
                    double contact_speed_m_s, int first_column, Eigen::MatrixXd& features) {
    if (joints.empty() || frames.empty()) return;
    const PoseTrack poses = forward_kinematics(motion);
    const double seconds_per_row = frames.size() > 1 ? (frames[1] - frames[0]) / motion.fps : 0.0;
    const double threshold_units = contact_speed_m_s * seconds_per_row / motion.unit.metres_per_unit;
    for (size_t r = 1; r < frames.size(); ++r)
        for (size_t c = 0; c < joints.size(); ++c) {
            const Vec3 moved = poses.at(frames[r], joints[c]).position - poses.at(frames[r - 1], joints[c]).position;
            features(Eigen::Index(r), first_column + Eigen::Index(c)) =
                glm::length(moved) < threshold_units ? 1.0 : 0.0;
        }
}

// One input's frame costs against the output, as diagonal running sums:
// prefix(t, s) = sum_{m >= 1} c(t - m, s - m) while both stay >= 0, so the cost of output
// frames [t - w, t) aligned with input frames [s - w, s) is prefix(t, s) - prefix(t - w, s - w).
class DiagonalCosts {
public:
    DiagonalCosts(const Eigen::MatrixXd& output, const Eigen::MatrixXd& input)
        : m_prefix(Eigen::MatrixXd::Zero(output.rows() + 1, input.rows() + 1)) {
        for (Eigen::Index t = 0; t < output.rows(); ++t) {
            const Eigen::VectorXd costs = (input.rowwise() - output.row(t)).rowwise().norm();
            m_prefix.row(t + 1).tail(input.rows()) = m_prefix.row(t).head(input.rows()) + costs.transpose();
        }
    }
    int output_frames() const { return int(m_prefix.rows()) - 1; }
    int input_frames() const { return int(m_prefix.cols()) - 1; }
    // Output frames [t_end - w, t_end) against input frames [s_end - w, s_end).
    double window(int t_end, int s_end, int w) const { return m_prefix(t_end, s_end) - m_prefix(t_end - w, s_end - w); }
    double frame(int t, int s) const { return window(t + 1, s + 1, 1); }

private:
    Eigen::MatrixXd m_prefix;
};

// The reference's coverage loop: input starts 0 .. L_in - w - 1, each against every output start.
void count_covered(const DiagonalCosts& costs, int w, double threshold, int& covered, int& windows) {
    for (int s = 0; s + w < costs.input_frames(); ++s) {
        double best = kInfinity;
        for (int t = 0; t + w <= costs.output_frames(); ++t) best = std::min(best, costs.window(t + w, s + w, w));
        covered += best / w < threshold ? 1 : 0;
        ++windows;
    }
}

double local_diversity(const std::vector<DiagonalCosts>& inputs, int frames, int w) {
    double sum = 0.0;
    int windows = 0;
    for (int t = 0; t + w < frames; ++t) {
        double best = kInfinity;
        for (const DiagonalCosts& costs : inputs)
            for (int s = 0; s + w <= costs.input_frames(); ++s) best = std::min(best, costs.window(t + w, s + w, w));
        sum += best / w;
        ++windows;
    }
    return windows > 0 ? sum / windows : 0.0;
}

// best[t] = the cheapest split of output frames [0, t) into segments of at least `min_len`
// frames. ending[k][s] = the cheapest split of [0, t) whose last segment ends aligned with
// input k's frame s - 1: either a fresh segment of exactly min_len frames after best[t -
// min_len], or the same alignment one frame shorter extended by one frame. Together they
// give the reference's min over all segment starts and input offsets.
double global_diversity(const std::vector<DiagonalCosts>& inputs, int frames, int min_len) {
    std::vector<double> best(size_t(frames) + 1, kInfinity);
    best[0] = 0.0;
    std::vector<std::vector<double>> ending, previous;
    for (const DiagonalCosts& costs : inputs) ending.emplace_back(size_t(costs.input_frames()) + 1, kInfinity);
    previous = ending;
    for (int t = min_len; t <= frames; ++t) {
        std::swap(ending, previous);
        for (size_t k = 0; k < inputs.size(); ++k) {
            const DiagonalCosts& costs = inputs[k];
            for (int s = 0; s <= costs.input_frames(); ++s) {
                double value = kInfinity;
                if (s >= min_len) {
                    const double fresh = best[size_t(t - min_len)] + costs.window(t, s, min_len);
                    const double extended = previous[k][size_t(s - 1)] + costs.frame(t - 1, s - 1);
                    value = std::min(fresh, extended);
                }
                ending[k][size_t(s)] = value;
                best[size_t(t)] = std::min(best[size_t(t)], value);
            }
        }
    }
    return best[size_t(frames)] / frames;
}

// SinMDM's inter_diversity_dist: || S_i - S_{i-1} ||_F / frames, averaged over i (S_{-1} is the last).
double inter_diversity(const std::vector<Eigen::MatrixXd>& outputs) {
    Eigen::Index frames = outputs.front().rows();
    for (const Eigen::MatrixXd& o : outputs) frames = std::min(frames, o.rows());
    double sum = 0.0;
    for (size_t i = 0; i < outputs.size(); ++i) {
        const Eigen::MatrixXd& before = outputs[(i + outputs.size() - 1) % outputs.size()];
        sum += (outputs[i].topRows(frames) - before.topRows(frames)).norm() / double(frames);
    }
    return sum / double(outputs.size());
}

std::vector<std::string> joint_names(const Skeleton& skeleton, const std::vector<int>& joints) {
    std::vector<std::string> names;
    for (const int j : joints) names.push_back(skeleton.joints[size_t(j)].name);
    return names;
}

Status check_same_skeleton(const Motion& reference, const Motion& motion, const std::string& what) {
    const std::vector<std::string> expected = joint_names(reference.skeleton, compared_joints(reference.skeleton));
    const std::vector<std::string> got = joint_names(motion.skeleton, compared_joints(motion.skeleton));
    if (expected == got) return Ok{};
    return engine_error("expected " + what + " on the first input's skeleton (" + std::to_string(expected.size()) +
                        " joints), got " + std::to_string(got.size()) + " joints" +
                        (expected.size() == got.size() ? " named differently" : ""));
}

Status check_params(const SingleExampleParams& p) {
    if (!(p.fps > 0.0)) return engine_error("expected an evaluation fps above 0");
    if (p.coverage_window < 1 || p.min_segment < 1 || p.local_window < 1)
        return engine_error("expected windows of at least 1 frame");
    return Ok{};
}

Status check_length(const Eigen::MatrixXd& features, int needed, const std::string& what, double fps) {
    if (features.rows() > needed) return Ok{};
    return engine_error("expected " + what + " longer than " + std::to_string(needed) + " frames at " +
                        std::to_string(int(std::lround(fps))) + " fps, got " + std::to_string(features.rows()));
}

}  // namespace

int evaluation_step(double clip_fps, double fps) {
    if (!(clip_fps > 0.0) || !(fps > 0.0)) return 1;
    return std::max(1, int(std::lround(clip_fps / fps)));
}

Eigen::MatrixXd single_example_features(const Motion& motion, int step, double contact_speed_m_s) {
    const std::vector<int> joints = compared_joints(motion.skeleton);
    const std::vector<int> contacts = contact_joints(motion.skeleton);
    const std::vector<int> frames = evaluated_frames(motion, std::max(1, step));
    Eigen::MatrixXd features =
        Eigen::MatrixXd::Zero(Eigen::Index(frames.size()), Eigen::Index(joints.size() * 6 + contacts.size()));
    for (size_t r = 0; r < frames.size(); ++r) {
        const std::span<const double> frame = frame_span(motion.frames, frames[r]);
        for (size_t j = 0; j < joints.size(); ++j) {
            const Quat q = local_transform(motion.skeleton.joints[size_t(joints[j])], frame).rotation;
            write_6d(q, features, Eigen::Index(r), Eigen::Index(j * 6));
        }
    }
    write_contacts(motion, frames, contacts, contact_speed_m_s, int(joints.size() * 6), features);
    return features;
}

Result<SingleExampleMetrics> measure_single_example(const std::vector<const Motion*>& inputs,
                                                    const std::vector<const Motion*>& outputs,
                                                    const SingleExampleParams& params) {
    if (inputs.empty()) return engine_error("expected at least one input");
    if (outputs.empty()) return engine_error("expected at least one output");
    if (Status s = check_params(params); !s) return s.error();
    const Motion& reference = *inputs.front();
    SingleExampleMetrics metrics;
    const auto features_of = [&](const Motion& m) {
        return single_example_features(m, evaluation_step(m.fps, params.fps), params.contact_speed_m_s);
    };
    std::vector<Eigen::MatrixXd> input_features, output_features;
    for (size_t i = 0; i < inputs.size(); ++i) {
        if (Status s = check_same_skeleton(reference, *inputs[i], "input " + std::to_string(i + 1)); !s)
            return s.error();
        input_features.push_back(features_of(*inputs[i]));
        const int needed = std::max({params.coverage_window, params.local_window, params.min_segment - 1});
        if (Status s = check_length(input_features.back(), needed, "input " + std::to_string(i + 1), params.fps); !s)
            return s.error();
        metrics.input_frames.push_back(int(input_features.back().rows()));
    }
    for (size_t o = 0; o < outputs.size(); ++o) {
        if (Status s = check_same_skeleton(reference, *outputs[o], "output " + std::to_string(o + 1)); !s)
            return s.error();
        output_features.push_back(features_of(*outputs[o]));
        const int needed = std::max({params.coverage_window, params.local_window, params.min_segment - 1});
        if (Status s = check_length(output_features.back(), needed, "output " + std::to_string(o + 1), params.fps); !s)
            return s.error();
        metrics.output_frames.push_back(int(output_features.back().rows()));
    }
    for (const Eigen::MatrixXd& out : output_features) {
        std::vector<DiagonalCosts> costs;
        for (const Eigen::MatrixXd& in : input_features) costs.emplace_back(out, in);
        int covered = 0, windows = 0;
        for (const DiagonalCosts& c : costs)
            count_covered(c, params.coverage_window, params.coverage_threshold, covered, windows);
        SingleExampleScores scores;
        scores.coverage = windows > 0 ? double(covered) / windows : 0.0;
        scores.global_diversity = global_diversity(costs, int(out.rows()), params.min_segment);
        scores.local_diversity = local_diversity(costs, int(out.rows()), params.local_window);
        metrics.per_output.push_back(scores);
    }
    for (const SingleExampleScores& s : metrics.per_output) {
        metrics.coverage += s.coverage / double(outputs.size());
        metrics.global_diversity += s.global_diversity / double(outputs.size());
        metrics.local_diversity += s.local_diversity / double(outputs.size());
    }
    if (outputs.size() > 1) metrics.inter_diversity = inter_diversity(output_features);
    metrics.joints = joint_names(reference.skeleton, compared_joints(reference.skeleton));
    metrics.contact_joints = joint_names(reference.skeleton, contact_joints(reference.skeleton));
    metrics.features = int(input_features.front().cols());
    metrics.fps = outputs.front()->fps / evaluation_step(outputs.front()->fps, params.fps);
    return metrics;
}

}  // namespace motex
