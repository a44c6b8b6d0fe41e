#include "core/synth/pixel_search.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include "core/thread_pool.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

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
// One block's rows of one channel or target: one AVX-512 register.
using Lanes = Eigen::Array<float, kBlockRows, 1>;

// The cascade's stage ends as shares of the channels (by weight order). A block leaves at the
// first stage where no target can pick its rows, a target at the first where it can pick none,
// and a check costs one pass over the targets against the stage's channels x targets
// multiply-adds. On CMU 07_05 (1200 frames) of 25 blocks a frame 15 pass the first stage, 2
// reach the last, and the 74 targets a block starts with are 33 after the first; three stages
// ({0.32, 0.53, 0.64}) did a quarter more work, seventeen about as much.
constexpr double kStageShares[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

// The smallest float >= v: a float comparison against it implies the double one against v.
float float_above(double v) {
    const float f = static_cast<float>(v);
    if (static_cast<double>(f) >= v) return f;
    // The next float up: for a finite f >= 0 the next bit pattern (nextafter is a library call,
    // and this runs for every target of every frame).
    if (f >= 0.0f && f < kInfinity) return std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) + 1u);
    return std::nextafter(f, kInfinity);
}

// Bit i set when row i of a block is at or below `bound`. With AVX-512 one compare into a mask
// register; the plain loop (what other CPUs get) compiles to a compare and a reduction through
// shuffles, and this test runs for every target at every stage of every block.
std::uint32_t rows_at_or_below(const float* rows, float bound) {
#if defined(__AVX512F__)
    static_assert(kBlockRows == 16, "one AVX-512 register of floats");
    return _mm512_cmp_ps_mask(_mm512_loadu_ps(rows), _mm512_set1_ps(bound), _CMP_LE_OQ);
#else
    std::uint32_t below = 0;
    for (int i = 0; i < kBlockRows; ++i) below |= (rows[i] <= bound ? 1u : 0u) << i;
    return below;
#endif
}

bool any_at_or_below(const float* rows, float bound) { return rows_at_or_below(rows, bound) != 0; }

// Bits [first, last) of a block's rows, clipped to the block.
std::uint32_t row_bits(int first, int last) {
    const auto below = [](int i) { return i <= 0 ? 0u : i >= kBlockRows ? (1u << kBlockRows) - 1u : (1u << i) - 1u; };
    return below(last) & ~below(first);
}

}  // namespace

// Candidates first_candidate.. (stacked rows first_row..), consecutive in one clip.
struct FastPixelSearch::Block {
    int first_candidate = 0, first_row = 0, length = 0;
};

// One thread's scratch and its findings over the blocks it took this frame. Each block goes
// through the whole cascade before the next (its sums stay in registers and the first-level
// cache); the scratch's bounds tighten as its blocks finish.
struct FastPixelSearch::ThreadScratch {
    std::uint32_t frame = 0;                                // the frame the findings are of (frames count from 1)
    Eigen::Matrix<float, kBlockRows, Eigen::Dynamic> E, L;  // one block: rows x channel slots, rows x targets
    std::vector<int> searched;                              // this frame's targets not settled
    std::vector<int> alive;                                 // this block's targets that may still pick one of its rows
    std::vector<float> bound;           // per target: a block row whose partial sum is above is no pick
    std::vector<float> collect;         // per target: a row at or below may be a pick (goes to near)
    std::vector<float> lowest;          // per target: the lowest fast distance so far
    std::vector<int> lowest_candidate;  // per target: where (-1: none)
    std::vector<std::vector<std::pair<int, float>>> near;  // per target: (candidate, fast D) near the best
    long long rows_kept = 0;                               // rows that went through every stage this frame
    // Per four of targets (make_groups), this frame: its targets not settled, and their highest bound.
    std::vector<std::array<int, 4>> group_live;
    std::vector<int> group_count;
    std::vector<float> group_bound;
};

FastPixelSearch::FastPixelSearch(SearchSetup setup) : m_setup(std::move(setup)) {
    m_n = static_cast<int>(m_setup.lag_weights.size());
    m_columns = static_cast<int>(m_setup.inputs->z.cols());
    m_candidates = m_setup.candidates->count();
    order_channels();
    precompute_window_squares();
    make_weights();
    make_groups();
    make_scratch();
    m_cache.resize(m_columns, m_candidates);
    m_stamp.setConstant(m_columns, m_candidates, -1);
    m_A.resize(static_cast<Eigen::Index>(m_varying.size()));
    m_coef.resize(m_n, static_cast<Eigen::Index>(m_varying.size()));
    m_coef_reversed.resize(m_n, static_cast<Eigen::Index>(m_varying.size()));
    m_margin.setZero(m_columns);
    m_g_reversed = m_setup.lag_weights.reverse();
    m_settled.assign(m_target_column.size(), -1);
}

FastPixelSearch::~FastPixelSearch() = default;

// Varying channels by decreasing total weight (the first stages sum the channels that weigh
// most in most distances); targets are the channels with a varying neighbour (the others'
// distances are all exactly 0). A constant channel adds exactly 0 to every distance.
void FastPixelSearch::order_channels() {
    const Eigen::MatrixXd& z = m_setup.inputs->z;
    const std::vector<NeighbourList>& nb = *m_setup.neighbours;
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
    const Eigen::MatrixXd& z = m_setup.inputs->z;
    const int varying = static_cast<int>(m_varying.size());
    m_zf = z.cast<float>();
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(m_candidates, varying);
    for (int j = 0; j < varying; ++j)
        for (const CandidateSegment& seg : m_setup.candidates->segments)
            for (int i = 1; i <= m_n; ++i)
                s.col(j).segment(seg.first_candidate, seg.length) +=
                    m_setup.lag_weights[i - 1] *
                    z.col(m_varying[j]).segment(seg.first_row - i, seg.length).array().square().matrix();
    m_window_squares = s.cast<float>();
    m_window_squares_max = varying > 0 ? Eigen::VectorXd(s.colwise().maxCoeff().transpose()) : Eigen::VectorXd();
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
    m_slot_weights.resize(static_cast<std::size_t>(targets));
    for (int x = 0; x < m_columns; ++x) {
        for (const auto& [y, w] : m_of_varying[x]) {
            if (m_target[x] >= 0) {
                m_wt(m_slot[y], m_target[x]) = static_cast<float>(w);
                m_slot_weights[static_cast<std::size_t>(m_target[x])].emplace_back(m_slot[y], static_cast<float>(w));
            }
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
            if (end > 0 && end < varying && (m_stage_end.empty() || end > m_stage_end.back()))
                m_stage_end.push_back(end);
        }
    m_stage_end.push_back(varying);
    // |L_fast - D| <= scale * sum_y w_xy (A_y + S_y(k)), u the float unit, to first order:
    //  - E: rounding S, A and the coefficients to float costs u S + u A + 2u (A + S), since
    //    sum_i |2 g_i o_i z_i| <= A + S; the float sum passes each term through at most n + 3
    //    roundings (a product, the additions), 2 (n + 3) u (A + S) as its terms add to at most
    //    2 (A + S). In all (2n + 9) u (A + S).
    //  - L: each E's error times w (rounded to float: u w E <= 2u w (A + S)), and the sum of
    //    `terms` products passes each through at most terms + 1 roundings of a value at most
    //    2 (A + S): (2n + 11 + 2 terms + 2) u sum_y w_xy (A_y + S_y).
    // A quarter on top covers the second-order terms many times over; the double sums' own
    // error is far below kDoubleErrorScale.
    const int terms = nonzeros > 0 ? (m_dense ? varying : static_cast<int>(most)) : 0;
    m_error_scale = 1.25 * (2.0 * m_n + 2.0 * terms + 13.0) * kFloatUnit + kDoubleErrorScale;
}

// Greedy fours: each takes the lowest unassigned target, then three times the target that keeps
// the four's least weights summed over the first stage highest (the tighter the four's bound,
// the more fours the first stage skips: on CMU 07_05 they skip 58% of their block visits,
// nine in ten of those where all four targets fail their own bounds).
void FastPixelSearch::make_groups() {
    if (!m_dense || m_stage_end.size() < 2) return;
    const int first = m_stage_end.front(), targets = static_cast<int>(m_target_column.size());
    std::vector<bool> taken(static_cast<std::size_t>(targets), false);
    Eigen::VectorXf least(first);
    for (int seed = 0; seed < targets; ++seed) {
        if (taken[seed]) continue;
        std::array<int, 4> group{seed, -1, -1, -1};
        taken[seed] = true;
        least = m_wt.col(seed).head(first);
        for (int member = 1; member < 4; ++member) {
            int best = -1;
            float best_sum = -1.0f;
            for (int t = seed + 1; t < targets; ++t) {
                if (taken[t]) continue;
                const float sum = least.cwiseMin(m_wt.col(t).head(first)).sum();
                if (sum > best_sum) best = t, best_sum = sum;
            }
            if (best < 0) break;
            group[member] = best;
            taken[best] = true;
            least = least.cwiseMin(m_wt.col(best).head(first));
        }
        m_groups.push_back(group);
    }
    while (m_groups.size() % 4 != 0) m_groups.push_back({-1, -1, -1, -1});  // the stage sums fours of fours
    m_group_of.assign(static_cast<std::size_t>(targets), -1);
    for (std::size_t g = 0; g < m_groups.size(); ++g)
        for (int member : m_groups[g])
            if (member >= 0) m_group_of[static_cast<std::size_t>(member)] = static_cast<int>(g);
    m_group_wt.setZero(first, static_cast<Eigen::Index>(m_groups.size()));
    for (std::size_t g = 0; g < m_groups.size(); ++g) {
        if (m_groups[g][0] < 0) continue;
        auto column = m_group_wt.col(static_cast<Eigen::Index>(g));
        column = m_wt.col(m_groups[g][0]).head(first);
        for (int member : m_groups[g])
            if (member >= 0) column = column.cwiseMin(m_wt.col(member).head(first));
    }
}

// Threads: setup.threads (0: the hardware's), at most one per 128 candidates (fewer rows do
// not pay for the hand-over); each takes blocks of a frame one at a time.
void FastPixelSearch::make_scratch() {
    for (const CandidateSegment& seg : m_setup.candidates->segments)
        for (int off = 0; off < seg.length; off += kBlockRows)
            m_blocks.push_back(
                {seg.first_candidate + off, seg.first_row + off, std::min(kBlockRows, seg.length - off)});
    const int wanted = m_setup.threads > 0 ? m_setup.threads : static_cast<int>(std::thread::hardware_concurrency());
    m_pool = std::make_unique<ThreadPool>(std::clamp(std::min(wanted, m_candidates / 128), 1, 64));
    const int varying = static_cast<int>(m_varying.size()), targets = static_cast<int>(m_target_column.size());
    for (int worker = 0; worker < m_pool->size(); ++worker) {
        auto scratch = std::make_unique<ThreadScratch>();
        scratch->E.setZero(kBlockRows, varying);
        scratch->L.setZero(kBlockRows, targets);
        scratch->bound.resize(static_cast<std::size_t>(targets));
        scratch->collect.resize(static_cast<std::size_t>(targets));
        scratch->lowest.resize(static_cast<std::size_t>(targets));
        scratch->lowest_candidate.assign(static_cast<std::size_t>(targets), -1);
        scratch->near.resize(static_cast<std::size_t>(targets));
        scratch->group_live.resize(m_groups.size());
        scratch->group_count.assign(m_groups.size(), 0);
        scratch->group_bound.assign(m_groups.size(), -kInfinity);
        m_scratch.push_back(std::move(scratch));
    }
    m_block_task = [this](int block, int worker) { search_block(*m_scratch[static_cast<std::size_t>(worker)], block); };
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
    ++m_frame;
    m_pool->run(static_cast<int>(m_blocks.size()), m_block_task);
    for (int x = 0; x < m_columns; ++x) merge(x, picks[x]);
    m_stats.rows_total += m_candidates;
    for (const auto& scratch : m_scratch)
        if (scratch->frame == m_frame) m_stats.rows_kept += scratch->rows_kept;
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

int FastPixelSearch::candidate_after(int row) const {
    const std::vector<int>& of_row = m_setup.candidates->of_row;
    if (row < 0 || row + 1 >= static_cast<int>(of_row.size())) return -1;
    return of_row[static_cast<std::size_t>(row + 1)];
}

int FastPixelSearch::verbatim_continuation(int x, int source) const {
    const int next = candidate_after(source);
    const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(x)];
    if (next < 0 || (next >= ex_begin && next < ex_end)) return -1;
    const NeighbourList& neighbours = m_of_varying[static_cast<std::size_t>(x)];
    if (neighbours.size() == m_varying.size())  // every varying channel (dense weights): one test
        return m_shared_copy_end == source ? next : -1;
    for (const auto& [y, w] : neighbours)
        if (m_copy_end[static_cast<std::size_t>(y)] != source) return -1;
    return next;
}

// The lag coefficients 2 g_i o(t-i, y) and output window sums A(y) of this frame, and the
// margins.
void FastPixelSearch::prepare_frame() {
    // Vector sums (A's order does not matter: it enters only the float sums and the margins,
    // both bounded whatever the order); the frame's serial share is what two threads cannot split.
    for (std::size_t j = 0; j < m_varying.size(); ++j) {
        const auto window = m_zout->col(m_varying[j]).segment(m_t - m_n, m_n).array();  // rows t-n .. t-1
        const auto j_index = static_cast<Eigen::Index>(j);
        m_coef_reversed.col(j_index) = (2.0 * m_g_reversed.array() * window).cast<float>();  // lag n first
        m_coef.col(j_index) = m_coef_reversed.col(j_index).reverse();                        // lag 1 first
        m_A(j_index) = (m_g_reversed.array() * window.square()).sum();
    }
    if (!m_varying.empty()) m_margin.noalias() = m_error_scale * (m_w_varying * (m_A + m_window_squares_max));
}

// One block of this frame through the cascade. A thread's scratch that takes no block of a
// frame keeps its last frame's number, and the merge passes it over.
void FastPixelSearch::search_block(ThreadScratch& scratch, int index) {
    if (scratch.frame != m_frame) {
        start_frame(scratch);
        scratch.frame = m_frame;
    }
    const Block& b = m_blocks[static_cast<std::size_t>(index)];
    if (!cascade_block(scratch, b)) return;
    scratch.rows_kept += b.length;
    collect_block(scratch, b);
}

// Each target starts from the probes' upper bound of its best; a settled one keeps no row.
void FastPixelSearch::start_frame(ThreadScratch& scratch) const {
    scratch.rows_kept = 0;
    scratch.searched.clear();
    for (std::size_t xi = 0; xi < m_target_column.size(); ++xi) {
        if (m_settled[xi] < 0) scratch.searched.push_back(static_cast<int>(xi));
        scratch.near[xi].clear();
        scratch.lowest[xi] = kInfinity;
        scratch.lowest_candidate[xi] = -1;
        if (m_settled[xi] >= 0) {
            scratch.bound[xi] = -kInfinity;
            scratch.collect[xi] = -kInfinity;
        } else {
            set_bounds(scratch, xi, m_upper[xi], kInfinity);
        }
    }
    for (std::size_t g = 0; g < m_groups.size(); ++g) {
        scratch.group_count[g] = 0;
        for (int xi : m_groups[g])
            if (xi >= 0 && m_settled[static_cast<std::size_t>(xi)] < 0)
                scratch.group_live[g][scratch.group_count[g]++] = xi;
        refresh_group_bound(scratch, static_cast<int>(g));
    }
}

void FastPixelSearch::refresh_group_bound(ThreadScratch& scratch, int g) const {
    const auto gi = static_cast<std::size_t>(g);
    float bound = -kInfinity;
    for (int i = 0; i < scratch.group_count[gi]; ++i)
        bound = std::max(bound, scratch.bound[static_cast<std::size_t>(scratch.group_live[gi][i])]);
    scratch.group_bound[gi] = bound;
}

// A row whose partial sum exceeds (1 + epsilon) times an upper bound of the best, margins
// included, is no pick of that target: its exact distance is at least the partial sum minus
// the margin. The merge lists the rows up to surely_out of the final lowest fast distance,
// which is at most the lowest so far and at most the upper bound plus a margin.
void FastPixelSearch::set_bounds(ThreadScratch& scratch, std::size_t xi, double upper, float lowest) const {
    const int x = m_target_column[xi];
    const double margin = margin_of(x);
    scratch.bound[xi] = float_above(threshold_of(upper) + 2.0 * margin + 1e-12 * upper);
    scratch.collect[xi] = float_above(surely_out(x, std::min(static_cast<double>(lowest), upper + margin)));
}

// The stages on one block; false as soon as no target can pick any of its rows.
bool FastPixelSearch::cascade_block(ThreadScratch& scratch, const Block& b) const {
    const int stages = static_cast<int>(m_stage_end.size());
    if (m_groups.empty()) scratch.alive = scratch.searched;  // else the first stage by fours lists them
    for (int s = 0; s < stages; ++s) {
        const int first = s == 0 ? 0 : m_stage_end[static_cast<std::size_t>(s - 1)];
        const int last = m_stage_end[static_cast<std::size_t>(s)];
        block_distances(scratch, b, first, last);
        if (s == 0 && !m_groups.empty()) {  // never the last stage (make_groups)
            if (!first_stage_by_groups(scratch, b)) return false;
            continue;
        }
        block_accumulate(scratch, first, last, s == 0);
        if (s == 0 && b.length < kBlockRows)  // lanes past the end stay above every bound
            for (int xi : scratch.alive) scratch.L.col(xi).tail(kBlockRows - b.length).setConstant(kInfinity);
        if (s + 1 < stages && !keep_alive_targets(scratch)) return false;
    }
    return true;
}

// Drops the targets that can pick no row of the block (every row's partial sum above the
// target's bound): the later stages sum only for the others. False when none is left.
bool FastPixelSearch::keep_alive_targets(ThreadScratch& scratch) const {
    std::size_t kept = 0;
    for (int xi : scratch.alive) {
        // No branch on the outcome: which targets stay follows the data, not a pattern.
        scratch.alive[kept] = xi;
        kept += any_at_or_below(scratch.L.col(xi).data(), scratch.bound[static_cast<std::size_t>(xi)]) ? 1 : 0;
    }
    scratch.alive.resize(kept);
    return kept > 0;
}

// The first stage by fours of targets: a four whose least-weight sum is above the highest of
// its targets' bounds on every row is skipped whole. Each least weight is at most its targets'
// weight, and an E below 0 (float rounding of a sum >= 0) is within the margin, so the four's
// sum is at most each target's plus less than a margin, which the bound's second margin covers.
// False when no target is kept.
bool FastPixelSearch::first_stage_by_groups(ThreadScratch& scratch, const Block& b) const {
    const int last = m_stage_end.front(), groups = static_cast<int>(m_groups.size());
    scratch.alive.clear();
    for (int g0 = 0; g0 < groups; g0 += 4) {
        // Four fours' sums side by side: one alone is a chain of dependent multiply-adds.
        Lanes least0 = Lanes::Zero(), least1 = Lanes::Zero(), least2 = Lanes::Zero(), least3 = Lanes::Zero();
        const float* w0 = m_group_wt.col(g0).data();
        const float* w1 = m_group_wt.col(g0 + 1).data();
        const float* w2 = m_group_wt.col(g0 + 2).data();
        const float* w3 = m_group_wt.col(g0 + 3).data();
        for (int j = 0; j < last; ++j) {
            const Lanes e = scratch.E.col(j).array();
            least0 += e * w0[j];
            least1 += e * w1[j];
            least2 += e * w2[j];
            least3 += e * w3[j];
        }
        const Lanes* least[4] = {&least0, &least1, &least2, &least3};
        for (int q = 0; q < 4; ++q) add_alive_of_group(scratch, b, g0 + q, least[q]->data());
    }
    return !scratch.alive.empty();
}

// One four of the first stage, given its least-weight sums (see first_stage_by_groups): its
// targets not settled are summed and kept when some row is at or below their own bound.
void FastPixelSearch::add_alive_of_group(ThreadScratch& scratch, const Block& b, int g, const float* least) const {
    const auto gi = static_cast<std::size_t>(g);
    const int count = scratch.group_count[gi];
    const int* live = scratch.group_live[gi].data();
    if (count == 0) return;
    // Lanes past a short block's end are 0 here: only the block's rows count.
    if ((rows_at_or_below(least, scratch.group_bound[gi]) & row_bits(0, b.length)) == 0) return;
    accumulate_targets(scratch, live, count, 0, m_stage_end.front(), true);
    for (int i = 0; i < count; ++i) {
        float* l = scratch.L.col(live[i]).data();
        if (b.length < kBlockRows) std::fill(l + b.length, l + kBlockRows, kInfinity);
        if (any_at_or_below(l, scratch.bound[static_cast<std::size_t>(live[i])])) scratch.alive.push_back(live[i]);
    }
}

// E(k, y) = S(k, y) + a - sum_i coef_i z(k - i) for one block of candidates (z points at the
// block's first stacked row). Four accumulators over the lags: the chain of n dependent
// multiply-adds would otherwise wait on each one's latency. A short block's other lanes are 0.
static void block_window_distance(const float* z, const float* s, float a, const float* coef, int n, float* e,
                                  int length) {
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
    std::fill(e + length, e + kBlockRows, 0.0f);
}

// E for channel slots [first, last) on one block.
void FastPixelSearch::block_distances(ThreadScratch& scratch, const Block& b, int first, int last) const {
    for (int j = first; j < last; ++j) {
        const float* z = m_zf.col(m_varying[static_cast<std::size_t>(j)]).data() + b.first_row;
        const float* s = m_window_squares.col(j).data() + b.first_candidate;
        block_window_distance(z, s, static_cast<float>(m_A(j)), m_coef.col(j).data(), m_n, scratch.E.col(j).data(),
                              b.length);
    }
}

// L += E(:, first..last) W^T(first..last, :) for the block's alive targets: four per pass, so
// each column of E is loaded once for four multiply-adds; or the neighbour sums.
void FastPixelSearch::block_accumulate(ThreadScratch& scratch, int first, int last, bool first_stage) const {
    const auto start = [&](int xi) { return first_stage ? Lanes(Lanes::Zero()) : Lanes(scratch.L.col(xi).array()); };
    const std::vector<int>& alive = scratch.alive;
    if (!m_dense) {
        for (int xi : alive) {
            Lanes l = start(xi);
            for (const auto& [j, w] : m_slot_weights[static_cast<std::size_t>(xi)])
                if (j >= first && j < last) l += w * scratch.E.col(j).array();
            scratch.L.col(xi) = l;
        }
        return;
    }
    const int count = static_cast<int>(alive.size());
    for (int a = 0; a < count; a += 4)
        accumulate_targets(scratch, alive.data() + a, std::min(4, count - a), first, last, first_stage);
}

// L += E(:, first..last) W^T(first..last, :) for `count` <= 4 targets (dense weights).
void FastPixelSearch::accumulate_targets(ThreadScratch& scratch, const int* targets, int count, int first, int last,
                                         bool first_stage) const {
    const auto start = [&](int xi) { return first_stage ? Lanes(Lanes::Zero()) : Lanes(scratch.L.col(xi).array()); };
    if (count == 4) {
        const int x0 = targets[0], x1 = targets[1], x2 = targets[2], x3 = targets[3];
        Lanes l0 = start(x0), l1 = start(x1), l2 = start(x2), l3 = start(x3);
        const float* w0 = m_wt.col(x0).data();
        const float* w1 = m_wt.col(x1).data();
        const float* w2 = m_wt.col(x2).data();
        const float* w3 = m_wt.col(x3).data();
        for (int j = first; j < last; ++j) {
            const Lanes e = scratch.E.col(j).array();
            l0 += e * w0[j];
            l1 += e * w1[j];
            l2 += e * w2[j];
            l3 += e * w3[j];
        }
        scratch.L.col(x0) = l0;
        scratch.L.col(x1) = l1;
        scratch.L.col(x2) = l2;
        scratch.L.col(x3) = l3;
        return;
    }
    for (int a = 0; a < count; ++a) {
        const int xi = targets[a];
        Lanes l = start(xi);
        const float* w = m_wt.col(xi).data();
        for (int j = first; j < last; ++j) l += scratch.E.col(j).array() * w[j];
        scratch.L.col(xi) = l;
    }
}

// Per target alive to the end (the others can pick no row of the block): the block's allowed
// rows into the lowest so far and the near list; a new lowest tightens the target's bounds
// for the blocks after.
void FastPixelSearch::collect_block(ThreadScratch& scratch, const Block& b) const {
    for (const int target : scratch.alive) {
        const auto xi = static_cast<std::size_t>(target);
        const auto [ex_begin, ex_end] = (*m_excluded)[static_cast<std::size_t>(m_target_column[xi])];
        const float* d = scratch.L.col(static_cast<Eigen::Index>(xi)).data();
        const std::uint32_t allowed =
            row_bits(0, b.length) & ~row_bits(ex_begin - b.first_candidate, ex_end - b.first_candidate);
        // A row above `collect` is no pick, and not the lowest in the end (which is below it).
        std::uint32_t near = rows_at_or_below(d, scratch.collect[xi]) & allowed;
        if (near == 0) continue;  // the common case
        const float before = scratch.lowest[xi];
        for (; near != 0; near &= near - 1) {
            const int i = std::countr_zero(near);
            const int k = b.first_candidate + i;
            if (d[i] < scratch.lowest[xi]) {
                scratch.lowest[xi] = d[i];
                scratch.lowest_candidate[xi] = k;
            }
            scratch.near[xi].emplace_back(k, d[i]);
        }
        if (scratch.lowest[xi] < before) {
            const float lowest = scratch.lowest[xi];
            const double upper = std::min(m_upper[xi], static_cast<double>(lowest) + margin_of(m_target_column[xi]));
            set_bounds(scratch, xi, upper, lowest);
            if (!m_groups.empty()) refresh_group_bound(scratch, m_group_of[xi]);
        }
    }
}

// Upper bounds of every target's best before the parts run: the fast distances (E and one
// small matrix product, the same float arithmetic as the cascade) at the candidates that
// continue what each channel copied last frame, which are usually close to the best. The
// exact best is at most a probe's fast distance plus the margin.
void FastPixelSearch::probe_upper_bounds(const std::vector<int>& sources) {
    m_probe.clear();
    const auto add_after_row = [&](int row) {
        const int next = candidate_after(row);
        if (next >= 0 && m_probe.size() < static_cast<std::size_t>(kMaxProbeRows) &&
            std::find(m_probe.begin(), m_probe.end(), next) == m_probe.end())
            m_probe.push_back(next);
    };
    for (int x : m_target_column) add_after_row(sources[static_cast<std::size_t>(x)]);
    // Each scratch's best rows of the last frame, advanced: a good row in every scratch, also when
    // the channels' own continuations ran off the end of a clip.
    for (const auto& scratch : m_scratch)
        for (int k : scratch->lowest_candidate)
            if (k >= 0) add_after_row(m_setup.candidates->row[static_cast<std::size_t>(k)]);
    const int targets = static_cast<int>(m_target_column.size()), probes = static_cast<int>(m_probe.size());
    m_upper.assign(static_cast<std::size_t>(targets), std::numeric_limits<double>::infinity());
    if (probes == 0) return;
    const int varying = static_cast<int>(m_varying.size());
    m_probe_E.resize(probes, varying);
    for (int j = 0; j < varying; ++j) {
        const float* z = m_zf.col(m_varying[static_cast<std::size_t>(j)]).data();
        const auto coef = m_coef_reversed.col(j);
        for (int p = 0; p < probes; ++p) {
            const int k = m_probe[static_cast<std::size_t>(p)];
            const int row = m_setup.candidates->row[static_cast<std::size_t>(k)];
            m_probe_E(p, j) = m_window_squares(k, j) + static_cast<float>(m_A(j)) -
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
    for (const auto& scratch : m_scratch)
        if (scratch->frame == m_frame) lowest_f = std::min(lowest_f, scratch->lowest[xi]);
    const double lowest = lowest_f, margin = margin_of(x);
    const double slack = margin + 1e-12 * std::abs(lowest);
    const double surely_in = threshold_of(lowest - slack) - slack, out = surely_out(x, lowest);
    m_near.clear();
    for (const auto& scratch : m_scratch)
        if (scratch->frame == m_frame)
            for (const auto& kd : scratch->near[xi])
                if (kd.second <= out) m_near.push_back(kd);
    // The threads took blocks in no fixed order; the picks go out increasing.
    if (m_scratch.size() > 1) std::sort(m_near.begin(), m_near.end());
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
// k (every difference is 0). The other channel distances are cached per frame; the missing
// ones are computed four at a time.
double FastPixelSearch::exact_distance(int x, int k) {
    const int row = m_setup.candidates->row[static_cast<std::size_t>(k)];
    if (m_shared_copy_end >= 0 && m_shared_copy_end == row - 1) return 0.0;  // every varying window copied
    m_missing.clear();
    for (const auto& [y, w] : m_of_varying[x])
        if (m_copy_end[static_cast<std::size_t>(y)] != row - 1 && m_stamp(y, k) != m_t) m_missing.push_back(y);
    fill_cache(k, row);
    double sum = 0.0;
    for (const auto& [y, w] : m_of_varying[x])
        if (m_copy_end[static_cast<std::size_t>(y)] != row - 1)
            sum = std::fma(w, m_cache(y, k), sum);  // as the reference sums
    return sum;
}

void FastPixelSearch::fill_cache(int k, int row) {
    const Eigen::MatrixXd& z = m_setup.inputs->z;
    const std::size_t count = m_missing.size();
    double d[4];
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
        channel_window_distances<4>(*m_zout, m_t, z, row, m_missing.data() + i, m_setup.lag_weights, d);
        for (int c = 0; c < 4; ++c) m_cache(m_missing[i + c], k) = d[c];
    }
    for (; i < count; ++i)
        m_cache(m_missing[i], k) = channel_window_distance(*m_zout, m_t, z, row, m_missing[i], m_setup.lag_weights);
    for (int y : m_missing) m_stamp(y, k) = m_t;
}

}  // namespace motex::pixel_detail
