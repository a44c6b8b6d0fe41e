#include "core/synth/join.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/synth/settings.h"

namespace motex {

Status check_join_params(const JoinParams& s, int min_overlap) {
    if (s.frames < 1 || s.frames > kMaxSynthesisFrames)
        return engine_error("expected frames in [1, " + std::to_string(kMaxSynthesisFrames) + "], got " +
                            std::to_string(s.frames));
    if (s.overlap < min_overlap || s.overlap > kMaxOverlapFrames)
        return engine_error("expected overlap in [" + std::to_string(min_overlap) + ", " +
                            std::to_string(kMaxOverlapFrames) + "], got " + std::to_string(s.overlap));
    if (s.blend < 0) return engine_error("expected blend >= 0, got " + std::to_string(s.blend));
    return Ok{};
}

Status check_textures(const Skeleton& skeleton, const std::vector<Texture>& inputs) {
    if (inputs.empty()) return engine_error("expected at least one input clip");
    const Texture& first = inputs.front();
    if (first.columns.empty() || static_cast<Eigen::Index>(first.columns.size()) != first.values.cols())
        return engine_error("expected input 1 to have one column descriptor per texture column");
    for (const TextureColumn& c : first.columns)
        if (c.joint < 0 || c.joint >= skeleton.joint_count())
            return engine_error("expected texture columns of joints of the skeleton");
    for (size_t i = 0; i < inputs.size(); ++i) {
        const Texture& t = inputs[i];
        const std::string which = "input " + std::to_string(i + 1);
        if (t.values.cols() != first.values.cols() || t.columns.size() != first.columns.size())
            return engine_error("expected " + which + " to have " + std::to_string(first.values.cols()) +
                                " texture columns, got " + std::to_string(t.values.cols()));
        for (size_t c = 0; c < t.columns.size(); ++c)
            if (t.columns[c].joint != first.columns[c].joint || t.columns[c].root_delta != first.columns[c].root_delta)
                return engine_error("expected " + which + " to have the same texture columns as input 1");
        if (!t.values.allFinite()) return engine_error("expected finite values in " + which);
    }
    return Ok{};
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

void copy_input_rows(MethodOutput& out, int row, const Texture& input, int clip, int first, int count) {
    if (count <= 0) return;
    out.values.middleRows(row, count) = input.values.middleRows(first, count);
    for (int i = 0; i < count; ++i) {
        out.provenance.clip.row(row + i).setConstant(clip);
        out.provenance.frame.row(row + i).setConstant(first + i);
    }
}

}  // namespace motex
