#include "core/synth/pixel.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <utility>

#include "core/analysis/correlation.h"
#include "core/synth/candidates.h"
#include "core/synth/pixel_search.h"

namespace motex {

namespace {

using pixel_detail::NeighbourList;

std::string check_params(const std::vector<Texture>& inputs, const PixelParams& p) {
    if (inputs.empty()) return "expected at least one input texture";
    if (std::string problem =
            check_search_params(p.frames, p.neighborhood, p.epsilon, p.top_k, p.physical_radius, p.max_run);
        !problem.empty())
        return problem;
    if (p.threads < 0) return "expected threads >= 0";
    const int columns = inputs.front().column_count();
    if (columns == 0) return "expected a texture with columns";
    bool long_enough = false;
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        const Texture& t = inputs[c];
        if (t.column_count() != columns)
            return "expected every input to have " + std::to_string(columns) + " columns, input " +
                   std::to_string(c + 1) + " has " + std::to_string(t.column_count());
        if (!t.values.allFinite()) return "expected finite values in input " + std::to_string(c + 1);
        if (t.frame_count() > p.neighborhood) long_enough = true;
    }
    if (!long_enough)
        return "expected an input longer than the neighborhood (" + std::to_string(p.neighborhood) + " frames)";
    return {};
}

// Column weights w_xy of the neighbourhood, as a dense matrix and per-row lists.
struct Neighbours {
    Eigen::MatrixXd weights;         // columns x columns
    std::vector<NeighbourList> of;   // of[x]: (y, w_xy > 0), y increasing
};

Neighbours make_neighbours(const Eigen::MatrixXd& weights) {
    Neighbours nb;
    nb.weights = weights;
    nb.of.resize(static_cast<std::size_t>(weights.rows()));
    for (Eigen::Index x = 0; x < weights.rows(); ++x)
        for (Eigen::Index y = 0; y < weights.cols(); ++y)
            if (weights(x, y) > 0.0) nb.of[x].emplace_back(static_cast<int>(y), weights(x, y));
    return nb;
}

Eigen::MatrixXd physical_weights(int columns, int radius) {
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(columns, columns);
    for (int x = 0; x < columns; ++x)
        for (int y = std::max(0, x - radius); y <= std::min(columns - 1, x + radius); ++y) w(x, y) = 1.0;
    return w;
}

// The synthesis state shared by the fast path and the brute-force reference. Both make their
// choices through choose(), from distances computed by the definition's double sums: the
// reference for every candidate, the fast path only for those its bound cannot rule out. So
// the two give the same output bit for bit.
class PixelSynthesizer {
public:
    PixelSynthesizer(const std::vector<Texture>& inputs, const PixelParams& params)
        : m_inputs(inputs),
          m_p(params),
          m_n(params.neighborhood),
          m_columns(inputs.front().column_count()),
          m_rng(params.seed) {}

    MethodOutput run() {
        m_in = stack_inputs(m_inputs);
        make_weights();
        m_cand = list_candidates(m_in, m_n);
        m_g = gaussian_lag_weights(m_n);
        m_max_run = run_limit(m_p.max_run, m_inputs.front().fps);
        m_out.values.resize(m_p.frames, m_columns);
        m_out.provenance.resize(m_p.frames, m_columns);
        m_zout.resize(m_p.frames, m_columns);
        m_source.assign(static_cast<std::size_t>(m_columns), -1);
        m_run.assign(static_cast<std::size_t>(m_columns), 0);
        m_pending.assign(static_cast<std::size_t>(m_columns), -1);
        m_guard.assign(static_cast<std::size_t>(m_columns), ReplayGuard{});
        m_excluded.assign(static_cast<std::size_t>(m_columns), {0, 0});
        place_seed_block();
        if (!m_p.reference) prepare_fast_path();
        for (int t = m_n; t < m_p.frames; ++t) {
            m_t = t;
            ban_replays();
            if (m_p.reference)
                reference_frame();
            else
                fast_frame();
            commit_frame();
        }
        describe();
        return std::move(m_out);
    }

private:
    // --- set-up -------------------------------------------------------------------------------
    void make_weights() {
        if (m_p.weighting == Weighting::Physical) {
            m_nb = make_neighbours(physical_weights(m_columns, m_p.physical_radius));
            return;
        }
        m_nb = make_neighbours(keep_top_k(pearson_correlation(m_in.z).cwiseAbs(), m_p.top_k));
    }

    void place_seed_block() {
        const int start = draw_seed_start(m_rng, m_in, m_n);
        const int block = std::min(m_n, m_p.frames);
        for (int t = 0; t < block; ++t)
            for (int x = 0; x < m_columns; ++x) copy_sample(t, x, start + t);
        std::fill(m_run.begin(), m_run.end(), block);
        std::fill(m_source.begin(), m_source.end(), start + block - 1);
        m_seed_start = start;
    }

    void copy_sample(int t, int x, int row) {
        m_out.values(t, x) = m_in.raw(row, x);
        m_zout(t, x) = m_in.z(row, x);
        m_out.provenance.clip(t, x) = m_in.row_clip[row];
        m_out.provenance.frame(t, x) = m_in.frame_of(row);
    }

    // --- the choice, shared by both paths -----------------------------------------------------
    // Each channel's banned candidates for this frame (ReplayGuard), once per frame.
    void ban_replays() {
        for (int x = 0; x < m_columns; ++x)
            m_excluded[x] = m_guard[x].banned(m_cand, m_in, m_source[x], m_run[x], m_max_run, m_n);
    }

    // D_x for candidate k as written: summed over all of x's neighbours in increasing y.
    double reference_distance(int x, int k) const {
        double sum = 0.0;
        const int row = m_cand.row[k];
        for (const auto& [y, w] : m_nb.of[x])
            sum = std::fma(w, pixel_detail::channel_window_distance(m_zout, m_t, m_in.z, row, y, m_g), sum);
        return sum;
    }

    double threshold_of(double best) const { return (1.0 + m_p.epsilon) * best; }

    // Draws one of `picks` (candidates within the threshold, increasing) for channel x.
    // Coherence (Ashikhmin 2001): when the continuation of what x copied last is among the
    // picks, x takes it; otherwise a seeded draw among the picks. Without it a channel whose
    // window is no exact copy draws among near-equal neighbouring frames every frame and
    // jitters back and forth (every frame a seam).
    void choose(int x, const std::vector<int>& picks) {
        const int next = continuation_candidate(x);
        if (next >= 0 && std::binary_search(picks.begin(), picks.end(), next)) {
            take(x, next);
            return;
        }
        take(x, picks[draw_index(m_rng, picks.size())]);
    }

    // choose() among every candidate outside x's excluded range, without listing them.
    void choose_any_allowed(int x) {
        const auto [ex_begin, ex_end] = m_excluded[x];
        const int next = continuation_candidate(x);
        if (next >= 0 && (next < ex_begin || next >= ex_end)) {
            take(x, next);
            return;
        }
        const int skipped = ex_end - ex_begin;
        const int i = static_cast<int>(draw_index(m_rng, static_cast<std::size_t>(m_cand.count() - skipped)));
        take(x, i < ex_begin ? i : i + skipped);
    }

    // The candidate that continues x's source in its clip, or -1.
    int continuation_candidate(int x) const {
        const int source = m_source[x];
        if (source < 0 || source + 1 >= m_in.row_count() || m_in.row_clip[source + 1] != m_in.row_clip[source]) return -1;
        return m_cand.of_row[static_cast<std::size_t>(source + 1)];
    }

    void take(int x, int k) {
        const int row = m_cand.row[k];
        const bool continues =
            m_source[x] >= 0 && row == m_source[x] + 1 && m_in.row_clip[row] == m_in.row_clip[m_source[x]];
        m_run[x] = continues ? m_run[x] + 1 : 1;
        if (!continues && m_source[x] >= 0) m_jumped = true;
        m_pending[x] = row;
    }

    void commit_frame() {
        for (int x = 0; x < m_columns; ++x) {
            m_source[x] = m_pending[x];
            copy_sample(m_t, x, m_pending[x]);
        }
        if (m_jumped) m_out.seams.push_back(m_t);
        m_jumped = false;
    }

    // --- reference: every candidate, the definition as written ------------------------------
    void reference_frame() {
        const int candidates = m_cand.count();
        for (int x = 0; x < m_columns; ++x) {
            const auto [ex_begin, ex_end] = m_excluded[x];
            m_scored.clear();
            for (int k = 0; k < candidates; ++k) {
                if (k >= ex_begin && k < ex_end) continue;
                m_scored.emplace_back(k, reference_distance(x, k));
            }
            double best = m_scored.front().second;
            for (const auto& sc : m_scored) best = std::min(best, sc.second);
            const double threshold = threshold_of(best);
            m_picks.clear();
            for (const auto& sc : m_scored)
                if (sc.second <= threshold) m_picks.push_back(sc.first);
            choose(x, m_picks);
        }
    }

    // --- fast path (core/synth/pixel_search.h) ------------------------------------------------
    void prepare_fast_path() {
        pixel_detail::SearchSetup setup;
        setup.inputs = &m_in;
        setup.candidates = &m_cand;
        setup.neighbours = &m_nb.of;
        setup.lag_weights = m_g;
        setup.epsilon = m_p.epsilon;
        setup.threads = m_p.threads;
        m_search = std::make_unique<pixel_detail::FastPixelSearch>(std::move(setup));
    }

    void fast_frame() {
        m_search->find_picks(m_zout, m_t, m_excluded, m_source, m_run, m_frame_picks);
        for (int x = 0; x < m_columns; ++x) {
            if (m_search->ties_everywhere(x))
                choose_any_allowed(x);
            else
                choose(x, m_frame_picks[x]);
        }
    }

    void describe() {
        const int clip = m_in.row_clip[m_seed_start];
        m_out.notes.push_back(
            "pixel: n=" + std::to_string(m_n) + ", " +
            (m_p.weighting == Weighting::Physical
                 ? "physical radius " + std::to_string(m_p.physical_radius)
                 : "correlation" + (m_p.top_k > 0 ? " top " + std::to_string(m_p.top_k) : std::string())) +
            ", epsilon " + std::to_string(m_p.epsilon) + ", max run " + std::to_string(m_max_run) + " frames" +
            (m_p.reference ? ", brute-force reference" : ""));
        m_out.notes.push_back("seed block: clip " + std::to_string(clip) + " frame " +
                              std::to_string(m_in.frame_of(m_seed_start)));
        if (m_search && m_search->stats().samples > 0) {
            const pixel_detail::SearchStats& s = m_search->stats();
            const auto share = [](long long part, long long whole) { return std::to_string(double(part) / double(whole)); };
            m_out.notes.push_back("fast search: samples settled by a verbatim continuation " + share(s.settled, s.samples) +
                                  ", exact distances per sample " + share(s.rescored, s.samples) +
                                  ", samples rescored " + share(s.undecided, s.samples) +
                                  ", candidate rows in the last stage " + share(s.rows_kept, s.rows_total));
        }
    }

    const std::vector<Texture>& m_inputs;
    PixelParams m_p;
    int m_n;
    int m_columns;
    std::mt19937_64 m_rng;
    int m_max_run = 1;
    int m_t = 0;
    int m_seed_start = 0;
    bool m_jumped = false;
    StackedInputs m_in;
    Candidates m_cand;
    Eigen::MatrixXd m_zout;  // output frames x columns, scaled like m_in.z
    Eigen::VectorXd m_g;
    Neighbours m_nb;
    MethodOutput m_out;
    std::vector<int> m_source, m_run, m_pending, m_picks;
    std::vector<std::pair<int, double>> m_scored;

    // fast path
    std::unique_ptr<pixel_detail::FastPixelSearch> m_search;
    std::vector<ReplayGuard> m_guard;             // per column
    std::vector<std::pair<int, int>> m_excluded;  // per column, this frame
    std::vector<std::vector<int>> m_frame_picks;  // per column, this frame
};

}  // namespace

PixelParams pixel_params(const SynthesisSettings& s) {
    PixelParams p;
    p.frames = s.frames;
    p.neighborhood = s.neighborhood;
    p.weighting = s.weighting;
    p.top_k = s.top_k;
    p.physical_radius = s.physical_radius;
    p.epsilon = s.epsilon;
    p.reference = s.brute_force;
    p.seed = s.seed;
    return p;
}

Eigen::VectorXd gaussian_lag_weights(int n) {
    Eigen::VectorXd g(std::max(n, 0));
    const double sigma = std::max(0.5, n / 4.0);
    for (int i = 0; i < n; ++i) g[i] = std::exp(-0.5 * (i * i) / (sigma * sigma));
    return g;
}

Eigen::MatrixXd keep_top_k(const Eigen::MatrixXd& weights, int k) {
    const Eigen::Index cols = weights.cols();
    if (k <= 0 || k >= cols) return weights;
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(weights.rows(), cols);
    std::vector<int> order(static_cast<std::size_t>(cols));
    for (Eigen::Index x = 0; x < weights.rows(); ++x) {
        std::iota(order.begin(), order.end(), 0);
        // The diagonal first, then by weight, ties to the lower index.
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            if ((a == x) != (b == x)) return a == x;
            return weights(x, a) > weights(x, b);
        });
        for (int i = 0; i < k; ++i) out(x, order[i]) = weights(x, order[i]);
    }
    return out;
}

Result<MethodOutput> synthesize_pixel(const std::vector<Texture>& inputs, const PixelParams& params) {
    if (std::string problem = check_params(inputs, params); !problem.empty())
        return make_error("", "pixel: " + problem);
    PixelSynthesizer synth(inputs, params);
    return synth.run();
}

}  // namespace motex
