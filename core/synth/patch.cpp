#include "core/synth/patch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace motex {

namespace {

struct ColumnStats {
    Eigen::RowVectorXd mean, std;
};

// Mean and standard deviation of every column over all inputs' frames together.
ColumnStats pooled_column_stats(const std::vector<Texture>& inputs) {
    const Eigen::Index columns = inputs.front().values.cols();
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(columns), sum_sq = Eigen::RowVectorXd::Zero(columns);
    double count = 0.0;
    for (const Texture& t : inputs) {
        sum += t.values.colwise().sum();
        count += static_cast<double>(t.values.rows());
    }
    ColumnStats stats;
    stats.mean = sum / std::max(count, 1.0);
    for (const Texture& t : inputs)
        sum_sq += (t.values.rowwise() - stats.mean).array().square().colwise().sum().matrix();
    stats.std = (sum_sq / std::max(count - 1.0, 1.0)).array().sqrt().matrix();
    return stats;
}

struct Window {
    int clip = 0;
    int start = 0;
    double distance = 0.0;
};

// Local minima (over window starts) within (1 + tolerance) of the best admissible window.
// `admissible(clip, start)` says which windows may be used.
template <class Admissible>
std::vector<Window> near_best_windows(const std::vector<Eigen::VectorXd>& distances, double tolerance,
                                      const Admissible& admissible) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < distances.size(); ++k)
        for (Eigen::Index s = 0; s < distances[k].size(); ++s)
            if (admissible(static_cast<int>(k), static_cast<int>(s))) best = std::min(best, distances[k][s]);
    std::vector<Window> out;
    if (!std::isfinite(best)) return out;
    const double limit = best * (1.0 + std::max(tolerance, 0.0)) + 1e-12;
    for (size_t k = 0; k < distances.size(); ++k) {
        const Eigen::VectorXd& d = distances[k];
        for (Eigen::Index s = 0; s < d.size(); ++s) {
            const int clip = static_cast<int>(k), start = static_cast<int>(s);
            if (d[s] > limit || !admissible(clip, start)) continue;
            const bool left_ok = s == 0 || !admissible(clip, start - 1) || d[s] <= d[s - 1];
            const bool right_ok = s + 1 == d.size() || !admissible(clip, start + 1) || d[s] < d[s + 1];
            if (left_ok && right_ok) out.push_back({clip, start, d[s]});
        }
    }
    return out;
}

Status fail(const std::string& message) { return make_error("", message); }

Status check_patch_settings(const SynthesisSettings& s) {
    if (s.frames < 1 || s.frames > kMaxSynthesisFrames)
        return fail("expected frames in [1, " + std::to_string(kMaxSynthesisFrames) + "], got " +
                    std::to_string(s.frames));
    if (s.overlap < 1 || s.overlap > kMaxOverlapFrames)
        return fail("expected overlap in [1, " + std::to_string(kMaxOverlapFrames) + "], got " +
                    std::to_string(s.overlap));
    if (s.patch_frames < 1 || s.patch_frames > kMaxSynthesisFrames)
        return fail("expected patch_frames in [1, " + std::to_string(kMaxSynthesisFrames) + "], got " +
                    std::to_string(s.patch_frames));
    if (s.min_jump < 0) return fail("expected min_jump >= 0, got " + std::to_string(s.min_jump));
    if (s.blend < 0) return fail("expected blend >= 0, got " + std::to_string(s.blend));
    if (!(s.epsilon >= 0.0) || !std::isfinite(s.epsilon))
        return fail("expected epsilon >= 0, got " + std::to_string(s.epsilon));
    return Ok{};
}

void copy_rows(MethodOutput& out, int row, const Texture& input, int clip, int first, int count) {
    out.values.middleRows(row, count) = input.values.middleRows(first, count);
    for (int i = 0; i < count; ++i) {
        out.provenance.clip.row(row + i).setConstant(clip);
        out.provenance.frame.row(row + i).setConstant(first + i);
    }
}

}  // namespace

Eigen::RowVectorXd texture_column_weights(const std::vector<Texture>& inputs) {
    if (inputs.empty()) return {};
    const ColumnStats stats = pooled_column_stats(inputs);
    const std::vector<TextureColumn>& columns = inputs.front().columns;
    double angle_var = 0.0;
    int angles = 0;
    for (Eigen::Index c = 0; c < stats.std.size(); ++c)
        if (static_cast<size_t>(c) < columns.size() && columns[static_cast<size_t>(c)].is_angle) {
            angle_var += stats.std[c] * stats.std[c];
            ++angles;
        }
    const double angle_scale = angles > 0 && angle_var > 0.0 ? std::sqrt(angle_var / angles) : 1.0;
    Eigen::RowVectorXd w(stats.std.size());
    for (Eigen::Index c = 0; c < w.size(); ++c) {
        const bool angle = static_cast<size_t>(c) < columns.size() && columns[static_cast<size_t>(c)].is_angle;
        if (angle)
            w[c] = 1.0 / angle_scale;
        else
            w[c] = stats.std[c] > 1e-9 * (1.0 + std::abs(stats.mean[c])) ? 1.0 / stats.std[c] : 0.0;
    }
    return w;
}

std::string check_textures(const Skeleton& skeleton, const std::vector<Texture>& inputs) {
    if (inputs.empty()) return "expected at least one input clip";
    const Texture& first = inputs.front();
    if (first.columns.empty() || static_cast<Eigen::Index>(first.columns.size()) != first.values.cols())
        return "expected input 1 to have one column descriptor per texture column";
    for (const TextureColumn& c : first.columns)
        if (c.joint < 0 || c.joint >= skeleton.joint_count())
            return "expected texture columns of joints of the skeleton";
    for (size_t i = 0; i < inputs.size(); ++i) {
        const Texture& t = inputs[i];
        const std::string which = "input " + std::to_string(i + 1);
        if (t.values.cols() != first.values.cols() || t.columns.size() != first.columns.size())
            return "expected " + which + " to have " + std::to_string(first.values.cols()) + " texture columns, got " +
                   std::to_string(t.values.cols());
        for (size_t c = 0; c < t.columns.size(); ++c)
            if (t.columns[c].joint != first.columns[c].joint || t.columns[c].root_delta != first.columns[c].root_delta)
                return "expected " + which + " to have the same texture columns as input 1";
        if (!t.values.allFinite()) return "expected finite values in " + which;
    }
    return {};
}

OverlapSearch::OverlapSearch(const std::vector<Texture>& inputs, const Eigen::RowVectorXd& weights, int overlap)
    : m_overlap(std::max(overlap, 1)), m_weights(weights) {
    for (const Texture& t : inputs) {
        m_scaled.push_back(t.values.array().rowwise() * weights.array());
        const TextureMatrix& x = m_scaled.back();
        const Eigen::Index windows = std::max<Eigen::Index>(x.rows() - m_overlap + 1, 0);
        // Sliding sum of the squared row norms via a prefix sum.
        Eigen::VectorXd prefix(x.rows() + 1);
        prefix[0] = 0.0;
        for (Eigen::Index r = 0; r < x.rows(); ++r) prefix[r + 1] = prefix[r] + x.row(r).squaredNorm();
        m_window_norms.emplace_back(windows);
        for (Eigen::Index s = 0; s < windows; ++s) m_window_norms.back()[s] = prefix[s + m_overlap] - prefix[s];
        m_distances.emplace_back(windows);
        m_cross.emplace_back(windows > 0 ? x.rows() : 0, m_overlap);  // clips shorter than n are never searched
    }
    m_tail.resize(m_overlap, weights.size());
}

const std::vector<Eigen::VectorXd>& OverlapSearch::search(const Eigen::Ref<const TextureMatrix>& tail) {
    m_tail = tail.array().rowwise() * m_weights.array();
    const double tail_norm = m_tail.squaredNorm();
    for (size_t k = 0; k < m_scaled.size(); ++k) {
        Eigen::VectorXd& d = m_distances[k];
        const Eigen::Index windows = d.size();
        if (windows == 0) continue;
        // cross(s, i) = x_{s} . tail_i; the window at s needs the diagonal sum over i of cross(s + i, i).
        m_cross[k].noalias() = m_scaled[k] * m_tail.transpose();
        d = m_window_norms[k].array() + tail_norm;
        for (int i = 0; i < m_overlap; ++i) d.noalias() -= 2.0 * m_cross[k].col(i).segment(i, windows);
        d = d.cwiseMax(0.0);  // rounding can dip a perfect match below zero
    }
    return m_distances;
}

SeamJoiner::SeamJoiner(const Skeleton& skeleton, const std::vector<TextureColumn>& columns,
                       const Eigen::RowVectorXd& weights, const SeamParams& params)
    : m_skeleton(skeleton), m_groups(joint_column_groups(skeleton, columns)), m_weights(weights), m_params(params) {}

std::vector<int> SeamJoiner::join(MethodOutput& out, int row, const Eigen::Ref<const TextureMatrix>& b, int b_clip,
                                  int b_first) {
    const Eigen::Index n = b.rows();
    if (n == 0) return {};
    m_a = out.values.middleRows(row, n).array().rowwise() * m_weights.array();
    m_b = b.array().rowwise() * m_weights.array();
    const std::vector<int> cuts = find_seam(m_skeleton, m_groups, m_a, m_b, m_params);
    m_joined.resize(n, b.cols());
    apply_seam(m_groups, cuts, out.values.middleRows(row, n), b, m_params, m_joined);
    out.values.middleRows(row, n) = m_joined;

    // Provenance follows the weights apply_seam used: wholly b, wholly a (unchanged) or made.
    std::vector<int> cut_of_column(static_cast<size_t>(b.cols()), static_cast<int>(n / 2));
    for (size_t j = 0; j < m_groups.size(); ++j)
        for (int c : m_groups[j]) cut_of_column[static_cast<size_t>(c)] = cuts[j];
    for (Eigen::Index c = 0; c < b.cols(); ++c)
        for (int t = 0; t < n; ++t) {
            const double w = seam_weight(t, cut_of_column[static_cast<size_t>(c)], static_cast<int>(n), m_params.blend);
            if (w >= 1.0) {
                out.provenance.clip(row + t, c) = b_clip;
                out.provenance.frame(row + t, c) = b_first + t;
            } else if (w > 0.0) {
                out.provenance.clip(row + t, c) = -1;
                out.provenance.frame(row + t, c) = -1;
            }
        }
    return cuts;
}

int seam_frame(int row, const std::vector<int>& cuts) {
    if (cuts.empty()) return row;
    double sum = 0.0;
    for (int c : cuts) sum += c;
    return row + static_cast<int>(std::lround(sum / static_cast<double>(cuts.size())));
}

Result<MethodOutput> synthesize_patch(const Skeleton& skeleton, const std::vector<Texture>& inputs,
                                      const SynthesisSettings& settings) {
    if (const std::string problem = check_textures(skeleton, inputs); !problem.empty()) return make_error("", problem);
    if (Status ok = check_patch_settings(settings); !ok) return ok.error();
    const int n = settings.overlap;
    const int first_block = std::min(settings.frames, n + settings.patch_frames);

    // Start: a random block of real frames, drawn uniformly over every admissible start.
    std::mt19937_64 rng(settings.seed);
    std::vector<Window> starts;
    for (size_t k = 0; k < inputs.size(); ++k)
        for (int s = 0; s + first_block <= inputs[k].frame_count(); ++s)
            starts.push_back({static_cast<int>(k), s, 0.0});
    if (starts.empty())
        return make_error("", "expected an input clip of at least " + std::to_string(first_block) +
                                  " frames (overlap + patch_frames)");
    const Window start = starts[std::uniform_int_distribution<size_t>(0, starts.size() - 1)(rng)];

    MethodOutput out;
    const int columns = inputs.front().column_count();
    out.values.resize(settings.frames, columns);
    out.provenance.resize(settings.frames, columns);
    copy_rows(out, 0, inputs[static_cast<size_t>(start.clip)], start.clip, start.start, first_block);
    out.notes.push_back("start: clip " + std::to_string(start.clip) + " frame " + std::to_string(start.start));

    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    OverlapSearch search(inputs, weights, n);
    SeamParams seam_params;
    seam_params.blend = settings.blend;
    SeamJoiner joiner(skeleton, inputs.front().columns, weights, seam_params);
    const int min_jump = std::max(settings.min_jump, 1);

    int built = first_block;
    int last_clip = start.clip, last_frame = start.start + first_block - 1;
    while (built < settings.frames) {
        const int need = std::min(settings.patch_frames, settings.frames - built);
        // The window that would merely continue the tail starts at last_frame - n + 1.
        const int continuation = last_frame - n + 1;
        const auto admissible = [&](int clip, int s) {
            if (s + n + need > inputs[static_cast<size_t>(clip)].frame_count()) return false;
            return clip != last_clip || std::abs(s - continuation) >= min_jump;
        };
        const std::vector<Window> candidates =
            near_best_windows(search.search(out.values.middleRows(built - n, n)), settings.epsilon, admissible);
        if (candidates.empty())
            return make_error(
                "", "expected an input window of " + std::to_string(n + need) +
                        " frames at least min_jump frames from the tail's own continuation (at output frame " +
                        std::to_string(built) + ")");
        const Window pick = candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(rng)];
        const Texture& input = inputs[static_cast<size_t>(pick.clip)];
        const std::vector<int> cuts =
            joiner.join(out, built - n, input.values.middleRows(pick.start, n), pick.clip, pick.start);
        copy_rows(out, built, input, pick.clip, pick.start + n, need);
        out.seams.push_back(seam_frame(built - n, cuts));
        out.notes.push_back("piece at " + std::to_string(built - n) + ": clip " + std::to_string(pick.clip) +
                            " frames " + std::to_string(pick.start) + ".." + std::to_string(pick.start + n + need - 1) +
                            " (of " + std::to_string(candidates.size()) + " near-best)");
        built += need;
        last_clip = pick.clip;
        last_frame = pick.start + n + need - 1;
    }
    return out;
}

}  // namespace motex
