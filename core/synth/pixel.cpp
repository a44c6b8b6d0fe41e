#include "core/synth/pixel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

#include "core/analysis/correlation.h"
#include "core/synth/candidates.h"

namespace motex {

namespace {

// Bound on the double rounding error of one distance relative to the magnitude of the terms
// it sums (about 1e-14 for n + columns + 10 operations); 1e-9 leaves a wide safety factor.
constexpr double kDoubleErrorScale = 1e-9;
// Unit roundoff of float: the fast path's sums run in float (half the memory traffic, twice
// the SIMD lanes of double) and are checked against a bound built from it.
constexpr double kFloatUnit = 0x1.0p-24;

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
    Eigen::MatrixXd weights;                              // columns x columns
    std::vector<std::vector<std::pair<int, double>>> of;  // of[x]: (y, w_xy > 0), y increasing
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

// Runs job(part) for part = 0..parts-1 on each call of run(), part 0 on the caller and the
// others on threads kept alive between calls (a frame's work is ~0.1 ms: starting threads
// per frame would cost more). The parts write disjoint data; run() returns when all are done.
class PartWorkers {
public:
    PartWorkers() = default;
    PartWorkers(const PartWorkers&) = delete;
    PartWorkers& operator=(const PartWorkers&) = delete;
    ~PartWorkers() { stop(); }

    // False (and no threads left) when the system refuses a thread: the caller runs alone.
    template <class Job>
    bool start(int parts, Job job) {
        m_job = std::move(job);
        try {
            for (int part = 1; part < parts; ++part) m_threads.emplace_back([this, part] { serve(part); });
        } catch (const std::system_error&) {
            stop();
            return false;
        }
        return true;
    }

    void run() {
        m_remaining.store(static_cast<int>(m_threads.size()));
        m_generation.fetch_add(1);
        m_generation.notify_all();
        m_job(0);
        for (int left = m_remaining.load(); left != 0; left = m_remaining.load()) m_remaining.wait(left);
    }

private:
    void serve(int part) {
        unsigned seen = 0;
        for (;;) {
            m_generation.wait(seen);  // futex wait after a short spin (libstdc++)
            seen = m_generation.load();
            if (m_stop.load()) return;
            m_job(part);
            if (m_remaining.fetch_sub(1) == 1) m_remaining.notify_one();
        }
    }

    void stop() {
        m_stop.store(true);
        m_generation.fetch_add(1);
        m_generation.notify_all();
        for (std::thread& t : m_threads) t.join();
        m_threads.clear();
    }

    std::function<void(int)> m_job;
    std::vector<std::thread> m_threads;
    std::atomic<unsigned> m_generation{0};
    std::atomic<int> m_remaining{0};
    std::atomic<bool> m_stop{false};
};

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
        place_seed_block();
        if (!m_p.reference) prepare_fast_path();
        for (int t = m_n; t < m_p.frames; ++t) {
            m_t = t;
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
    std::pair<int, int> excluded(int x) const {
        return excluded_range(m_cand, m_in, m_source[x], m_run[x], m_max_run, m_n);
    }

    // The Gaussian-weighted window distance of channel y alone (plain scan of the definition).
    double channel_distance(int y, int k) const {
        const int row = m_cand.row[k];
        double sum = 0.0;
        for (int i = 1; i <= m_n; ++i) {
            const double d = m_zout(m_t - i, y) - m_in.z(row - i, y);
            sum += m_g[i - 1] * (d * d);
        }
        return sum;
    }

    // D_x for candidate k as written: summed over all of x's neighbours in increasing y.
    double reference_distance(int x, int k) const {
        double sum = 0.0;
        for (const auto& [y, w] : m_nb.of[x]) sum += w * channel_distance(y, k);
        return sum;
    }

    double threshold_of(double best) const { return (1.0 + m_p.epsilon) * best; }

    // Draws one of `picks` (candidates within the threshold, increasing) for channel x.
    void choose(int x, const std::vector<int>& picks) {
        const int k = picks[draw_index(m_rng, picks.size())];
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
            const auto [ex_begin, ex_end] = excluded(x);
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

    // --- fast path ----------------------------------------------------------------------------
    // Per frame, in float: the windowed distance of every varying channel y to every
    // candidate k at once,
    //   E(k, y) = S(k, y) + A(y) - 2 C(k, y),
    // with S the inputs' Gaussian-weighted window sums of squares (precomputed), A the output
    // window's and C the cross term (n shifted column sums: sliding dot products); then
    // D = E W^T (one matrix product, or sparse sums for physical and top-k weights). A
    // constant channel adds exactly 0 to every distance (its copies equal its input), so it
    // is left out of both sums; a channel whose neighbours are all constant ties everywhere.
    // |D - exact| is bounded (see margin_scale()); the candidates the bound cannot place
    // are rescored with the double sums of the definition, so the choice is the reference's.
    void prepare_fast_path() {
        for (int y = 0; y < m_columns; ++y)
            if (m_in.z.col(y).maxCoeff() > m_in.z.col(y).minCoeff()) m_varying.push_back(y);
        const int varying = static_cast<int>(m_varying.size());
        m_slot.assign(static_cast<std::size_t>(m_columns), -1);
        for (int j = 0; j < varying; ++j) m_slot[m_varying[j]] = j;
        // Targets: channels with a varying neighbour (the others' distances are all 0).
        m_target.assign(static_cast<std::size_t>(m_columns), -1);
        m_of_varying.resize(static_cast<std::size_t>(m_columns));
        long long nonzeros = 0;
        int targets = 0;
        for (int x = 0; x < m_columns; ++x) {
            for (const auto& [y, w] : m_nb.of[x])
                if (m_slot[y] >= 0) m_of_varying[x].emplace_back(y, w);
            if (m_of_varying[x].empty()) continue;
            m_target[x] = targets++;
            nonzeros += static_cast<long long>(m_of_varying[x].size());
        }
        const int candidates = m_cand.count();
        m_zf = m_in.z.cast<float>();
        Eigen::MatrixXd s = Eigen::MatrixXd::Zero(candidates, varying);
        for (int j = 0; j < varying; ++j)
            for (const CandidateSegment& seg : m_cand.segments)
                for (int i = 1; i <= m_n; ++i)
                    s.col(j).segment(seg.first_candidate, seg.length) +=
                        m_g[i - 1] * m_in.z.col(m_varying[j]).segment(seg.first_row - i, seg.length).array().square().matrix();
        m_S = s.cast<float>();
        m_S_max = s.colwise().maxCoeff().transpose();
        m_wt.setZero(varying, targets);
        m_w_varying.setZero(m_columns, varying);
        for (int x = 0; x < m_columns; ++x)
            for (const auto& [y, w] : m_of_varying[x]) {
                if (m_target[x] >= 0) m_wt(m_slot[y], m_target[x]) = static_cast<float>(w);
                m_w_varying(x, m_slot[y]) = w;
            }
        m_dense = nonzeros * 4 > static_cast<long long>(targets) * varying;
        m_E.resize(candidates, varying);
        m_D.resize(candidates, targets);
        m_cache.resize(candidates, m_columns);
        m_stamp.setConstant(candidates, m_columns, -1);
        m_A.resize(varying);
        m_coef.resize(m_n, varying);
        m_parts = worker_count(candidates);
        if (m_parts > 1) {
            m_workers_started = m_workers.start(m_parts, [this](int part) {
                const auto [begin, end] = part_rows(part);
                distances_of_rows(begin, end);
            });
            if (!m_workers_started) m_parts = 1;
        }
        m_margin.resize(m_columns);
        m_error_scale = margin_scale(nonzeros > 0 ? static_cast<int>(m_dense ? varying : max_neighbours()) : 0);
    }

    // Threads for the distances: params.threads (0: the hardware's), at most one per 128
    // candidates (fewer rows do not pay for the hand-over).
    int worker_count(int candidates) const {
        const int wanted = m_p.threads > 0 ? m_p.threads : static_cast<int>(std::thread::hardware_concurrency());
        return std::clamp(std::min(wanted, candidates / 128), 1, 64);
    }

    int max_neighbours() const {
        std::size_t most = 0;
        for (const auto& of : m_of_varying) most = std::max(most, of.size());
        return static_cast<int>(most);
    }

    // |D_fast - D| <= scale * sum_y w_xy (A_y + S_y(k)): E's float sums have n + 3 terms of
    // magnitude at most 2 (A + S) each, D adds `terms` of them, every input is rounded to
    // float once; a factor of 4 on top, and the double sums' own error.
    double margin_scale(int terms) const {
        return 4.0 * (2.0 * m_n + 2.0 * terms + 20.0) * kFloatUnit + kDoubleErrorScale;
    }

    double cached_channel_distance(int y, int k) {
        if (m_stamp(k, y) != m_t) {
            m_stamp(k, y) = m_t;
            m_cache(k, y) = channel_distance(y, k);
        }
        return m_cache(k, y);
    }

    // reference_distance() without the constant channels' exact zeros (x + 0.0 == x): the
    // same double, bit for bit.
    double exact_distance(int x, int k) {
        double sum = 0.0;
        for (const auto& [y, w] : m_of_varying[x]) sum += w * cached_channel_distance(y, k);
        return sum;
    }

    // The lag coefficients 2 g_i o(t-i, y) and output window sums A(y) of this frame, then E
    // and D for every candidate (split by candidate rows over the threads: each row's
    // arithmetic is the same whichever thread does it), then the margins.
    void window_distances() {
        const int varying = static_cast<int>(m_varying.size());
        for (int j = 0; j < varying; ++j) {
            const int y = m_varying[j];
            double a = 0.0;
            for (int i = 1; i <= m_n; ++i) {
                const double o = m_zout(m_t - i, y);
                a += m_g[i - 1] * o * o;
                m_coef(i - 1, j) = static_cast<float>(2.0 * m_g[i - 1] * o);
            }
            m_A(j) = a;
        }
        if (m_workers_started)
            m_workers.run();
        else
            distances_of_rows(0, m_cand.count());
        m_margin.noalias() = m_error_scale * (m_w_varying * (m_A + m_S_max));
    }

    // Candidates [begin, end) of this thread's part, on 16-float boundaries (separate cache
    // lines in every column).
    std::pair<int, int> part_rows(int part) const {
        const int blocks = (m_cand.count() + 15) / 16;
        const auto edge = [&](int p) { return std::min(m_cand.count(), 16 * (blocks * p / m_parts)); };
        return {edge(part), edge(part + 1)};
    }

    // E and D rows [begin, end).
    void distances_of_rows(int begin, int end) {
        if (end <= begin) return;
        const int varying = static_cast<int>(m_varying.size());
        for (int j = 0; j < varying; ++j) {
            const float af = static_cast<float>(m_A(j));
            const float* z = m_zf.col(m_varying[j]).data();
            const float* coef = m_coef.col(j).data();
            for (const CandidateSegment& seg : m_cand.segments) {
                const int lo = std::max(begin, seg.first_candidate);
                const int hi = std::min(end, seg.first_candidate + seg.length);
                if (lo >= hi) continue;
                cross_window(z + seg.first_row + (lo - seg.first_candidate), m_S.col(j).data() + lo, af, coef,
                             m_E.col(j).data() + lo, hi - lo);
            }
        }
        const int rows = end - begin;
        if (m_dense) {
            m_D.middleRows(begin, rows).noalias() = m_E.middleRows(begin, rows) * m_wt;
            return;
        }
        for (int x = 0; x < m_columns; ++x) {
            if (m_target[x] < 0) continue;
            auto d = m_D.col(m_target[x]).segment(begin, rows);
            d.setZero();
            for (const auto& [y, w] : m_of_varying[x])
                d += static_cast<float>(w) * m_E.col(m_slot[y]).segment(begin, rows);
        }
    }

    // e[k] = s[k] + a - sum_i coef[i-1] z[k - i]: one channel's window distances over one
    // segment (z points at the segment's first candidate row).
    // Blocks of 16 candidates run through all n lags in registers (the same operations in the
    // same order per element as one pass per lag, without reloading e n times).
    void cross_window(const float* z, const float* s, float a, const float* coef, float* e, int length) const {
        constexpr int kBlock = 16;
        using Block = Eigen::Array<float, kBlock, 1>;
        int k = 0;
        for (; k + kBlock <= length; k += kBlock) {
            Block acc = Eigen::Map<const Block>(s + k) + a;
            for (int i = 1; i <= m_n; ++i) acc -= coef[i - 1] * Eigen::Map<const Block>(z + k - i);
            Eigen::Map<Block>(e + k) = acc;
        }
        for (; k < length; ++k) {
            float acc = s[k] + a;
            for (int i = 1; i <= m_n; ++i) acc -= coef[i - 1] * z[k - i];
            e[k] = acc;
        }
    }

    // The picks straight from the float distances, when the bound settles every candidate:
    // the exact best lies in [lowest - margin, lowest + margin], so the threshold lies in
    // [threshold_of(lowest - margin), threshold_of(lowest + margin)]; a candidate more than a
    // margin below that range is surely in, one more than a margin above it surely out. The
    // usual case (epsilon is a 10% band, the margin a few float ulps), and the same picks as
    // the exact scan. False (m_picks unspecified) when some candidate needs its exact distance.
    bool picks_without_rescoring(const float* d, float lowest, double margin, int ex_begin, int ex_end) {
        // The bounds' own double rounding (relative 1e-16) is far inside this slack.
        const double slack = margin + 1e-12 * std::abs(static_cast<double>(lowest));
        const float surely_in = float_below(threshold_of(lowest - slack) - slack);
        const double surely_out = threshold_of(lowest + slack) + slack;
        collect_at_most(d, surely_out, ex_begin, ex_end);
        m_picks.clear();
        for (int k : m_near) {
            if (d[k] >= surely_in) return false;  // between the bounds: needs its exact distance
            m_picks.push_back(k);
        }
        return !m_picks.empty();
    }

    // The largest float <= v and the smallest float >= v, so float comparisons against them
    // imply the double comparisons against v.
    static float float_below(double v) {
        const float f = static_cast<float>(v);
        return static_cast<double>(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
    }
    static float float_above(double v) {
        const float f = static_cast<float>(v);
        return static_cast<double>(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
    }

    static float lowest_in(const float* d, int begin, int end) {
        if (end <= begin) return std::numeric_limits<float>::infinity();
        return Eigen::Map<const Eigen::ArrayXf>(d + begin, end - begin).minCoeff();
    }

    // Appends to `out` the k in [begin, end) with d[k] < bound, increasing; blocks of 64 with
    // no such k (nearly all of them) are skipped with one SIMD minimum (several packets per
    // block: Eigen reduces a block of one AVX-512 packet one float at a time).
    static void collect_below(const float* d, int begin, int end, float bound, std::vector<int>& out) {
        constexpr int kBlock = 64;
        int k = begin;
        for (; k + kBlock <= end; k += kBlock) {
            if (Eigen::Map<const Eigen::Array<float, kBlock, 1>>(d + k).minCoeff() >= bound) continue;
            for (int j = k; j < k + kBlock; ++j)
                if (d[j] < bound) out.push_back(j);
        }
        for (; k < end; ++k)
            if (d[k] < bound) out.push_back(k);
    }

    // The allowed candidates with d[k] <= bound, and maybe a few just above it (the float
    // comparison is rounded outwards): increasing, into m_near.
    void collect_at_most(const float* d, double bound, int ex_begin, int ex_end) {
        const float above = std::nextafter(float_above(bound), std::numeric_limits<float>::infinity());
        m_near.clear();
        collect_below(d, 0, ex_begin, above, m_near);
        collect_below(d, ex_end, m_cand.count(), above, m_near);
    }

    void fast_frame() {
        window_distances();
        const int candidates = m_cand.count();
        for (int x = 0; x < m_columns; ++x) {
            const auto [ex_begin, ex_end] = excluded(x);
            if (m_target[x] < 0) {  // every distance is exactly 0: every candidate ties
                m_picks.clear();
                for (int k = 0; k < candidates; ++k)
                    if (k < ex_begin || k >= ex_end) m_picks.push_back(k);
                choose(x, m_picks);
                continue;
            }
            const float* d = m_D.col(m_target[x]).data();
            const float lowest = std::min(lowest_in(d, 0, ex_begin), lowest_in(d, ex_end, candidates));
            // |fast - exact| <= margin for every candidate. The exact minimum lies among the
            // candidates within 2 margins of the fast one; then only the candidates within a
            // margin of the threshold need their exact distance.
            const double margin = 2.0 * m_margin(x) + 1e-300;
            if (picks_without_rescoring(d, lowest, margin, ex_begin, ex_end)) {
                choose(x, m_picks);
                continue;
            }
            ++m_undecided;
            // A candidate beyond near_best (or surely_out below) cannot be the best (or a
            // pick); the few collected beyond it are judged exactly, which changes nothing.
            collect_at_most(d, lowest + 2.0 * margin, ex_begin, ex_end);
            double best = std::numeric_limits<double>::infinity();
            for (int k : m_near) best = std::min(best, exact_distance(x, k));
            m_rescored += static_cast<long long>(m_near.size());
            const double threshold = threshold_of(best);
            const double surely_in = threshold - margin, surely_out = threshold + margin;
            collect_at_most(d, surely_out, ex_begin, ex_end);
            m_picks.clear();
            for (int k : m_near) {
                if (d[k] < surely_in) {
                    m_picks.push_back(k);
                    continue;
                }
                ++m_rescored;
                if (exact_distance(x, k) <= threshold) m_picks.push_back(k);
            }
            choose(x, m_picks);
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
        if (!m_p.reference && m_p.frames > m_n)
            m_out.notes.push_back("rescored per sample: " + std::to_string(static_cast<double>(m_rescored) /
                                                                           (double(m_p.frames - m_n) * m_columns)) +
                                  ", rescoring samples: " +
                                  std::to_string(static_cast<double>(m_undecided) /
                                                 (double(m_p.frames - m_n) * m_columns)));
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
    long long m_rescored = 0;
    long long m_undecided = 0;  // samples the float bound could not settle alone

    StackedInputs m_in;
    Candidates m_cand;
    Eigen::MatrixXd m_zout;  // output frames x columns, scaled like m_in.z
    Eigen::VectorXd m_g;
    Neighbours m_nb;
    MethodOutput m_out;
    std::vector<int> m_source, m_run, m_pending, m_picks, m_near;
    std::vector<std::pair<int, double>> m_scored;

    // fast path
    std::vector<int> m_varying;  // channels that vary over the inputs
    std::vector<int> m_slot;     // column -> index in m_varying, or -1
    std::vector<int> m_target;   // column -> column of m_D, or -1 (no varying neighbour)
    std::vector<std::vector<std::pair<int, double>>> m_of_varying;  // m_nb.of without constant channels
    Eigen::MatrixXf m_zf, m_S, m_E, m_D, m_wt;
    Eigen::MatrixXf m_coef;  // n x varying: 2 g_i o(t-i, y) of this frame
    int m_parts = 1;
    bool m_workers_started = false;
    PartWorkers m_workers;  // last member: its threads stop before the data they use goes
    Eigen::MatrixXd m_cache, m_w_varying;
    Eigen::MatrixXi m_stamp;
    Eigen::VectorXd m_S_max, m_A, m_margin;
    double m_error_scale = 0.0;
    bool m_dense = true;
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
    p.reference = s.reference;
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

int longest_replay_run(const Provenance& provenance) {
    const Eigen::Index frames = provenance.frame.rows();
    if (frames == 0) return 0;
    int best = 1, run = 1;
    for (Eigen::Index t = 1; t < frames; ++t) {
        bool advances = true;
        for (Eigen::Index x = 0; x < provenance.frame.cols() && advances; ++x)
            advances = provenance.clip(t, x) >= 0 && provenance.clip(t, x) == provenance.clip(t - 1, x) &&
                       provenance.frame(t, x) == provenance.frame(t - 1, x) + 1;
        run = advances ? run + 1 : 1;
        best = std::max(best, run);
    }
    return best;
}

}  // namespace motex
