#include "core/synth/pixel_search.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <system_error>
#include <thread>

namespace motex::pixel_detail {

namespace {

// Bound on the double rounding error of one distance relative to the magnitude of the terms
// it sums (about 1e-14 for n + columns + 10 operations); 1e-9 leaves a wide safety factor.
constexpr double kDoubleErrorScale = 1e-9;
// Unit roundoff of float: the fast sums run in float (half the memory traffic, twice the SIMD
// lanes of double) and are checked against a bound built from it.
constexpr double kFloatUnit = 0x1.0p-24;
// Candidate rows are handled in blocks of this many (one AVX-512 register of floats).
constexpr int kBlockRows = 16;
// At most this many distinct candidates are probed for the upper bounds of a frame.
constexpr int kMaxProbeRows = 16;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The cascade's stage ends as shares of the channels (by weight order). Measured on CMU 07_05
// (75 varying channels): after 32% of them the rows some channel may still pick are about
// 32%, after 53% 16%, after 64% under 1%.
constexpr double kStageShares[] = {0.32, 0.53, 0.64};

// The smallest float >= v: a float comparison against it implies the double one against v.
float float_above(double v) {
    const float f = static_cast<float>(v);
    return static_cast<double>(f) < v ? std::nextafter(f, kInfinity) : f;
}

float min_of(const float* d, int count) {
    if (count <= 0) return kInfinity;
    return Eigen::Map<const Eigen::ArrayXf>(d, count).minCoeff();
}

}  // namespace

// Candidates first_candidate.. (stacked rows first_row..), consecutive in one clip.
struct FastPixelSearch::Block {
    int first_candidate = 0, first_row = 0, length = 0;
};

// One thread's share of the candidates and its scratch. The parts write disjoint data: their
// own matrices and the exact-distance cache rows of their own candidates.
struct FastPixelSearch::Part {
    std::vector<Block> blocks;  // this part's candidates, increasing
    std::vector<int> active;    // blocks still in the cascade
    std::vector<int> offset;    // compact row of each active block's first candidate
    int rows = 0;               // compact rows in use
    Eigen::MatrixXf E, L;       // compact rows x channel slots, compact rows x targets
    Eigen::ArrayXf slack;       // per compact row: min over targets of L - bound
    std::vector<double> bound;  // per target: rows above it are no channel's pick
    std::vector<float> lowest;  // per target, after the last stage
    std::vector<int> lowest_candidate;  // per target: where (-1: none)
    std::vector<std::vector<std::pair<int, float>>> near;  // per target: (candidate, fast D) near the best

    void reset_to_all_blocks() {
        active.resize(blocks.size());
        std::iota(active.begin(), active.end(), 0);
        offset.resize(blocks.size());
        rows = 0;
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            offset[b] = rows;
            rows += blocks[b].length;
        }
    }

    // Calls visit(compact_row, first_candidate, count) for the runs of active rows whose
    // candidates are outside [ex_begin, ex_end), in increasing order; candidate of compact row
    // r + i is first_candidate + i. Adjacent blocks make one run.
    template <class Visit>
    void for_allowed_runs(int ex_begin, int ex_end, Visit visit) const {
        const auto flush = [&](int row, int first, int count) {
            const int end = first + count;
            if (ex_end <= first || ex_begin >= end || ex_begin >= ex_end) {
                visit(row, first, count);
                return;
            }
            if (ex_begin > first) visit(row, first, ex_begin - first);
            if (ex_end < end) visit(row + (ex_end - first), ex_end, end - ex_end);
        };
        int row = 0, first = 0, count = 0;
        for (std::size_t a = 0; a < active.size(); ++a) {
            const Block& b = blocks[static_cast<std::size_t>(active[a])];
            if (count > 0 && offset[a] == row + count && b.first_candidate == first + count) {
                count += b.length;
                continue;
            }
            if (count > 0) flush(row, first, count);
            row = offset[a];
            first = b.first_candidate;
            count = b.length;
        }
        if (count > 0) flush(row, first, count);
    }
};

// Runs job(part) for part = 0..parts-1 on each call of run(), part 0 on the caller and the
// others on threads kept alive between calls (a frame's work is tens of microseconds:
// starting threads per frame would cost more). run() returns when all are done.
class FastPixelSearch::Workers {
public:
    ~Workers() { stop(); }

    // False (and no threads left) when the system refuses a thread: the caller runs alone.
    bool start(int parts, std::function<void(int)> job) {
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
        spin_while([&] { return m_remaining.load(std::memory_order_acquire) != 0; });
        for (int left = m_remaining.load(); left != 0; left = m_remaining.load()) m_remaining.wait(left);
    }

private:
    // A frame's hand-over is due again in tens of microseconds; a futex wake-up can take as
    // long (more in a virtual machine), so both sides spin a little before they sleep.
    template <class Busy>
    static void spin_while(Busy busy) {
        for (int i = 0; i < 20000 && busy(); ++i) cpu_relax();
    }
    static void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }

    void serve(int part) {
        unsigned seen = 0;
        for (;;) {
            spin_while([&] { return m_generation.load(std::memory_order_acquire) == seen; });
            m_generation.wait(seen);  // futex wait when the spin ran out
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

FastPixelSearch::FastPixelSearch(SearchSetup setup) : m_s(std::move(setup)) {
    m_n = static_cast<int>(m_s.lag_weights.size());
    m_columns = static_cast<int>(m_s.inputs->z.cols());
    m_candidates = m_s.candidates->count();
    order_channels();
    precompute_window_squares();
    make_weights();
    make_parts();
    m_cache.resize(m_columns, m_candidates);
    m_stamp.setConstant(m_columns, m_candidates, -1);
    m_A.resize(static_cast<Eigen::Index>(m_varying.size()));
    m_coef.resize(m_n, static_cast<Eigen::Index>(m_varying.size()));
    m_coef_reversed.resize(m_n, static_cast<Eigen::Index>(m_varying.size()));
    m_margin.setZero(m_columns);
    m_settled.assign(m_target_column.size(), -1);
}

FastPixelSearch::~FastPixelSearch() = default;

// Varying channels by decreasing total weight (the first stages sum the channels that weigh
// most in most distances); targets are the channels with a varying neighbour (the others'
// distances are all exactly 0). A constant channel adds exactly 0 to every distance.
void FastPixelSearch::order_channels() {
    const Eigen::MatrixXd& z = m_s.inputs->z;
    const std::vector<NeighbourList>& nb = *m_s.neighbours;
    std::vector<double> total(static_cast<std::size_t>(m_columns), 0.0);
    for (int x = 0; x < m_columns; ++x)
        for (const auto& [y, w] : nb[x]) total[y] += w;
    for (int y = 0; y < m_columns; ++y)
        if (z.col(y).maxCoeff() > z.col(y).minCoeff()) m_varying.push_back(y);
    std::stable_sort(m_varying.begin(), m_varying.end(), [&](int a, int b) { return total[a] > total[b]; });
    m_slot.assign(static_cast<std::size_t>(m_columns), -1);
    for (std::size_t j = 0; j < m_varying.size(); ++j) m_slot[m_varying[j]] = static_cast<int>(j);
    m_target.assign(static_cast<std::size_t>(m_columns), -1);
    m_of_varying.resize(static_cast<std::size_t>(m_columns));
    for (int x = 0; x < m_columns; ++x) {
        for (const auto& [y, w] : nb[x])
            if (m_slot[y] >= 0) m_of_varying[x].emplace_back(y, w);
        if (m_of_varying[x].empty()) continue;
        m_target[x] = static_cast<int>(m_target_column.size());
        m_target_column.push_back(x);
    }
}

void FastPixelSearch::precompute_window_squares() {
    const Eigen::MatrixXd& z = m_s.inputs->z;
    const int varying = static_cast<int>(m_varying.size());
    m_zf = z.cast<float>();
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m_candidates, varying);
    for (int j = 0; j < varying; ++j)
        for (const CandidateSegment& seg : m_s.candidates->segments)
            for (int i = 1; i <= m_n; ++i)
                s.col(j).segment(seg.first_candidate, seg.length) +=
                    m_s.lag_weights[i - 1] *
                    z.col(m_varying[j]).segment(seg.first_row - i, seg.length).array().square().matrix();
    m_S = s.cast<float>();
    m_S_max = varying > 0 ? Eigen::VectorXd(s.colwise().maxCoeff().transpose()) : Eigen::VectorXd();
}

// W^T in cascade order for the matrix products (dense weights) or the neighbour lists
// (physical and top-k: few neighbours each, summed directly in one stage).
void FastPixelSearch::make_weights() {
    const int varying = static_cast<int>(m_varying.size());
    const int targets = static_cast<int>(m_target_column.size());
    m_wt.setZero(varying, targets);
    m_w_varying.setZero(m_columns, varying);
    long long nonzeros = 0;
    std::size_t most = 0;
    for (int x = 0; x < m_columns; ++x) {
        for (const auto& [y, w] : m_of_varying[x]) {
            if (m_target[x] >= 0) m_wt(m_slot[y], m_target[x]) = static_cast<float>(w);
            m_w_varying(x, m_slot[y]) = w;
        }
        nonzeros += static_cast<long long>(m_of_varying[x].size());
        most = std::max(most, m_of_varying[x].size());
    }
    m_dense = nonzeros * 4 > static_cast<long long>(targets) * varying;
    m_stage_end.clear();
    if (m_dense)
        for (double share : kStageShares) {
            const int end = static_cast<int>(std::lround(share * varying));
            if (end > 0 && end < varying && (m_stage_end.empty() || end > m_stage_end.back())) m_stage_end.push_back(end);
        }
    m_stage_end.push_back(varying);
    // |L_fast - L| <= scale * sum_y w_xy (A_y + S_y(k)): E's float sums have n + 3 terms of
    // magnitude at most 2 (A + S) each, L adds `terms` of them, every input is rounded to
    // float once; a factor of 4 on top, and the double sums' own error.
    const int terms = nonzeros > 0 ? (m_dense ? varying : static_cast<int>(most)) : 0;
    m_error_scale = 4.0 * (2.0 * m_n + 2.0 * terms + 20.0) * kFloatUnit + kDoubleErrorScale;
}

// Threads: setup.threads (0: the hardware's), at most one per 128 candidates (fewer rows do
// not pay for the hand-over); the blocks split evenly between them.
void FastPixelSearch::make_parts() {
    std::vector<Block> blocks;
    for (const CandidateSegment& seg : m_s.candidates->segments)
        for (int off = 0; off < seg.length; off += kBlockRows)
            blocks.push_back({seg.first_candidate + off, seg.first_row + off, std::min(kBlockRows, seg.length - off)});
    const int wanted = m_s.threads > 0 ? m_s.threads : static_cast<int>(std::thread::hardware_concurrency());
    const int parts = std::clamp(std::min(wanted, m_candidates / 128), 1, 64);
    const int varying = static_cast<int>(m_varying.size()), targets = static_cast<int>(m_target_column.size());
    const std::size_t count = blocks.size();
    for (int p = 0; p < parts; ++p) {
        auto part = std::make_unique<Part>();
        part->blocks.assign(blocks.begin() + static_cast<std::ptrdiff_t>(count * p / parts),
                            blocks.begin() + static_cast<std::ptrdiff_t>(count * (p + 1) / parts));
        int rows = 0;
        for (const Block& b : part->blocks) rows += b.length;
        part->E.resize(rows, varying);
        part->L.resize(rows, targets);
        part->slack.resize(rows);
        part->bound.resize(static_cast<std::size_t>(targets));
        part->lowest.resize(static_cast<std::size_t>(targets));
        part->lowest_candidate.assign(static_cast<std::size_t>(targets), -1);
        part->near.resize(static_cast<std::size_t>(targets));
        m_parts.push_back(std::move(part));
    }
    if (parts > 1) {
        m_workers = std::make_unique<Workers>();
        if (!m_workers->start(parts, [this](int p) { search_part(*m_parts[static_cast<std::size_t>(p)]); })) {
            m_workers.reset();
            while (m_parts.size() > 1) {  // one part takes every block
                Part& last = *m_parts.back();
                m_parts.front()->blocks.insert(m_parts.front()->blocks.end(), last.blocks.begin(), last.blocks.end());
                m_parts.pop_back();
            }
            Part& only = *m_parts.front();
            only.E.resize(m_candidates, varying);
            only.L.resize(m_candidates, targets);
            only.slack.resize(m_candidates);
        }
    }
}

void FastPixelSearch::find_picks(const Eigen::MatrixXd& zout, int t, const std::vector<std::pair<int, int>>& excluded,
                                 const std::vector<int>& sources, const std::vector<int>& runs,
                                 std::vector<std::vector<int>>& picks) {
    m_zout = &zout;
    m_copy_end.resize(static_cast<std::size_t>(m_columns));
    for (int y = 0; y < m_columns; ++y) m_copy_end[y] = runs[y] >= m_n ? sources[y] : -1;
    m_shared_copy_end = m_varying.empty() ? -1 : m_copy_end[static_cast<std::size_t>(m_varying.front())];
    for (int y : m_varying)
        if (m_copy_end[static_cast<std::size_t>(y)] != m_shared_copy_end) m_shared_copy_end = -1;
    m_t = t;
    m_excluded = &excluded;
    const bool every_target_settled = settle_verbatim_continuations(sources);
    picks.resize(static_cast<std::size_t>(m_columns));
    if (every_target_settled) {
        for (int x = 0; x < m_columns; ++x) merge(x, picks[x]);
        return;
    }
    prepare_frame();
    probe_upper_bounds(sources);
    if (m_workers)
        m_workers->run();
    else
        search_part(*m_parts.front());
    for (int x = 0; x < m_columns; ++x) merge(x, picks[x]);
    m_stats.rows_total += m_candidates;
    for (const auto& part : m_parts) m_stats.rows_kept += part->rows;
}

// A target whose neighbour windows are all verbatim copies of the window before its
// continuation (the candidate after its source) is at distance exactly 0 there, so the
// threshold is 0, the continuation is a pick and the choice takes it (pixel.h): no search.
// True when that settles every target.
bool FastPixelSearch::settle_verbatim_continuations(const std::vector<int>& sources) {
    bool all = true;
    for (std::size_t xi = 0; xi < m_target_column.size(); ++xi) {
        const int x = m_target_column[xi];
        m_settled[xi] = verbatim_continuation(x, sources[static_cast<std::size_t>(x)]);
        all = all && m_settled[xi] >= 0;
    }
    return all;
}

int FastPixelSearch::verbatim_continuation(int x, int source) const {
    const std::vector<int>& of_row = m_s.candidates->of_row;
    if (source < 0 || source + 1 >= static_cast<int>(of_row.size())) return -1;
    const int next = of_row[static_cast<std::size_t>(source + 1)];
    const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(x)];
    if (next < 0 || (next >= ex_begin && next < ex_end)) return -1;
    for (const auto& [y, w] : m_of_varying[static_cast<std::size_t>(x)])
        if (m_copy_end[static_cast<std::size_t>(y)] != source) return -1;
    return next;
}

// The lag coefficients 2 g_i o(t-i, y) and output window sums A(y) of this frame, and the
// margins.
void FastPixelSearch::prepare_frame() {
    const Eigen::VectorXd& g = m_s.lag_weights;
    for (std::size_t j = 0; j < m_varying.size(); ++j) {
        const int y = m_varying[j];
        double a = 0.0;
        for (int i = 1; i <= m_n; ++i) {
            const double o = (*m_zout)(m_t - i, y);
            a += g[i - 1] * o * o;
            m_coef(i - 1, static_cast<Eigen::Index>(j)) = static_cast<float>(2.0 * g[i - 1] * o);
            m_coef_reversed(m_n - i, static_cast<Eigen::Index>(j)) = m_coef(i - 1, static_cast<Eigen::Index>(j));
        }
        m_A(static_cast<Eigen::Index>(j)) = a;
    }
    if (!m_varying.empty()) m_margin.noalias() = m_error_scale * (m_w_varying * (m_A + m_S_max));
}

void FastPixelSearch::search_part(Part& part) {
    part.reset_to_all_blocks();
    const int stages = static_cast<int>(m_stage_end.size());
    for (int s = 0; s < stages; ++s) {
        const int first = s == 0 ? 0 : m_stage_end[static_cast<std::size_t>(s - 1)];
        const int last = m_stage_end[static_cast<std::size_t>(s)];
        window_distances(part, first, last);
        accumulate(part, first, last, s == 0);
        if (s + 1 == stages) break;
        if (s == 0) set_prune_bounds(part);
        prune(part);
    }
    local_lists(part);
}

// E(k, y) = S(k, y) + a - sum_i coef_i z(k - i) for one block of candidates (z points at the
// block's first stacked row). Four accumulators over the lags: the chain of n dependent
// multiply-adds would otherwise wait on each one's latency.
static void block_window_distance(const float* z, const float* s, float a, const float* coef, int n, float* e,
                                  int length) {
    using Lanes = Eigen::Array<float, kBlockRows, 1>;
    using ConstLanes = Eigen::Map<const Lanes>;
    if (length == kBlockRows) {
        Lanes acc0 = ConstLanes(s) + a, acc1 = Lanes::Zero(), acc2 = Lanes::Zero(), acc3 = Lanes::Zero();
        int i = 1;
        for (; i + 3 <= n; i += 4) {
            acc0 -= coef[i - 1] * ConstLanes(z - i);
            acc1 -= coef[i] * ConstLanes(z - i - 1);
            acc2 -= coef[i + 1] * ConstLanes(z - i - 2);
            acc3 -= coef[i + 2] * ConstLanes(z - i - 3);
        }
        for (; i <= n; ++i) acc0 -= coef[i - 1] * ConstLanes(z - i);
        Eigen::Map<Lanes> out(e);
        out = (acc0 + acc1) + (acc2 + acc3);
        return;
    }
    for (int k = 0; k < length; ++k) {
        float acc = s[k] + a;
        for (int i = 1; i <= n; ++i) acc -= coef[i - 1] * z[k - i];
        e[k] = acc;
    }
}

// E for channel slots [first, last) on the part's active rows.
void FastPixelSearch::window_distances(Part& part, int first, int last) const {
    for (int j = first; j < last; ++j) {
        const float a = static_cast<float>(m_A(j));
        const float* z = m_zf.col(m_varying[static_cast<std::size_t>(j)]).data();
        const float* coef = m_coef.col(j).data();
        const float* s = m_S.col(j).data();
        float* e = part.E.col(j).data();
        for (std::size_t i = 0; i < part.active.size(); ++i) {
            const Block& b = part.blocks[static_cast<std::size_t>(part.active[i])];
            block_window_distance(z + b.first_row, s + b.first_candidate, a, coef, m_n, e + part.offset[i], b.length);
        }
    }
}

// L += E(:, first..last) W^T(first..last, :): one matrix product, or the neighbour sums.
void FastPixelSearch::accumulate(Part& part, int first, int last, bool first_stage) const {
    const int rows = part.rows;
    if (m_dense) {
        const auto e = part.E.block(0, first, rows, last - first);
        const auto w = m_wt.middleRows(first, last - first);
        if (first_stage)
            part.L.topRows(rows).noalias() = e * w;
        else
            part.L.topRows(rows).noalias() += e * w;
        return;
    }
    for (int x = 0; x < m_columns; ++x) {
        if (m_target[x] < 0) continue;
        auto d = part.L.col(m_target[x]).head(rows);
        d.setZero();
        for (const auto& [y, w] : m_of_varying[x])
            if (m_slot[y] >= first && m_slot[y] < last) d += static_cast<float>(w) * part.E.col(m_slot[y]).head(rows);
    }
}

// Upper bounds of every target's best before the parts run: the fast distances (E and one
// small matrix product, the same float arithmetic as the cascade) at the candidates that
// continue what each channel copied last frame, which are usually close to the best. The
// exact best is at most a probe's fast distance plus the margin.
void FastPixelSearch::probe_upper_bounds(const std::vector<int>& sources) {
    m_probe.clear();
    const auto add_after_row = [&](int row) {
        const std::vector<int>& of_row = m_s.candidates->of_row;
        if (row < 0 || row + 1 >= static_cast<int>(of_row.size())) return;
        const int next = of_row[static_cast<std::size_t>(row + 1)];
        if (next >= 0 && m_probe.size() < static_cast<std::size_t>(kMaxProbeRows) &&
            std::find(m_probe.begin(), m_probe.end(), next) == m_probe.end())
            m_probe.push_back(next);
    };
    for (int x : m_target_column) add_after_row(sources[static_cast<std::size_t>(x)]);
    // Each part's best rows of the last frame, advanced: a good row in every part, also when
    // the channels' own continuations ran off the end of a clip.
    for (const auto& part : m_parts)
        for (int k : part->lowest_candidate)
            if (k >= 0) add_after_row(m_s.candidates->row[static_cast<std::size_t>(k)]);
    const int targets = static_cast<int>(m_target_column.size()), probes = static_cast<int>(m_probe.size());
    m_upper.assign(static_cast<std::size_t>(targets), std::numeric_limits<double>::infinity());
    if (probes == 0 || !m_dense) return;
    const int varying = static_cast<int>(m_varying.size());
    m_probe_E.resize(probes, varying);
    for (int j = 0; j < varying; ++j) {
        const float* z = m_zf.col(m_varying[static_cast<std::size_t>(j)]).data();
        const auto coef = m_coef_reversed.col(j);
        for (int p = 0; p < probes; ++p) {
            const int k = m_probe[static_cast<std::size_t>(p)];
            const int row = m_s.candidates->row[static_cast<std::size_t>(k)];
            m_probe_E(p, j) = m_S(k, j) + static_cast<float>(m_A(j)) -
                              Eigen::Map<const Eigen::VectorXf>(z + row - m_n, m_n).dot(coef);
        }
    }
    m_probe_L.noalias() = m_probe_E * m_wt;
    for (int xi = 0; xi < targets; ++xi) {
        const int x = m_target_column[static_cast<std::size_t>(xi)];
        const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(x)];
        for (int p = 0; p < probes; ++p) {
            const int k = m_probe[static_cast<std::size_t>(p)];
            if (k >= ex_begin && k < ex_end) continue;
            m_upper[static_cast<std::size_t>(xi)] =
                std::min(m_upper[static_cast<std::size_t>(xi)], double(m_probe_L(p, xi)) + margin_of(x));
        }
    }
}

// A row whose partial sum L exceeds (1 + epsilon) times an upper bound of the best, margins
// included, is no pick of that target: L - margin <= its exact distance. A target no probe
// bounds gets the exact distance at its own lowest row after the first stage.
void FastPixelSearch::set_prune_bounds(Part& part) {
    const int first_candidate = part.blocks.empty() ? 0 : part.blocks.front().first_candidate;
    for (std::size_t xi = 0; xi < m_target_column.size(); ++xi) {
        if (m_settled[xi] >= 0) {  // keeps no row
            part.bound[xi] = -std::numeric_limits<double>::infinity();
            continue;
        }
        const int x = m_target_column[xi];
        double upper = m_upper[xi];
        if (upper == std::numeric_limits<double>::infinity()) {
            const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(x)];
            const float* d = part.L.col(static_cast<Eigen::Index>(xi)).data();
            float best = kInfinity;
            int best_row = -1;
            part.for_allowed_runs(ex_begin, ex_end, [&](int row, int, int count) {
                const float m = min_of(d + row, count);
                if (m < best) {
                    best = m;
                    best_row = static_cast<int>(std::find(d + row, d + row + count, m) - d);
                }
            });
            // Before any pruning compact row r is candidate first_candidate + r.
            if (best_row >= 0) upper = exact_distance(x, first_candidate + best_row);
        }
        part.bound[xi] = threshold_of(upper) + 2.0 * margin_of(x) + 1e-12 * upper;
    }
}

// Keeps the blocks with a row some target may still pick (L <= bound for some target, i.e.
// L - bound <= 0: float subtraction keeps the sign), packed to the front.
void FastPixelSearch::prune(Part& part) const {
    const int rows = part.rows;
    auto slack = part.slack.head(rows);
    slack.setConstant(kInfinity);
    for (std::size_t xi = 0; xi < m_target_column.size(); ++xi)
        slack = slack.min(part.L.col(static_cast<Eigen::Index>(xi)).head(rows).array() - float_above(part.bound[xi]));
    std::size_t kept = 0;
    int packed = 0;
    for (std::size_t a = 0; a < part.active.size(); ++a) {
        const int row = part.offset[a], length = part.blocks[static_cast<std::size_t>(part.active[a])].length;
        if (slack.segment(row, length).minCoeff() > 0.0f) continue;
        if (packed != row)  // forward moves: packed < row, so nothing unread is overwritten
            for (Eigen::Index xi = 0; xi < part.L.cols(); ++xi)
                std::copy_n(part.L.col(xi).data() + row, length, part.L.col(xi).data() + packed);
        part.active[kept] = part.active[a];
        part.offset[kept] = packed;
        ++kept;
        packed += length;
    }
    part.active.resize(kept);
    part.offset.resize(kept);
    part.rows = packed;
}

// Per target: the lowest fast distance over the part's allowed rows, and the rows within the
// widest bound the merge can need (that of this part's own lowest, which is >= the global one).
void FastPixelSearch::local_lists(Part& part) const {
    for (std::size_t xi = 0; xi < m_target_column.size(); ++xi) {
        part.near[xi].clear();
        part.lowest[xi] = kInfinity;
        part.lowest_candidate[xi] = -1;
        if (m_settled[xi] >= 0) continue;
        const int x = m_target_column[xi];
        const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(x)];
        const float* d = part.L.col(static_cast<Eigen::Index>(xi)).data();
        float lowest = kInfinity;
        int where = -1;
        part.for_allowed_runs(ex_begin, ex_end, [&](int row, int candidate, int count) {
            const float m = min_of(d + row, count);
            if (m < lowest) {
                lowest = m;
                where = candidate + static_cast<int>(std::find(d + row, d + row + count, m) - (d + row));
            }
        });
        part.lowest[xi] = lowest;
        part.lowest_candidate[xi] = where;
        std::vector<std::pair<int, float>>& near = part.near[xi];
        if (lowest == kInfinity) continue;
        const double margin = margin_of(x);
        const double slack = margin + 1e-12 * std::abs(static_cast<double>(lowest));
        const float bound = float_above(threshold_of(lowest + slack) + slack);
        part.for_allowed_runs(ex_begin, ex_end, [&](int row, int candidate, int count) {
            for (int i = 0; i < count; ++i)
                if (d[row + i] <= bound) near.emplace_back(candidate + i, d[row + i]);
        });
    }
}

// The picks of column x from the parts' lists. The exact best lies in [lowest - margin,
// lowest + margin], so the threshold lies in [threshold_of(lowest - margin),
// threshold_of(lowest + margin)]: a candidate more than a margin below that range is surely
// in, one more than a margin above it surely out. Usually that settles all (epsilon is a 10%
// band, the margin a few float ulps); otherwise the best and the candidates near the
// threshold get their exact distances.
void FastPixelSearch::merge(int x, std::vector<int>& picks) {
    picks.clear();
    ++m_stats.samples;
    if (ties_everywhere(x)) return;
    const auto xi = static_cast<std::size_t>(m_target[x]);
    if (m_settled[xi] >= 0) {
        picks.push_back(m_settled[xi]);
        ++m_stats.settled;
        return;
    }
    float lowest_f = kInfinity;
    for (const auto& part : m_parts) lowest_f = std::min(lowest_f, part->lowest[xi]);
    const double lowest = lowest_f, margin = margin_of(x);
    const double slack = margin + 1e-12 * std::abs(lowest);
    const double surely_in = threshold_of(lowest - slack) - slack, surely_out = threshold_of(lowest + slack) + slack;
    m_near.clear();
    for (const auto& part : m_parts)
        for (const auto& kd : part->near[xi])
            if (kd.second <= surely_out) m_near.push_back(kd);
    // The exact best is always a pick, and it is in m_near (its fast distance is within a
    // margin of it, the lowest's within a margin of the lowest's exact one): alone, it is all.
    if (m_near.size() == 1 ||
        std::all_of(m_near.begin(), m_near.end(), [&](const auto& kd) { return kd.second < surely_in; })) {
        for (const auto& kd : m_near) picks.push_back(kd.first);
        return;
    }
    ++m_stats.undecided;
    m_near_exact.assign(m_near.size(), -1.0);  // distances are >= 0: -1 is "not computed"
    const auto exact_at = [&](std::size_t i) {
        if (m_near_exact[i] < 0.0) {
            m_near_exact[i] = exact_distance(x, m_near[i].first);
            ++m_stats.rescored;
        }
        return m_near_exact[i];
    };
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m_near.size(); ++i)
        if (m_near[i].second <= lowest + 2.0 * margin) best = std::min(best, exact_at(i));
    const double threshold = threshold_of(best);
    for (std::size_t i = 0; i < m_near.size(); ++i) {
        const double d = m_near[i].second;
        if (d > threshold + margin) continue;
        if (d < threshold - margin || exact_at(i) <= threshold) picks.push_back(m_near[i].first);
    }
}

// The reference's D_x(k) without its exact zeros (x + 0.0 == x): the same double, bit for bit.
// Zero are the constant channels and those whose window is a verbatim copy of the one before
// k (every difference is 0). The other channel distances are cached per frame.
double FastPixelSearch::exact_distance(int x, int k) {
    const int row = m_s.candidates->row[static_cast<std::size_t>(k)];
    if (m_shared_copy_end >= 0 && m_shared_copy_end == row - 1) return 0.0;  // every varying window copied
    double sum = 0.0;
    for (const auto& [y, w] : m_of_varying[x]) {
        if (m_copy_end[static_cast<std::size_t>(y)] == row - 1) continue;
        if (m_stamp(y, k) != m_t) {
            m_stamp(y, k) = m_t;
            m_cache(y, k) = channel_window_distance(*m_zout, m_t, m_s.inputs->z, row, y, m_s.lag_weights);
        }
        sum += w * m_cache(y, k);
    }
    return sum;
}

}  // namespace motex::pixel_detail
