#include "core/synth/sample_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/synth/settings.h"

namespace motex {

Status check_search_params(const SampleSearchParams& p, int top_k, int physical_radius) {
    if (p.frames < 1 || p.frames > kMaxSynthesisFrames)
        return engine_error("expected an output length in [1, " + std::to_string(kMaxSynthesisFrames) + "] frames");
    if (p.neighborhood < 1 || p.neighborhood > kMaxNeighborhood)
        return engine_error("expected a neighborhood in [1, " + std::to_string(kMaxNeighborhood) + "] frames");
    if (!(p.epsilon >= 0.0) || !std::isfinite(p.epsilon)) return engine_error("expected epsilon >= 0");
    if (top_k < 0) return engine_error("expected top_k >= 0");
    if (physical_radius < 0) return engine_error("expected physical_radius >= 0");
    if (p.max_run < 0) return engine_error("expected max_run >= 0");
    if (!(p.transition >= 0.0 && p.transition <= kMaxTransitionSeconds))
        return engine_error("expected a transition in [0, " + std::to_string(kMaxTransitionSeconds) + "] s");
    return Ok{};
}

Status check_search_inputs(const std::vector<Texture>& inputs, int neighborhood) {
    if (inputs.empty()) return engine_error("expected at least one input texture");
    bool long_enough = false;
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        if (!inputs[c].values.allFinite())
            return engine_error("expected finite values in input " + std::to_string(c + 1));
        if (inputs[c].frame_count() > neighborhood) long_enough = true;
    }
    if (!long_enough)
        return engine_error("expected an input longer than the neighborhood (" + std::to_string(neighborhood) +
                            " frames)");
    return Ok{};
}

SampleSearch::SampleSearch(const std::vector<Texture>& inputs, std::vector<std::vector<int>> unit_columns,
                           const SampleSearchParams& params)
    : m_params(params),
      m_unit_columns(std::move(unit_columns)),
      m_units(static_cast<int>(m_unit_columns.size())),
      m_max_run(motex::run_limit(params.max_run, inputs.front().fps)),
      m_transition(static_cast<int>(std::lround(params.transition * inputs.front().fps))),
      m_random(params.seed),
      m_in(stack_inputs(inputs)),
      m_candidates(list_candidates(m_in, params.neighborhood)) {}

Result<MethodOutput> SampleSearch::run(SampleDistance& distance, RunControl& control) {
    const auto units = static_cast<std::size_t>(m_units);
    const int columns = static_cast<int>(m_in.raw.cols());
    m_out.values.resize(m_params.frames, columns);
    if (m_transition > 0) m_samples.resize(m_params.frames, columns);
    // Every sample's provenance is written before the run ends, so none is set up front: a run
    // of the longest output cancelled early then frees pages it never touched (filling them
    // with -1 first made a cancel at the start take 60 ms to return).
    m_out.provenance.clip.resize(m_params.frames, columns);
    m_out.provenance.frame.resize(m_params.frames, columns);
    m_source.assign(units, -1);
    m_run.assign(units, 0);
    m_chosen.assign(units, -1);
    m_switched.assign(units, false);
    m_offset.assign(static_cast<std::size_t>(columns), OffsetDecay{});
    m_offset_start.assign(static_cast<std::size_t>(columns), 0);
    m_guard.assign(units, ReplayGuard{});
    m_banned.assign(units, {0, 0});
    m_picks.of.resize(units);
    m_picks.every_allowed.assign(units, false);
    place_seed_block(distance);
    for (int t = m_params.neighborhood; t < m_params.frames; ++t) {
        if (!control.step(t, m_params.frames)) return cancelled_error();
        ban_replays();
        std::fill(m_picks.every_allowed.begin(), m_picks.every_allowed.end(), false);
        distance.find_picks(SearchFrame{t, m_banned, m_source, m_verbatim}, m_picks);
        for (int u = 0; u < m_units; ++u) choose(u);
        commit_frame(distance, t);
    }
    return std::move(m_out);
}

void SampleSearch::place_seed_block(SampleDistance& distance) {
    const int start = draw_seed_start(m_random, m_in, m_params.neighborhood);
    const int block = std::min(m_params.neighborhood, m_params.frames);
    for (int t = 0; t < block; ++t) {
        distance.copy_seed_frame(samples(), t, start + t);
        if (m_transition > 0) m_out.values.row(t) = m_samples.row(t);
        for (int u = 0; u < m_units; ++u) set_provenance(t, u, start + t);
        distance.frame_written(t);
    }
    std::fill(m_run.begin(), m_run.end(), block);
    m_verbatim = m_run;
    std::fill(m_source.begin(), m_source.end(), start + block - 1);
    m_out.notes.push_back("seed block: clip " + std::to_string(m_in.row_clip[start]) + " frame " +
                          std::to_string(m_in.frame_of(start)));
}

void SampleSearch::ban_replays() {
    for (int u = 0; u < m_units; ++u)
        m_banned[u] = m_guard[u].banned(m_candidates, m_in, m_source[u], m_run[u], m_max_run, m_params.neighborhood);
}

void SampleSearch::choose(int u) {
    const auto [ban_begin, ban_end] = m_banned[u];
    const int next = continuation_of(u);
    if (m_picks.every_allowed[u]) {
        if (next >= 0 && (next < ban_begin || next >= ban_end)) return take(u, next);
        // One draw among the allowed candidates, without listing them.
        const int skipped = ban_end - ban_begin;
        const int i = static_cast<int>(m_random.index(static_cast<std::size_t>(m_candidates.count() - skipped)));
        return take(u, i < ban_begin ? i : i + skipped);
    }
    const std::vector<int>& picks = m_picks.of[u];
    if (next >= 0 && std::binary_search(picks.begin(), picks.end(), next)) return take(u, next);
    take(u, picks[m_random.index(picks.size())]);
}

int SampleSearch::continuation_of(int u) const {
    const int source = m_source[u];
    if (source < 0 || source + 1 >= m_in.row_count() || m_in.row_clip[source + 1] != m_in.row_clip[source]) return -1;
    return m_candidates.of_row[static_cast<std::size_t>(source + 1)];
}

void SampleSearch::take(int u, int candidate) {
    const int row = m_candidates.row[candidate];
    const int source = m_source[u];
    const bool continues = source >= 0 && row == source + 1 && m_in.row_clip[row] == m_in.row_clip[source];
    m_run[u] = continues ? m_run[u] + 1 : 1;
    m_switched[u] = !continues;
    if (!continues && source >= 0) m_jumped = true;
    m_chosen[u] = row;
}

void SampleSearch::commit_frame(SampleDistance& distance, int t) {
    for (int u = 0; u < m_units; ++u) {
        m_source[u] = m_chosen[u];
        set_provenance(t, u, m_chosen[u]);
        distance.write_sample(samples(), t, u, m_chosen[u]);
        carry_offset(distance, t, u);
    }
    distance.frame_written(t);
    if (m_jumped) m_out.seams.push_back(t);
    m_jumped = false;
}

void SampleSearch::carry_offset(SampleDistance& distance, int t, int u) {
    bool moved = false;
    if (m_transition > 0)
        for (int c : m_unit_columns[u]) {
            if (m_switched[u]) start_offset(t, c, m_chosen[u]);
            const double offset = m_offset[c].value(t - m_offset_start[c]);
            m_out.values(t, c) = m_samples(t, c) + offset;
            if (offset != 0.0) moved = true;
        }
    if (moved) distance.sample_moved(m_out.values, t, u);
    m_verbatim[u] = moved ? 0 : m_switched[u] ? 1 : m_verbatim[u] + 1;
}

// The gap to continue is the output's past minus the new source's own past, placed where the
// method wrote the new sample (joint writes rotations in the Euler branch nearest its previous
// sample, so only differences of the input are taken from it).
void SampleSearch::start_offset(int t, int column, int row) {
    const TextureMatrix& out = m_out.values;
    const double written = m_samples(t, column);
    const int known = std::min({3, m_in.frame_of(row), t});
    std::array<double, 3> gap{};
    for (int i = 0; i < known; ++i)
        gap[i] = out(t - 1 - i, column) - (written - (m_in.raw(row, column) - m_in.raw(row - 1 - i, column)));
    m_offset[column] = OffsetDecay(continue_gap(gap, known), m_transition);
    m_offset_start[column] = t;
}

void SampleSearch::set_provenance(int t, int u, int row) {
    const int clip = m_in.row_clip[row], frame = m_in.frame_of(row);
    for (int c : m_unit_columns[u]) {
        m_out.provenance.clip(t, c) = clip;
        m_out.provenance.frame(t, c) = frame;
    }
}

}  // namespace motex
