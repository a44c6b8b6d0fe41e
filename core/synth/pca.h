#pragma once
// pca, PCA strides: near-regular synthesis (paper Sec. 5, after Liu, Lin and Hays 2004).
// The strides of the input walks are time-normalized to one common length, averaged into the
// mean stride and decomposed into principal components; a new stride is
// mean + sum_k c_k sigma_k u_k, re-timed to a real stride's duration (so a short stride is
// not stretched to the longest one: the paper's foot-sliding problem) and joined to the one
// before with the per-joint seam patch uses (core/synth/join.h), as tile does.
#include <cstdint>
#include <vector>

#include "core/analysis/strides.h"
#include "core/eigen.h"
#include "core/error.h"
#include "core/random.h"
#include "core/synth/join.h"
#include "core/synth/method.h"
#include "core/texture.h"

namespace motex {

// The model's parameters (build_pca_model); PcaSynthesisParams below are the method's.
struct PcaParams {
    // Frames of lead-in wanted before each stride's start (in the stride's own frames), kept
    // in the model so every new stride carries its own approach for the seam join.
    int margin_frames = 0;
    int max_components = 0;  // keep at most this many components (0: every one with variance)
};

// The strides of the inputs as samples of one distribution. Each stride is resampled
// linearly in time to `length` samples over [first, last + 1) (sample i at input frame
// first + i * duration / length), after `lead` samples of lead-in at the same rate; the
// samples x columns block is flattened sample-major (index sample * columns + c) into one
// column of `strides`. The lead-in is the clip's frames before the stride; where the clip
// starts too soon, the stride's own end stands in for them (a stride is one period of the
// walk: frame first - j is close to frame last + 1 - j), shifted to meet the stride's first
// frame. Rotation columns are unwrapped, so linear resampling and averaging are meaningful;
// each stride's angle columns are shifted by whole turns to the first stride's, so a
// 360-degree ambiguity between clips does not become variance.
//
// PCA runs on weighted columns (texture_column_weights): rotations share one scale, every
// other column (speeds in length units per second, height) is divided by its own standard
// deviation, so no unit dominates the components. `components` is stored back in texture
// units (a zero-weight, constant column gets 0), so reconstruction needs no weights.
struct PcaModel {
    int length = 0;                  // L: the mean stride duration in frames, rounded
    int lead = 0;                    // samples of lead-in before each stride's first frame
    int columns = 0;                 // texture columns
    Eigen::RowVectorXd weights;      // the column weights PCA ran on
    Eigen::MatrixXd strides;         // samples() * columns x S: each real stride, resampled
    Eigen::VectorXd mean;            // the mean stride, flattened like a column of `strides`
    Eigen::MatrixXd components;      // samples() * columns x K: u_k (unit norm in weighted units)
    Eigen::VectorXd sigma;           // K: standard deviation of the coefficients along u_k
    Eigen::VectorXd explained;       // K: share of the total variance, decreasing (sums to 1 with all kept)
    Eigen::MatrixXd coefficients;    // S x K: each real stride's coefficients, in sigma units
    std::vector<int> durations;      // S: each real stride's duration in frames
    std::vector<int> stride_clip;    // S: the input each stride came from
    std::vector<Stride> sources;     // S: where in that input
    double mahalanobis_bound = 0.0;  // largest Mahalanobis distance of a real stride from the mean

    int samples() const { return lead + length; }
    int stride_count() const { return static_cast<int>(durations.size()); }
    int component_count() const { return static_cast<int>(sigma.size()); }
    // Rows of lead-in a stride re-timed to `frames` frames carries before itself.
    int lead_frames(int frames) const;
};

// Builds the model from the strides of every input (strides[k] are clip k's, inside it).
// All inputs must have the same texture columns. K is at most S - 1 (and params.max_components):
// components whose variance is negligible next to the largest are dropped, so one stride
// gives K = 0 (every new stride is that stride). Fails on no strides, strides outside their
// clip, inputs with different columns or non-finite values.
Result<PcaModel> build_pca_model(const std::vector<Texture>& inputs, const std::vector<std::vector<Stride>>& strides,
                                 const PcaParams& params = {});

// The stride with the given coefficients (in sigma units; missing ones are 0, extra ones
// ignored), re-timed to `frames` frames (>= 1) after `before` rows of lead-in:
// (before + frames) x columns. Rows before the model's lead-in (lead_frames) repeat its
// first sample.
TextureMatrix reconstruct_stride(const PcaModel& model, const std::vector<double>& coefficients, int frames,
                                 int before = 0);

// Mahalanobis distance of `coefficients` (sigma units) from the mean: their Euclidean norm.
double mahalanobis_distance(const std::vector<double>& coefficients);

// K coefficients drawn at random inside the data's own bound: independent standard normals,
// redrawn while their Mahalanobis distance exceeds model.mahalanobis_bound (so no new stride
// lies farther from the mean than the real ones). Empty for K = 0.
std::vector<double> random_coefficients(const PcaModel& model, Random& random);

struct PcaSynthesisParams : JoinParams {  // overlap (also the model's lead-in) may be 0
    std::vector<double> coefficients;     // per component, in sigma (empty: random per stride)
};

// PCA synthesis of params.frames frames from input.textures and input.strides. Each new
// stride uses params.coefficients (every stride the same; missing components 0) or, when
// empty, random_coefficients per stride; its duration is drawn uniformly from the real
// strides' durations. The first stride is placed whole, each next one is sewn on with the
// per-joint seam (params.overlap frames, params.blend cross-faded) over the last rows built
// and its own lead-in, so the stride grid does not move (the model keeps params.overlap
// frames of lead-in). The last stride is cut to the exact length.
// Provenance is -1 everywhere (every sample is made); seams are the join frames. All random
// choices come from one motex::Random seeded with params.seed. Steps `control` once per
// stride made; a cancel returns cancelled_error(). Fails when the inputs or strides are
// invalid (see build_pca_model), frames, overlap or blend are out of range, or more
// coefficients are given than the model has components.
Result<MethodOutput> synthesize_pca(const MethodInput& input, const PcaSynthesisParams& params, RunControl& control);

}  // namespace motex
