#include "core/synth/multiscale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/random.h"
#include "core/synth/join.h"
#include "core/synth/settings.h"

namespace motex {

namespace {

constexpr double kPyramidFactor = 0.75;  // each level 0.75 times as long as the next finer one
constexpr int kMatchBlock = 64;          // output patches matched per step of the run control

Status check_multiscale_params(const MultiscaleParams& p) {
    const auto outside = [](const char* name, double low, double high, double value) {
        return engine_error(std::string("expected ") + name + " between " + std::to_string(low) + " and " +
                            std::to_string(high) + ", got " + std::to_string(value));
    };
    if (p.frames < 1 || p.frames > kMaxSynthesisFrames) return outside("frames", 1, kMaxSynthesisFrames, p.frames);
    if (!(p.patch_seconds >= kMinPatchSeconds && p.patch_seconds <= kMaxPatchSeconds))
        return outside("patch_seconds", kMinPatchSeconds, kMaxPatchSeconds, p.patch_seconds);
    if (p.coarse_patches < 1 || p.coarse_patches > kMaxCoarsePatches)
        return outside("coarse_patches", 1, kMaxCoarsePatches, p.coarse_patches);
    if (p.rounds < 1 || p.rounds > kMaxRounds) return outside("rounds", 1, kMaxRounds, p.rounds);
    if (!(p.alpha >= kMinAlpha && p.alpha <= kMaxAlpha)) return outside("alpha", kMinAlpha, kMaxAlpha, p.alpha);
    return Ok{};
}

// `values` resampled linearly to `length` rows, first and last rows kept.
TextureMatrix resample_rows(const TextureMatrix& values, int length) {
    const auto n = static_cast<int>(values.rows());
    if (length == n) return values;
    TextureMatrix out(length, values.cols());
    for (int r = 0; r < length; ++r) {
        const double t = length == 1 ? 0.0 : r * static_cast<double>(n - 1) / (length - 1);
        const int i = std::min(static_cast<int>(t), std::max(n - 2, 0));
        const double f = n == 1 ? 0.0 : t - i;
        out.row(r) = (1.0 - f) * values.row(i) + f * values.row(std::min(i + 1, n - 1));
    }
    return out;
}

// Every step-th row, as many as make whole steps: working frame i is the clip's frame i * step,
// so a working patch maps back onto real frames.
TextureMatrix working_rate(const TextureMatrix& values, int step) {
    const auto n = static_cast<int>(values.rows()) / step;
    TextureMatrix out(n, values.cols());
    for (int i = 0; i < n; ++i) out.row(i) = values.row(static_cast<Eigen::Index>(i) * step);
    return out;
}

// Per output frame t, the sum of squared values of rows t .. t + patch - 1.
Eigen::VectorXd patch_norms(const TextureMatrix& scaled, int patch) {
    const Eigen::VectorXd rows = scaled.rowwise().squaredNorm();
    const auto count = std::max<Eigen::Index>(rows.size() - patch + 1, 0);
    Eigen::VectorXd out(count);
    double sum = count > 0 ? rows.head(patch).sum() : 0.0;
    for (Eigen::Index i = 0; i < count; ++i) {
        out[i] = sum;
        if (i + patch < rows.size()) sum += rows[i + patch] - rows[i];
    }
    return out;
}

struct PatchRef {
    int clip = 0;
    int start = 0;
};

// One level's input patches, of every clip: their values, weighted copies and norms.
class PatchLibrary {
public:
    PatchLibrary(std::vector<TextureMatrix> values, const Eigen::RowVectorXd& weights, int patch)
        : m_values(std::move(values)), m_patch(patch) {
        for (const TextureMatrix& v : m_values) {
            m_first.push_back(m_count);
            m_scaled.push_back(v.array().rowwise() * weights.array());
            m_norms.push_back(patch_norms(m_scaled.back(), patch));
            m_count += static_cast<int>(m_norms.back().size());
        }
    }

    int patch() const { return m_patch; }
    int count() const { return m_count; }
    int clip_count() const { return static_cast<int>(m_values.size()); }
    int first(int clip) const { return m_first[static_cast<size_t>(clip)]; }
    int patches_of(int clip) const { return static_cast<int>(m_norms[static_cast<size_t>(clip)].size()); }
    const TextureMatrix& values(int clip) const { return m_values[static_cast<size_t>(clip)]; }
    const TextureMatrix& scaled(int clip) const { return m_scaled[static_cast<size_t>(clip)]; }
    const Eigen::VectorXd& norms(int clip) const { return m_norms[static_cast<size_t>(clip)]; }
    PatchRef ref(int index) const {
        int clip = clip_count() - 1;
        while (first(clip) > index) --clip;
        return {clip, index - first(clip)};
    }

private:
    std::vector<TextureMatrix> m_values, m_scaled;
    std::vector<Eigen::VectorXd> m_norms;
    std::vector<int> m_first;
    int m_patch = 0;
    int m_count = 0;
};

// The run's progress in blocks of matched patches.
class Progress {
public:
    Progress(RunControl& control, long long total) : m_control(control), m_total(total) {}
    [[nodiscard]] bool step() { return m_control.step(++m_done, m_total); }

private:
    RunControl& m_control;
    long long m_total = 0, m_done = 0;
};

// Squared distances, per value, of `count` output patches from `first` on to every input patch:
// |a|^2 + |b|^2 - 2ab, with the cross terms of all patch pairs summed along the diagonals of one
// frame-by-frame product per clip (patch times cheaper than a product of patch matrices).
class PatchDistances {
public:
    PatchDistances(const PatchLibrary& library, const TextureMatrix& scaled_output)
        : m_library(library), m_output(scaled_output), m_norms(patch_norms(scaled_output, library.patch())) {}

    int output_patches() const { return static_cast<int>(m_norms.size()); }

    // count x library.count(), valid until the next call.
    const Eigen::MatrixXd& block(int first, int count) {
        const int patch = m_library.patch();
        m_distances.resize(count, m_library.count());
        for (int k = 0; k < m_library.clip_count(); ++k) {
            const int patches = m_library.patches_of(k);
            if (patches == 0) continue;
            m_gram.noalias() = m_output.middleRows(first, count + patch - 1) * m_library.scaled(k).transpose();
            auto cross = m_distances.middleCols(m_library.first(k), patches);
            cross = m_gram.block(0, 0, count, patches);
            for (int m = 1; m < patch; ++m) cross += m_gram.block(m, m, count, patches);
            cross =
                ((-2.0 * cross).colwise() + m_norms.segment(first, count)).rowwise() + m_library.norms(k).transpose();
        }
        const double per_value = 1.0 / (static_cast<double>(patch) * static_cast<double>(m_output.cols()));
        m_distances = m_distances.cwiseMax(0.0) * per_value;
        return m_distances;
    }

private:
    const PatchLibrary& m_library;
    const TextureMatrix& m_output;
    Eigen::VectorXd m_norms;
    Eigen::MatrixXd m_gram, m_distances;
};

int block_count(int patches) { return (patches + kMatchBlock - 1) / kMatchBlock; }

// The E-step: each output patch's nearest input patch under D / (alpha + the input patch's
// smallest D to any output patch), which draws the output to every part of the input
// (GenMM's completeness). Two passes over the output: the smallest distances, then the match.
Result<std::vector<int>> match_patches(const TextureMatrix& output, const PatchLibrary& library,
                                       const Eigen::RowVectorXd& weights, double alpha, Progress& progress) {
    const TextureMatrix scaled = output.array().rowwise() * weights.array();
    PatchDistances distances(library, scaled);
    const int patches = distances.output_patches();
    Eigen::RowVectorXd best = Eigen::RowVectorXd::Constant(library.count(), std::numeric_limits<double>::infinity());
    for (int first = 0; first < patches; first += kMatchBlock) {
        best = best.cwiseMin(distances.block(first, std::min(kMatchBlock, patches - first)).colwise().minCoeff());
        if (!progress.step()) return cancelled_error();
    }
    const Eigen::RowVectorXd scale = (best.array() + alpha).inverse().matrix();
    std::vector<int> nearest(static_cast<size_t>(patches));
    for (int first = 0; first < patches; first += kMatchBlock) {
        const int count = std::min(kMatchBlock, patches - first);
        const Eigen::MatrixXd normalized = distances.block(first, count).array().rowwise() * scale.array();
        for (int j = 0; j < count; ++j) normalized.row(j).minCoeff(&nearest[static_cast<size_t>(first + j)]);
        if (!progress.step()) return cancelled_error();
    }
    return nearest;
}

// The M-step: every output frame the mean of the matched input patches over it.
TextureMatrix vote(int length, const std::vector<int>& nearest, const PatchLibrary& library) {
    const int patch = library.patch();
    TextureMatrix sum = TextureMatrix::Zero(length, library.values(0).cols());
    Eigen::VectorXd votes = Eigen::VectorXd::Zero(length);
    for (size_t j = 0; j < nearest.size(); ++j) {
        const PatchRef ref = library.ref(nearest[j]);
        sum.middleRows(static_cast<Eigen::Index>(j), patch) += library.values(ref.clip).middleRows(ref.start, patch);
        votes.segment(static_cast<Eigen::Index>(j), patch).array() += 1.0;
    }
    return sum.array().colwise() / votes.array().max(1.0);
}

// The coarsest output: whole input patches drawn uniformly, side by side.
TextureMatrix random_arrangement(int length, const PatchLibrary& library, Random& random) {
    const int patch = library.patch();
    TextureMatrix out(length, library.values(0).cols());
    for (int row = 0; row < length; row += patch) {
        const PatchRef ref = library.ref(static_cast<int>(random.index(static_cast<size_t>(library.count()))));
        const int count = std::min(patch, length - row);
        out.middleRows(row, count) = library.values(ref.clip).middleRows(ref.start, count);
    }
    return out;
}

// The pyramid's lengths of a sequence `length` long, coarsest first: `levels` levels, each
// kPyramidFactor times the next, the coarsest `coarse_ratio` of the whole, at least `least`.
std::vector<int> level_lengths(int length, double coarse_ratio, int levels, int least) {
    std::vector<int> out;
    for (int l = 0; l < levels; ++l) {
        const double ratio = l + 1 == levels ? 1.0 : coarse_ratio / std::pow(kPyramidFactor, l);
        out.push_back(std::max(least, static_cast<int>(std::lround(length * std::min(ratio, 1.0)))));
    }
    return out;
}

int level_count(double coarse_ratio) {
    if (coarse_ratio >= 1.0) return 1;
    return 1 + static_cast<int>(std::ceil(std::log(coarse_ratio) / std::log(kPyramidFactor) - 1e-9));
}

// The finest level's matches voted again at the clip's own rate: the patch of working frames
// i .. i + patch - 1 becomes the real frames from i * step on, placed at every output frame
// (the field upsampled by nearest neighbour), so sources change by single frames and the mean
// of overlapping patches fades between them over a patch's length, as it does at 30 fps.
struct FullRateVote {
    const std::vector<Texture>& inputs;
    const PatchLibrary& finest;
    const std::vector<int>& nearest;
    int step = 1;

    int length() const { return finest.patch() * step; }
    int last_start() const { return (static_cast<int>(nearest.size()) - 1) * step; }

    // The source of the full-rate patch placed at output frame u.
    PatchRef source(int u) const {
        const PatchRef ref = finest.ref(nearest[static_cast<size_t>(u / step)]);
        const int frames = inputs[static_cast<size_t>(ref.clip)].frame_count();
        return {ref.clip, std::min(ref.start * step + u % step, frames - length())};
    }

    TextureMatrix values(int frames) const {
        const int rows = last_start() + length();
        TextureMatrix sum = TextureMatrix::Zero(rows, inputs.front().column_count());
        Eigen::VectorXd votes = Eigen::VectorXd::Zero(rows);
        for (int u = 0; u <= last_start(); ++u) {
            const PatchRef s = source(u);
            sum.middleRows(u, length()) += inputs[static_cast<size_t>(s.clip)].values.middleRows(s.start, length());
            votes.segment(u, length()).array() += 1.0;
        }
        return (sum.array().colwise() / votes.array().max(1.0)).topRows(frames);
    }

    // Per output frame the source frame the most patches over it agree on.
    Provenance provenance(int frames, int columns) const {
        Provenance out;
        out.allocate(frames, columns);
        std::vector<std::pair<PatchRef, int>> tally;
        for (int t = 0; t < frames; ++t) {
            tally.clear();
            for (int u = std::max(0, t - length() + 1); u <= std::min(t, last_start()); ++u) {
                const PatchRef s = source(u);
                const PatchRef frame{s.clip, s.start + t - u};
                auto same = std::find_if(tally.begin(), tally.end(), [&](const auto& entry) {
                    return entry.first.clip == frame.clip && entry.first.start == frame.start;
                });
                if (same == tally.end())
                    tally.push_back({frame, 1});
                else
                    ++same->second;
            }
            const auto most = std::max_element(tally.begin(), tally.end(),
                                               [](const auto& a, const auto& b) { return a.second < b.second; });
            out.clip.row(t).setConstant(most->first.clip);
            out.frame.row(t).setConstant(most->first.start);
        }
        return out;
    }
};

// Output frames where the dominant source jumps (a new clip, or not the next frame).
std::vector<int> source_jumps(const Provenance& provenance) {
    std::vector<int> out;
    for (Eigen::Index t = 1; t < provenance.frame.rows(); ++t)
        if (provenance.clip(t, 0) != provenance.clip(t - 1, 0) ||
            provenance.frame(t, 0) != provenance.frame(t - 1, 0) + 1)
            out.push_back(static_cast<int>(t));
    return out;
}

std::string lengths_text(const std::vector<int>& lengths) {
    std::string text;
    for (int n : lengths) text += (text.empty() ? "" : ",") + std::to_string(n);
    return text;
}

double share_used(const std::vector<int>& nearest, int count) {
    std::vector<bool> used(static_cast<size_t>(count), false);
    for (int i : nearest) used[static_cast<size_t>(i)] = true;
    return static_cast<double>(std::count(used.begin(), used.end(), true)) / count;
}

}  // namespace

int multiscale_step(double fps) { return std::max(1, static_cast<int>(std::lround(fps / kMultiscaleFps))); }

Result<MethodOutput> synthesize_multiscale(const MethodInput& input, const MultiscaleParams& params,
                                           RunControl& control) {
    const std::vector<Texture>& inputs = input.textures;
    if (Status ok = check_textures(input.skeleton, inputs); !ok) return ok.error();
    if (Status ok = check_multiscale_params(params); !ok) return ok.error();
    const int step = multiscale_step(inputs.front().fps);
    const int patch = std::max(2, static_cast<int>(std::lround(params.patch_seconds * inputs.front().fps / step)));

    std::vector<TextureMatrix> working;
    int longest = 0;
    for (const Texture& t : inputs) {
        working.push_back(working_rate(t.values, step));
        longest = std::max(longest, static_cast<int>(working.back().rows()));
    }
    if (longest < patch)
        return engine_error("expected an input clip of at least " + std::to_string(patch * step) +
                            " frames (one patch of patch_seconds " + std::to_string(params.patch_seconds) + ")");

    const double coarse_ratio = static_cast<double>(params.coarse_patches) * patch / longest;
    const int levels = level_count(coarse_ratio);
    const int output_length = std::max(patch, (params.frames + step - 1) / step);
    const std::vector<int> output_lengths = level_lengths(output_length, coarse_ratio, levels, patch);
    std::vector<std::vector<int>> input_lengths;
    for (const TextureMatrix& w : working)
        input_lengths.push_back(level_lengths(static_cast<int>(w.rows()), coarse_ratio, levels, 1));

    const Eigen::RowVectorXd weights = texture_column_weights(inputs);
    long long total = 0;
    for (int n : output_lengths) total += 2LL * params.rounds * block_count(n - patch + 1);
    Progress progress(control, total);
    Random random(params.seed);

    TextureMatrix output;
    std::vector<int> nearest;
    std::vector<PatchLibrary> libraries;
    for (int level = 0; level < levels; ++level) {
        std::vector<TextureMatrix> level_inputs;
        for (size_t k = 0; k < working.size(); ++k)
            level_inputs.push_back(resample_rows(working[k], input_lengths[k][static_cast<size_t>(level)]));
        libraries.clear();
        libraries.emplace_back(std::move(level_inputs), weights, patch);
        const PatchLibrary& library = libraries.back();
        const int length = output_lengths[static_cast<size_t>(level)];
        output = level == 0 ? random_arrangement(length, library, random) : resample_rows(output, length);
        for (int round = 0; round < params.rounds; ++round) {
            Result<std::vector<int>> matched = match_patches(output, library, weights, params.alpha, progress);
            if (!matched) return matched.error();
            nearest = std::move(*matched);
            output = vote(length, nearest, library);
        }
    }

    MethodOutput out;
    const FullRateVote full{inputs, libraries.back(), nearest, step};
    out.values = full.values(params.frames);
    out.provenance = full.provenance(params.frames, inputs.front().column_count());
    out.seams = source_jumps(out.provenance);
    out.notes.push_back("pyramid: " + std::to_string(levels) + " levels, patch " + std::to_string(patch) +
                        " frames at " + std::to_string(std::lround(inputs.front().fps / step)) + " fps (every " +
                        std::to_string(step) + " frames of the clip)");
    out.notes.push_back("output lengths " + lengths_text(output_lengths) + "; first input " +
                        lengths_text(input_lengths.front()));
    out.notes.push_back("finest level uses " +
                        std::to_string(std::lround(100.0 * share_used(nearest, libraries.back().count()))) +
                        "% of the input patches");
    if (!control.step(1, 1)) return cancelled_error();
    return out;
}

}  // namespace motex
