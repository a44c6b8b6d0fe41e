#pragma once
// Method 3, patch-based synthesis: quilting in time (paper Sec. 3.2, after Efros and Freeman
// 2001). The output grows by pieces of patch_frames frames; each piece comes from the window
// of the inputs whose first `overlap` frames best match the end of what is built, and is
// sewn on with the per-joint seam of core/synth/seam.h. Also the pieces tile and loop share:
// column weights, the fast overlap search and the seam join with provenance.
#include <cstdint>
#include <string>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/skeleton.h"
#include "core/synth/method_output.h"
#include "core/synth/seam.h"
#include "core/synth/synthesis.h"
#include "core/synth/texture.h"

namespace motex {

// Per-column factor that makes distances compare across units: rotation columns share one
// scale (1 / the RMS of their standard deviations over all inputs, so a still joint's noise
// does not count as much as a swinging leg), every other column (speeds, yaw rate, height,
// positions) is divided by its own standard deviation. Constant non-angle columns get 0.
// All inputs must have the same column count (check_textures).
Eigen::RowVectorXd texture_column_weights(const std::vector<Texture>& inputs);

// Empty when the textures can be searched together as clips of `skeleton` (at least one,
// same columns, joints in range, finite values); otherwise says what is wrong.
std::string check_textures(const Skeleton& skeleton, const std::vector<Texture>& inputs);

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

// Patch synthesis of settings.frames frames from `inputs` (clips of one skeleton): starts
// with a random block of overlap + patch_frames real frames, then repeatedly finds the
// windows whose overlap-frame start matches the built tail, draws one at random (seeded)
// among the local minima within (1 + settings.epsilon) of the best, and sews it on
// (settings.blend frames cross-faded around each joint's cut). A window of the clip the tail
// came from must start at least max(settings.min_jump, 1) frames away from the tail's own
// continuation, so a clip never simply continues itself: the longest verbatim run is at
// most overlap + patch_frames. Fails when the settings are out of range or no input is long
// enough; deterministic for a given seed.
Result<MethodOutput> synthesize_patch(const Skeleton& skeleton, const std::vector<Texture>& inputs,
                                      const SynthesisSettings& settings);

}  // namespace motex
