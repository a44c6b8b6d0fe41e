#pragma once
// The pixel method's fast search (core/synth/pixel.h): for every channel x of one output
// frame, the candidates whose exact distance D_x is within (1 + epsilon) of the best, the
// same set the brute-force scan of the definition finds, without computing most distances.
// It sums the channels' window distances in float, in stages of decreasing weight over blocks
// of 16 candidate rows, and drops a block (or a channel) as soon as its partial sum exceeds a
// bound of the best; the float error is bounded per channel and the candidates the bound
// cannot place are rescored with the definition's double sums, so the picks are exact. The
// blocks of a frame may go to several threads (core/thread_pool.h); the output is the same
// for any count.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "core/eigen.h"
#include "core/synth/candidates.h"

namespace motex {
class ThreadPool;
}  // namespace motex

namespace motex::pixel_detail {

// Channel y's Gaussian-weighted distance between the output window before frame t and the
// input window before stacked row `row`: the definition's double sum, one code for the
// reference and the fast path so both see the same doubles. Every multiply-add is an explicit
// fma: GCC contracts a * b + c into one even under -std=c++20, and whether it does may differ
// between two places the same source is inlined into, which would break "the same doubles".
template <int Count>
inline void channel_window_distances(const Eigen::MatrixXd& zout, int t, const Eigen::MatrixXd& z, int row,
                                     const int* ys, const Eigen::VectorXd& g, double* out) {
    // Several channels' sums side by side (each in its own order) overlap their chains of
    // dependent additions; the operations per channel are those of one alone.
    double sum[Count] = {};
    for (int i = 1; i <= static_cast<int>(g.size()); ++i)
        for (int c = 0; c < Count; ++c) {
            const double d = zout(t - i, ys[c]) - z(row - i, ys[c]);
            sum[c] = std::fma(g[i - 1], d * d, sum[c]);
        }
    for (int c = 0; c < Count; ++c) out[c] = sum[c];
}

inline double channel_window_distance(const Eigen::MatrixXd& zout, int t, const Eigen::MatrixXd& z, int row, int y,
                                      const Eigen::VectorXd& g) {
    double out = 0.0;
    channel_window_distances<1>(zout, t, z, row, &y, g, &out);
    return out;
}

// A channel's neighbours: (y, w_xy > 0), y increasing.
using NeighbourList = std::vector<std::pair<int, double>>;

struct SearchSetup {
    const StackedInputs* inputs = nullptr;
    const Candidates* candidates = nullptr;
    const std::vector<NeighbourList>* neighbours = nullptr;  // per column
    Eigen::VectorXd lag_weights;                             // g_1..g_n
    double epsilon = 0.1;
    int threads = 1;  // 0: the hardware's
};

struct SearchStats {
    long long samples = 0;     // channel choices made
    long long undecided = 0;   // of them, those the float bound could not settle alone
    long long rescored = 0;    // exact distances computed for the choices
    long long rows_kept = 0;   // candidate rows that reached the last stage, summed over frames
    long long rows_total = 0;  // candidate rows, summed over frames
    long long settled = 0;     // choices settled by a verbatim continuation, without a search
};

class FastPixelSearch {
public:
    explicit FastPixelSearch(SearchSetup setup);
    ~FastPixelSearch();
    FastPixelSearch(const FastPixelSearch&) = delete;
    FastPixelSearch& operator=(const FastPixelSearch&) = delete;

    // picks[x] = the candidates k (increasing) not in excluded[x] = [begin, end) with
    // D_x(k) <= (1 + epsilon) min D_x, the distances taken at output frame t from the rows of
    // `zout` before t (scaled like the inputs' z). sources[x] is the stacked row column x
    // copied at t - 1 (-1: none) and runs[x] how many consecutive input frames it has copied
    // up to there: they only speed the search up. picks[x] is left empty for a channel that
    // ties_everywhere(). When x's continuation (the candidate after sources[x]) is allowed and
    // at distance exactly 0 (every neighbour window a verbatim copy of the window before it),
    // picks[x] is that one candidate: it is a pick and the choice takes a pick that continues
    // (core/synth/sample_search.h), so the others are not listed.
    void find_picks(const Eigen::MatrixXd& zout, int t, const std::vector<std::pair<int, int>>& excluded,
                    const std::vector<int>& sources, const std::vector<int>& runs,
                    std::vector<std::vector<int>>& picks);

    // True for a channel whose neighbours are all constant: every distance is exactly 0, so
    // every allowed candidate is a pick.
    bool ties_everywhere(int x) const { return m_target[static_cast<std::size_t>(x)] < 0; }

    const SearchStats& stats() const { return m_stats; }

private:
    struct Block;
    struct ThreadScratch;

    void order_channels();
    void precompute_window_squares();
    void make_weights();
    void make_groups();
    void make_scratch();
    bool settle_verbatim_continuations(const std::vector<int>& sources);
    // The candidate at stacked row `row` + 1 (-1: none, or no row given): what continues a copy.
    int candidate_after(int row) const;
    int verbatim_continuation(int x, int source) const;
    void prepare_frame();
    void search_block(ThreadScratch& scratch, int index);
    void start_frame(ThreadScratch& scratch) const;
    void set_bounds(ThreadScratch& scratch, std::size_t xi, double upper, float lowest) const;
    bool cascade_block(ThreadScratch& scratch, const Block& b) const;
    bool first_stage_by_groups(ThreadScratch& scratch, const Block& b) const;
    void add_alive_of_group(ThreadScratch& scratch, const Block& b, int g, const float* least) const;
    void refresh_group_bound(ThreadScratch& scratch, int g) const;
    void accumulate_targets(ThreadScratch& scratch, const int* targets, int count, int first, int last,
                            bool first_stage) const;
    void block_distances(ThreadScratch& scratch, const Block& b, int first, int last) const;
    void block_accumulate(ThreadScratch& scratch, int first, int last, bool first_stage) const;
    bool keep_alive_targets(ThreadScratch& scratch) const;
    void collect_block(ThreadScratch& scratch, const Block& b) const;
    void probe_upper_bounds(const std::vector<int>& sources);
    void merge(int x, std::vector<int>& picks);
    double exact_distance(int x, int k);
    void fill_cache(int k, int row);
    double threshold_of(double best) const { return (1.0 + m_setup.epsilon) * best; }
    // A fast distance above this is surely no pick of x when `lowest` is the lowest one.
    double surely_out(int x, double lowest) const {
        const double slack = margin_of(x) + 1e-12 * std::abs(lowest);
        return threshold_of(lowest + slack) + slack;
    }
    // |fast - exact| <= this for channel x this frame (make_weights derives the bound).
    double margin_of(int x) const { return m_margin(x) + 1e-300; }

    SearchSetup m_setup;
    int m_n = 0, m_columns = 0, m_candidates = 0;
    std::vector<int> m_varying;               // channels that vary over the inputs, cascade order
    std::vector<int> m_slot;                  // column -> index in m_varying, or -1
    std::vector<int> m_target;                // column -> target index (column of L), or -1
    std::vector<int> m_target_column;         // target index -> column
    std::vector<NeighbourList> m_of_varying;  // neighbours without the constant channels
    std::vector<std::vector<std::pair<int, float>>> m_slot_weights;  // per target: (slot, w) of its neighbours
    std::vector<int> m_stage_end;  // cascade: the channel slots summed by each stage end here
    bool m_dense = true;
    // Dense weights: the targets in fours of similar weights, and per four the least weight of
    // its targets on each first-stage channel. A four's sum with those is at most each of its
    // targets' sums: above the highest of their bounds, the stage skips all four.
    std::vector<std::array<int, 4>> m_groups;  // target indices, -1 past the last
    Eigen::MatrixXf m_group_wt;                // first-stage channel slots x groups
    std::vector<int> m_group_of;               // target index -> its four
    // m_window_squares: the inputs' Gaussian-weighted window sums of squares S(k, y), candidates x slots.
    Eigen::MatrixXf m_zf, m_window_squares, m_wt, m_coef, m_coef_reversed, m_probe_E, m_probe_L;
    std::vector<int> m_probe;     // this frame's probed candidates
    std::vector<double> m_upper;  // per target: an upper bound of the exact best
    std::vector<int> m_settled;   // per target: its verbatim continuation this frame, or -1
    std::vector<int> m_copy_end;  // per column: r when its window is rows r-n+1..r verbatim, else -1
    int m_shared_copy_end = -1;   // r when every varying channel's is r, else -1
    Eigen::MatrixXd m_w_varying;
    Eigen::MatrixXd m_cache;  // columns x candidates: this frame's exact channel distances
    Eigen::MatrixXi m_stamp;  // columns x candidates: the frame each was computed for
    Eigen::VectorXd m_window_squares_max, m_A, m_margin;
    Eigen::VectorXd m_g_reversed;  // g_n .. g_1, in the order of the output rows t-n .. t-1
    double m_error_scale = 0.0;
    std::vector<Block> m_blocks;                            // the candidates in blocks of up to 16 rows, increasing
    std::uint32_t m_frame = 0;                              // frames searched so far
    std::vector<std::unique_ptr<ThreadScratch>> m_scratch;  // per worker of m_pool; 0 is the caller's
    std::function<void(int, int)> m_block_task;             // search_block on (block, worker)
    std::unique_ptr<ThreadPool> m_pool;                     // after the scratch it writes: its threads stop first

    // this frame
    const Eigen::MatrixXd* m_zout = nullptr;
    const std::vector<std::pair<int, int>>* m_excluded = nullptr;
    int m_t = 0;
    std::vector<std::pair<int, float>> m_near;
    std::vector<double> m_near_exact;
    std::vector<int> m_missing;  // exact_distance: the channels not cached yet
    SearchStats m_stats;
};

}  // namespace motex::pixel_detail
