#include "core/synth/seam.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace motex {

namespace {

// Per joint and overlap row: the squared difference between a and b over the joint's columns.
Eigen::MatrixXd cut_costs(const std::vector<std::vector<int>>& groups, const Eigen::Ref<const TextureMatrix>& a,
                          const Eigen::Ref<const TextureMatrix>& b) {
    Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(a.rows(), static_cast<Eigen::Index>(groups.size()));
    for (size_t j = 0; j < groups.size(); ++j)
        for (int c : groups[j])
            cost.col(static_cast<Eigen::Index>(j)) += (a.col(c) - b.col(c)).array().square().matrix();
    return cost;
}

}  // namespace

std::vector<std::vector<int>> joint_column_groups(const Skeleton& skeleton, const std::vector<TextureColumn>& columns) {
    std::vector<std::vector<int>> groups(static_cast<size_t>(skeleton.joint_count()));
    for (size_t c = 0; c < columns.size(); ++c) {
        const int joint = columns[c].joint;
        if (joint >= 0 && joint < skeleton.joint_count())
            groups[static_cast<size_t>(joint)].push_back(static_cast<int>(c));
    }
    return groups;
}

// Exact min-sum over the kinematic tree: joints are stored parents before children, so one
// pass from the last joint to the first sends each joint's best subtree cost to its parent
// (for every parent cut), and one pass forward reads the choices back.
std::vector<int> find_seam(const Skeleton& skeleton, const std::vector<std::vector<int>>& groups,
                           const Eigen::Ref<const TextureMatrix>& a, const Eigen::Ref<const TextureMatrix>& b,
                           const SeamParams& params) {
    const int joints = skeleton.joint_count();
    const int n = static_cast<int>(a.rows());
    if (n == 0 || a.rows() != b.rows() || a.cols() != b.cols() || static_cast<int>(groups.size()) != joints) return {};
    const int gap = std::max(params.max_neighbor_gap, 0);

    Eigen::MatrixXd subtree = cut_costs(groups, a, b);          // n x joints; children's messages added below
    Eigen::MatrixXi choice = Eigen::MatrixXi::Zero(n, joints);  // joint's best cut for each parent cut
    for (int j = joints - 1; j >= 0; --j) {
        const int parent = skeleton.joints[static_cast<size_t>(j)].parent;
        if (parent < 0 || parent >= j) continue;
        for (int t = 0; t < n; ++t) {
            double best = std::numeric_limits<double>::infinity();
            int best_s = t;
            // Nearest cuts first, so ties keep the joint with its parent.
            for (int d = 0; d <= gap; ++d) {
                for (int s : {t - d, t + d}) {
                    if (s < 0 || s >= n) continue;  // d = 0 visits t twice; harmless
                    const double value = subtree(s, j) + params.smoothness * d;
                    if (value < best) {
                        best = value;
                        best_s = s;
                    }
                }
            }
            subtree(t, parent) += best;
            choice(t, j) = best_s;
        }
    }

    std::vector<int> cuts(static_cast<size_t>(joints), 0);
    for (int j = 0; j < joints; ++j) {
        const int parent = skeleton.joints[static_cast<size_t>(j)].parent;
        if (parent >= 0 && parent < j) {
            cuts[static_cast<size_t>(j)] = choice(cuts[static_cast<size_t>(parent)], j);
        } else {
            Eigen::Index best = 0;
            subtree.col(j).minCoeff(&best);
            cuts[static_cast<size_t>(j)] = static_cast<int>(best);
        }
    }
    return cuts;
}

double seam_weight(int row, int cut, int rows, int blend) {
    const int fade = std::min(std::max(blend, 0), rows);
    if (fade == 0) return row >= cut ? 1.0 : 0.0;
    const int start = std::clamp(cut - fade / 2, 0, rows - fade);
    return std::clamp(static_cast<double>(row - start + 1) / (fade + 1), 0.0, 1.0);
}

void apply_seam(const std::vector<std::vector<int>>& groups, const std::vector<int>& cuts,
                const Eigen::Ref<const TextureMatrix>& a, const Eigen::Ref<const TextureMatrix>& b,
                const SeamParams& params, Eigen::Ref<TextureMatrix> out) {
    const int n = static_cast<int>(a.rows());
    std::vector<int> cut_of_column(static_cast<size_t>(a.cols()), n / 2);
    for (size_t j = 0; j < groups.size() && j < cuts.size(); ++j)
        for (int c : groups[j])
            if (c >= 0 && c < a.cols()) cut_of_column[static_cast<size_t>(c)] = cuts[j];
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
        const int cut = cut_of_column[static_cast<size_t>(c)];
        for (int t = 0; t < n; ++t) {
            const double w = seam_weight(t, cut, n, params.blend);
            out(t, c) = (1.0 - w) * a(t, c) + w * b(t, c);
        }
    }
}

}  // namespace motex
