#pragma once
// The pieces patch, tile, pca and loop share to join windows of real frames: the check of
// their inputs, the fast overlap search, the per-joint seam join with provenance and the copy
// of whole rows. The column weights they compare in are texture_column_weights
// (core/texture.h), which analysis uses too.
#include <cstdint>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/skeleton.h"
#include "core/synth/method_output.h"
#include "core/synth/seam.h"
#include "core/texture.h"

namespace motex {

// What the three methods that join pieces (patch, tile, pca) take alike.
struct JoinParams {
    int frames = 1200;  // output length, 1 .. kMaxSynthesisFrames
    std::uint64_t seed = 1;
    int overlap = 20;  // frames of each join, min_overlap .. kMaxOverlapFrames
    int blend = 4;     // frames cross-faded around each joint's cut, 0 or more
};

// Ok when frames, overlap (at least `min_overlap`) and blend are in range; else the broken rule.
Status check_join_params(const JoinParams& params, int min_overlap);

// Ok when the textures can be searched together as clips of `skeleton` (at least one, same
// columns, joints in range, finite values); otherwise says what is wrong.
Status check_textures(const Skeleton& skeleton, const std::vector<Texture>& inputs);

// The squared weighted distance between an n-frame tail and every n-frame window of every
// input, without nested loops: ||a||^2 - 2 a.b + ||b||^2, with ||b||^2 a sliding sum of row
// norms (precomputed) and the cross term one matrix product per clip. Holds weighted copies
// of the inputs; search() reuses its buffers (not thread-safe).
class OverlapSearch {
public:
    OverlapSearch(const std::vector<Texture>& inputs, const Eigen::RowVectorXd& weights, int overlap);

    int overlap() const { return m_overlap; }
    int clip_count() const { return static_cast<int>(m_scaled.size()); }
    // Windows of clip k: starts 0 .. window_count(k) - 1 (0 when the clip is shorter than n).
    int window_count(int clip) const { return static_cast<int>(m_window_norms[static_cast<size_t>(clip)].size()); }

    // tail: overlap x columns, unweighted. Returns per clip the distance of each window
    // start (valid until the next call).
    const std::vector<Eigen::VectorXd>& search(const Eigen::Ref<const TextureMatrix>& tail);

private:
    int m_overlap = 0;
    Eigen::RowVectorXd m_weights;
    std::vector<TextureMatrix> m_scaled;          // per clip: values .* weights
    std::vector<Eigen::VectorXd> m_window_norms;  // per clip: sum of squared weighted rows per window
    std::vector<Eigen::VectorXd> m_distances;     // per clip: result of the last search
    std::vector<Eigen::MatrixXd> m_cross;         // per clip scratch: frames x overlap
    TextureMatrix m_tail;                         // weighted tail
};

// Sews an incoming window b onto rows [row, row + n) of an output with the per-joint seam:
// those rows (values and provenance) already hold the outgoing side a. The cut is chosen on
// weighted values (texture_column_weights), so all columns count in one unit. Samples that
// end up wholly b get provenance (b_clip, b_first + i); blended ones -1.
class SeamJoiner {
public:
    SeamJoiner(const Skeleton& skeleton, const std::vector<TextureColumn>& columns, const Eigen::RowVectorXd& weights,
               const SeamParams& params);

    // Returns the cut row of each joint (relative to `row`); empty for n == 0.
    std::vector<int> join(MethodOutput& out, int row, const Eigen::Ref<const TextureMatrix>& b, int b_clip,
                          int b_first);

    const std::vector<std::vector<int>>& groups() const { return m_groups; }
    const SeamParams& params() const { return m_params; }

private:
    const Skeleton& m_skeleton;
    std::vector<std::vector<int>> m_groups;
    Eigen::RowVectorXd m_weights;
    SeamParams m_params;
    TextureMatrix m_a, m_b, m_joined;  // buffers reused between joins
};

// The output frame a seam "lands" on, for seam metrics: row + the rounded mean cut.
int seam_frame(int row, const std::vector<int>& cuts);

// Copies `count` frames of `input` (clip index `clip`) from `first` on into rows from `row`
// of `out`, with their provenance. Nothing for count <= 0.
void copy_input_rows(MethodOutput& out, int row, const Texture& input, int clip, int first, int count);

}  // namespace motex
