#pragma once
// The per-joint seam of patch-based synthesis (paper Sec. 3.2): inside an overlap of n
// frames between what is built (A) and the incoming piece (B), each joint switches from A to
// B at its own frame; the frames are chosen by dynamic programming over the overlap error,
// joints ordered along the kinematic tree, neighbouring joints' cuts kept close.
#include <vector>

#include "core/eigen.h"
#include "core/skeleton.h"
#include "core/texture.h"

namespace motex {

struct SeamParams {
    int max_neighbor_gap = 2;  // a joint's cut is at most this many frames from its parent's
    double smoothness = 0.0;   // extra cost per frame of gap between neighbouring cuts (in error units)
    int blend = 4;             // frames blended around each joint's cut (0 = hard cut)
};

// Which texture columns belong to each joint (root deltas count as the root-motion joint),
// in joint order; joints without columns get an empty group.
std::vector<std::vector<int>> joint_column_groups(const Skeleton& skeleton, const std::vector<TextureColumn>& columns);

// The cut frame in [0, n) of every joint for overlapping windows a and b (both n x columns):
// joint j takes a's rows before cut[j] and b's rows from cut[j] on. Minimizes the sum over
// joints of the squared difference between a and b at the cut row plus the smoothness
// cost, subject to |cut[j] - cut[parent(j)]| <= max_neighbor_gap.
std::vector<int> find_seam(const Skeleton& skeleton, const std::vector<std::vector<int>>& groups,
                           const Eigen::Ref<const TextureMatrix>& a, const Eigen::Ref<const TextureMatrix>& b,
                           const SeamParams& params);

// Writes the joined overlap: rows of a before each joint's cut, b's after, with a linear
// cross-fade of params.blend frames centred on the cut (see seam_weight). `out` (n x columns)
// may be the same storage as a or b: each sample is read before it is written.
void apply_seam(const std::vector<std::vector<int>>& groups, const std::vector<int>& cuts,
                const Eigen::Ref<const TextureMatrix>& a, const Eigen::Ref<const TextureMatrix>& b,
                const SeamParams& params, Eigen::Ref<TextureMatrix> out);

// b's weight in [0, 1] at `row` of an overlap of `rows` rows for a joint cut at `cut` (what
// apply_seam uses): 0 before the cross-fade, 1 after it. The fade of `blend` frames is centred
// on the cut and shifted to lie inside the overlap. apply_seam switches columns that are in
// no group at the middle row.
double seam_weight(int row, int cut, int rows, int blend);

}  // namespace motex
