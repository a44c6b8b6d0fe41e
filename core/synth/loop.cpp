#include "core/synth/loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/analysis/strides.h"
#include "core/synth/join.h"
#include "core/synth/method_output.h"

namespace motex {

namespace {

struct LoopSpan {
    int start = 0, end = 0;
    double distance = std::numeric_limits<double>::infinity();
};

// Keeps the (s, e) whose n frames from e best match the n frames from s.
class SpanSearch {
public:
    SpanSearch(const TextureMatrix& weighted, int overlap) : m_x(weighted), m_n(overlap) {}

    void consider(int s, int e) {
        const int frames = static_cast<int>(m_x.rows());
        if (s < 0 || e + m_n > frames || e - s <= m_n) return;
        const double d = (m_x.middleRows(s, m_n) - m_x.middleRows(e, m_n)).squaredNorm();
        if (d < m_best.distance) m_best = {s, e, d};
    }
    const LoopSpan& best() const { return m_best; }

private:
    const TextureMatrix& m_x;
    int m_n;
    LoopSpan m_best;
};

Status check_loop_boundaries(const std::vector<int>& marks, int frames, int strides) {
    for (size_t i = 0; i < marks.size(); ++i) {
        if (marks[i] < 0 || marks[i] >= frames)
            return engine_error("expected loop boundaries in [0, " + std::to_string(frames) + "), got " +
                                std::to_string(marks[i]));
        if (i > 0 && marks[i] <= marks[i - 1]) return engine_error("expected ascending loop boundaries");
    }
    if (static_cast<int>(marks.size()) < strides + 1)
        return engine_error("expected at least " + std::to_string(strides + 1) + " boundaries for a loop of " +
                            std::to_string(strides) + " strides, got " + std::to_string(marks.size()));
    return Ok{};
}

// Right-foot touchdowns of `clip` from its contacts; empty when they cannot be found.
std::vector<int> detected_boundaries(const Motion& clip) {
    Result<std::vector<std::vector<Stride>>> strides = clip_strides({clip}, {});
    std::vector<int> out;
    if (!strides || strides->empty() || strides->front().empty()) return out;
    for (const Stride& s : strides->front()) out.push_back(s.first);
    out.push_back(strides->front().back().last + 1);
    return out;
}

}  // namespace

Result<LoopTexture> make_loop_texture(const Skeleton& skeleton, const Texture& clip, int strides, double stride_frames,
                                      const LoopParams& params) {
    if (Status ok = check_textures(skeleton, {clip}); !ok) return ok.error();
    const int frames = clip.frame_count();
    if (strides < 1 || strides > frames)
        return engine_error("expected strides in [1, " + std::to_string(frames) + "], got " + std::to_string(strides));
    if (params.overlap < 1 || params.overlap > frames)
        return engine_error("expected overlap in [1, " + std::to_string(frames) + "], got " +
                            std::to_string(params.overlap));
    const int n = params.overlap;

    const Eigen::RowVectorXd weights = texture_column_weights({clip});
    const TextureMatrix weighted = clip.values.array().rowwise() * weights.array();
    SpanSearch search(weighted, n);
    if (!params.boundaries.empty()) {
        if (Status ok = check_loop_boundaries(params.boundaries, frames, strides); !ok) return ok.error();
        const std::vector<int>& b = params.boundaries;
        const double mean_stride = static_cast<double>(b.back() - b.front()) / static_cast<double>(b.size() - 1);
        const int slack = params.boundary_slack >= 0 ? params.boundary_slack
                                                     : std::max(1, static_cast<int>(std::lround(mean_stride / 10.0)));
        for (size_t i = 0; i + static_cast<size_t>(strides) < b.size(); ++i)
            for (int s = b[i] - slack; s <= b[i] + slack; ++s)
                for (int e = b[i + strides] - slack; e <= b[i + strides] + slack; ++e) search.consider(s, e);
    } else {
        if (!(stride_frames >= 1.0) || !std::isfinite(stride_frames))
            return engine_error("expected a stride length of at least one frame, got " + std::to_string(stride_frames));
        const double length = strides * stride_frames;
        const double tolerance = std::clamp(params.period_tolerance, 0.0, 0.5);
        const int shortest = static_cast<int>(std::floor(length * (1.0 - tolerance)));
        const int longest = static_cast<int>(std::ceil(length * (1.0 + tolerance)));
        if (longest + n > frames)
            return engine_error("expected a clip of at least " + std::to_string(longest + n) +
                                " frames for a loop of " + std::to_string(strides) + " strides, got " +
                                std::to_string(frames));
        for (int span = shortest; span <= longest; ++span)
            for (int s = 0; s + span + n <= frames; ++s) search.consider(s, s + span);
    }
    const LoopSpan span = search.best();
    if (!std::isfinite(span.distance))
        return engine_error("expected a clip long enough for a loop of " + std::to_string(strides) + " strides plus " +
                            std::to_string(n) + " frames of overlap (" + std::to_string(frames) + " frames)");

    // Rows 0..n-1: frames e.. (continuing the last row across the wrap) cut over to frames s..
    const int length = span.end - span.start;
    MethodOutput out;
    out.values.resize(length, clip.column_count());
    out.provenance.resize(length, clip.column_count());
    out.values.topRows(n) = clip.values.middleRows(span.end, n);
    out.values.bottomRows(length - n) = clip.values.middleRows(span.start + n, length - n);
    out.provenance.clip.setZero();
    for (int r = 0; r < length; ++r) out.provenance.frame.row(r).setConstant(r < n ? span.end + r : span.start + r);
    SeamJoiner joiner(skeleton, clip.columns, weights, params.seam);

    LoopTexture loop;
    loop.cuts = joiner.join(out, 0, clip.values.middleRows(span.start, n), 0, span.start);
    loop.texture = clip;
    loop.texture.values = std::move(out.values);
    loop.provenance = std::move(out.provenance);
    loop.start = span.start;
    loop.end = span.end;
    loop.overlap_distance = span.distance;
    return loop;
}

Result<Motion> make_loop(const Motion& clip, int strides, const LoopParams& params) {
    if (strides < 1 || strides > clip.frame_count())
        return engine_error("expected strides in [1, " + std::to_string(clip.frame_count()) + "], got " +
                            std::to_string(strides));
    const Texture texture = make_texture(clip);
    LoopParams resolved = params;
    double stride_frames = 0.0;
    if (resolved.boundaries.empty()) {
        std::vector<int> found = detected_boundaries(clip);
        if (static_cast<int>(found.size()) >= strides + 1) {
            resolved.boundaries = std::move(found);
        } else {
            const CyclePeriod period = detect_cycle_period(clip);
            if (!period.found) return engine_error("expected a walk with a detectable stride period to loop");
            stride_frames = period.frames;
        }
    }
    Result<LoopTexture> loop = make_loop_texture(clip.skeleton, texture, strides, stride_frames, resolved);
    if (!loop) return loop.error();
    return make_motion(loop->texture, clip);
}

}  // namespace motex
