#include "core/synth/candidates.h"

#include <algorithm>
#include <cmath>

namespace motex {

StackedInputs stack_inputs(const std::vector<Texture>& inputs) {
    StackedInputs s;
    const int columns = inputs.empty() ? 0 : inputs.front().column_count();
    int rows = 0;
    for (const Texture& t : inputs) {
        s.clip_offset.push_back(rows);
        rows += t.frame_count();
    }
    s.raw.resize(rows, columns);
    s.row_clip.resize(static_cast<std::size_t>(rows));
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        const Texture& t = inputs[c];
        s.raw.middleRows(s.clip_offset[c], t.frame_count()) = t.values;
        std::fill_n(s.row_clip.begin() + s.clip_offset[c], t.frame_count(), static_cast<int>(c));
    }
    s.mean = s.raw.colwise().mean();
    s.scale.resize(columns);
    s.z.resize(rows, columns);
    for (int y = 0; y < columns; ++y) {
        const double var = rows > 1 ? (s.raw.col(y).array() - s.mean(y)).square().sum() / (rows - 1) : 0.0;
        s.scale(y) = var > 1e-24 ? 1.0 / std::sqrt(var) : 1.0;
        s.z.col(y) = (s.raw.col(y).array() - s.mean(y)) * s.scale(y);
    }
    return s;
}

Candidates list_candidates(const StackedInputs& stacked, int neighborhood) {
    Candidates c;
    c.of_row.assign(static_cast<std::size_t>(stacked.row_count()), -1);
    for (std::size_t clip = 0; clip < stacked.clip_offset.size(); ++clip) {
        const int first = stacked.clip_offset[clip];
        const int end = clip + 1 < stacked.clip_offset.size() ? stacked.clip_offset[clip + 1] : stacked.row_count();
        const int frames = end - first;
        if (frames <= neighborhood) continue;
        c.segments.push_back({c.count(), first + neighborhood, frames - neighborhood, static_cast<int>(clip)});
        for (int f = neighborhood; f < frames; ++f) {
            c.of_row[static_cast<std::size_t>(first + f)] = c.count();
            c.row.push_back(first + f);
        }
    }
    return c;
}

int draw_seed_start(Random& random, const StackedInputs& stacked, int block) {
    std::vector<int> starts;
    for (std::size_t clip = 0; clip < stacked.clip_offset.size(); ++clip) {
        const int first = stacked.clip_offset[clip];
        const int end = clip + 1 < stacked.clip_offset.size() ? stacked.clip_offset[clip + 1] : stacked.row_count();
        for (int r = first; r + block <= end; ++r) starts.push_back(r);
    }
    return starts[random.index(starts.size())];
}

int run_limit(int max_run, double fps) {
    return max_run > 0 ? max_run : std::max(1, static_cast<int>(std::lround(0.5 * fps)));
}

std::pair<int, int> ReplayGuard::banned(const Candidates& candidates, const StackedInputs& stacked, int source, int run,
                                        int max_run, int neighborhood) {
    if (m_frames_left > 0) {
        ++m_center;
        --m_frames_left;
    } else if (source >= 0) {
        const int continuation = source + 1;
        const bool clip_ends =
            continuation >= stacked.row_count() || stacked.row_clip[continuation] != stacked.row_clip[source];
        if (run < max_run && !clip_ends) return {0, 0};
        m_center = continuation;
        m_clip = stacked.row_clip[source];
        m_frames_left = neighborhood - 1;
    } else {
        return {0, 0};
    }
    for (const CandidateSegment& s : candidates.segments) {
        if (s.clip != m_clip) continue;
        const int lo = std::max(s.first_row, m_center - neighborhood + 1);
        const int hi = std::min(s.first_row + s.length, m_center + neighborhood);
        if (lo >= hi || hi - lo >= candidates.count()) return {0, 0};  // nothing else to take
        return {s.first_candidate + (lo - s.first_row), s.first_candidate + (hi - s.first_row)};
    }
    return {0, 0};
}

}  // namespace motex
