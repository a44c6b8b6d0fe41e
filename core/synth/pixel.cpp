#include "core/synth/pixel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>

#include "core/analysis/correlation.h"

namespace motex {

namespace {

constexpr int kMaxNeighborhood = 1000;
constexpr int kMaxFrames = 10'000'000;
// Bound on the fast path's rounding error relative to the magnitude of the terms it sums
// (about 1e-14 for n + columns + 10 operations in double); 1e-9 leaves a wide safety factor.
constexpr double kFastErrorScale = 1e-9;

// Uniform index in [0, count) from 53 random bits: the same on every standard library.
std::size_t draw_index(std::mt19937_64& rng, std::size_t count) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::min(count - 1, static_cast<std::size_t>(u * static_cast<double>(count)));
}

std::string check_params(const std::vector<Texture>& inputs, const PixelParams& p) {
    if (inputs.empty()) return "expected at least one input texture";
    if (p.frames < 1 || p.frames > kMaxFrames) return "expected an output length in [1, 10000000] frames";
    if (p.neighborhood < 1 || p.neighborhood > kMaxNeighborhood) return "expected a neighborhood in [1, 1000] frames";
    if (!(p.epsilon >= 0.0) || !std::isfinite(p.epsilon)) return "expected epsilon >= 0";
    if (p.top_k < 0) return "expected top_k >= 0";
    if (p.physical_radius < 0) return "expected physical_radius >= 0";
    if (p.max_run < 0) return "expected max_run >= 0";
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
    long long nonzeros = 0;
};

Neighbours make_neighbours(const Eigen::MatrixXd& weights) {
    Neighbours nb;
    nb.weights = weights;
    nb.of.resize(static_cast<std::size_t>(weights.rows()));
    for (Eigen::Index x = 0; x < weights.rows(); ++x)
        for (Eigen::Index y = 0; y < weights.cols(); ++y)
            if (weights(x, y) > 0.0) {
                nb.of[x].emplace_back(static_cast<int>(y), weights(x, y));
                ++nb.nonzeros;
            }
    return nb;
}

Eigen::MatrixXd physical_weights(int columns, int radius) {
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(columns, columns);
    for (int x = 0; x < columns; ++x)
        for (int y = std::max(0, x - radius); y <= std::min(columns - 1, x + radius); ++y) w(x, y) = 1.0;
    return w;
}

// The synthesis state shared by the fast path and the brute-force reference. Both make their
// choices through choose(), from distances computed by exact_distance(): the reference for
// every candidate, the fast path only for those its bound cannot rule out. So the two give the
// same output bit for bit.
class PixelSynthesizer {
public:
    PixelSynthesizer(const std::vector<Texture>& inputs, const PixelParams& params)
        : m_inputs(inputs),
          m_p(params),
          m_n(params.neighborhood),
          m_columns(inputs.front().column_count()),
          m_rng(params.seed) {}

    MethodOutput run() {
        stack_inputs();
        make_weights();
        list_candidates();
        m_g = gaussian_lag_weights(m_n);
        m_max_run =
            m_p.max_run > 0 ? m_p.max_run : std::max(1, static_cast<int>(std::lround(0.5 * m_inputs.front().fps)));
        m_out.values.resize(m_p.frames, m_columns);
        m_out.provenance.resize(m_p.frames, m_columns);
        m_zout.resize(m_p.frames, m_columns);
        m_source.assign(static_cast<std::size_t>(m_columns), -1);
        m_run.assign(static_cast<std::size_t>(m_columns), 0);
        place_seed_block();
        if (!m_p.reference) prepare_fast_path();
        for (int t = m_n; t < m_p.frames; ++t) {
            m_t = t;
            if (m_p.reference)
                reference_frame();
            else
                fast_frame();
        }
        describe();
        return std::move(m_out);
    }

private:
    // --- set-up -------------------------------------------------------------------------------
    void stack_inputs() {
        int rows = 0;
        for (const Texture& t : m_inputs) {
            m_clip_offset.push_back(rows);
            rows += t.frame_count();
        }
        m_raw.resize(rows, m_columns);
        m_row_clip.resize(static_cast<std::size_t>(rows));
        for (std::size_t c = 0; c < m_inputs.size(); ++c) {
            const Texture& t = m_inputs[c];
            m_raw.middleRows(m_clip_offset[c], t.frame_count()) = t.values;
            std::fill_n(m_row_clip.begin() + m_clip_offset[c], t.frame_count(), static_cast<int>(c));
        }
        // Unit standard deviation per column (constant columns stay as they are: distance 0).
        m_mean = m_raw.colwise().mean();
        m_scale.resize(m_columns);
        m_z.resize(rows, m_columns);
        for (int y = 0; y < m_columns; ++y) {
            const double var = rows > 1 ? (m_raw.col(y).array() - m_mean(y)).square().sum() / (rows - 1) : 0.0;
            m_scale(y) = var > 1e-24 ? 1.0 / std::sqrt(var) : 1.0;
            m_z.col(y) = (m_raw.col(y).array() - m_mean(y)) * m_scale(y);
        }
    }

    void make_weights() {
        if (m_p.weighting == Weighting::Physical) {
            m_nb = make_neighbours(physical_weights(m_columns, m_p.physical_radius));
            return;
        }
        m_rho = pearson_correlation(m_z);
        m_nb = make_neighbours(keep_top_k(m_rho.cwiseAbs(), m_p.top_k));
    }

    // Candidate k is input row m_cand_row[k]: a frame with n frames before it in its clip.
    void list_candidates() {
        for (std::size_t c = 0; c < m_inputs.size(); ++c) {
            const int frames = m_inputs[c].frame_count();
            if (frames <= m_n) continue;
            Segment s;
            s.first_candidate = static_cast<int>(m_cand_row.size());
            s.first_row = m_clip_offset[c] + m_n;
            s.length = frames - m_n;
            s.clip = static_cast<int>(c);
            m_segments.push_back(s);
            for (int f = m_n; f < frames; ++f) m_cand_row.push_back(m_clip_offset[c] + f);
        }
    }

    void place_seed_block() {
        // Every start where n consecutive frames fit in one clip is equally likely.
        std::vector<int> starts;
        for (std::size_t c = 0; c < m_inputs.size(); ++c)
            for (int f = 0; f + m_n <= m_inputs[c].frame_count(); ++f) starts.push_back(m_clip_offset[c] + f);
        const int start = starts[draw_index(m_rng, starts.size())];
        const int block = std::min(m_n, m_p.frames);
        for (int t = 0; t < block; ++t)
            for (int x = 0; x < m_columns; ++x) copy_sample(t, x, start + t);
        std::fill(m_run.begin(), m_run.end(), block);
        std::fill(m_source.begin(), m_source.end(), start + block - 1);
        m_seed_start = start;
    }

    void copy_sample(int t, int x, int row) {
        m_out.values(t, x) = m_raw(row, x);
        m_zout(t, x) = m_z(row, x);
        m_out.provenance.clip(t, x) = m_row_clip[row];
        m_out.provenance.frame(t, x) = row - m_clip_offset[m_row_clip[row]];
    }

    // --- the choice, shared by both paths -----------------------------------------------------

    // Candidates [begin, end) that channel x may not take now: those within n frames of its
    // continuation once it has copied max_run consecutive frames. Empty range otherwise.
    std::pair<int, int> excluded_range(int x) const {
        if (m_run[x] < m_max_run || m_source[x] < 0) return {0, 0};
        const int continuation = m_source[x] + 1;
        const int clip = m_row_clip[m_source[x]];
        for (const Segment& s : m_segments) {
            if (s.clip != clip) continue;
            const int lo = std::max(s.first_row, continuation - m_n + 1);
            const int hi = std::min(s.first_row + s.length, continuation + m_n);
            if (lo >= hi) return {0, 0};
            const int begin = s.first_candidate + (lo - s.first_row);
            const int end = s.first_candidate + (hi - s.first_row);
            if (end - begin >= static_cast<int>(m_cand_row.size())) return {0, 0};  // nothing else to take
            return {begin, end};
        }
        return {0, 0};
    }

    // The Gaussian-weighted window distance of channel y alone (plain scan of the definition).
    __attribute__((noinline)) double channel_distance(int y, int k) const {
        const int row = m_cand_row[k];
        double sum = 0.0;
        for (int i = 1; i <= m_n; ++i) {
            const double d = m_zout(m_t - i, y) - m_z(row - i, y);
            sum += m_g[i - 1] * (d * d);
        }
        return sum;
    }

    double cached_channel_distance(int y, int k) {
        if (m_stamp(k, y) != m_t) {
            m_stamp(k, y) = m_t;
            m_cache(k, y) = channel_distance(y, k);
        }
        return m_cache(k, y);
    }

    // D_x for candidate k, summed over x's neighbours in increasing y.
    __attribute__((noinline)) double exact_distance(int x, int k, bool use_cache) {
        double sum = 0.0;
        for (const auto& [y, w] : m_nb.of[x])
            sum += w * (use_cache ? cached_channel_distance(y, k) : channel_distance(y, k));
        return sum;
    }

    double threshold_of(double best) const { return (1.0 + m_p.epsilon) * best; }

    // Draws one of `picks` (candidates within the threshold, increasing) and copies it.
    void choose(int x, const std::vector<int>& picks) {
        const int k = picks[draw_index(m_rng, picks.size())];
        const int row = m_cand_row[k];
        const bool continues = m_source[x] >= 0 && row == m_source[x] + 1 && m_row_clip[row] == m_row_clip[m_source[x]];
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

    void begin_frame() { m_pending.assign(static_cast<std::size_t>(m_columns), -1); }

    // --- reference: every candidate, the definition as written ------------------------------
    void reference_frame() {
        begin_frame();
        const int candidates = static_cast<int>(m_cand_row.size());
        for (int x = 0; x < m_columns; ++x) {
            const auto [ex_begin, ex_end] = excluded_range(x);
            m_scored.clear();
            for (int k = 0; k < candidates; ++k) {
                if (k >= ex_begin && k < ex_end) continue;
                m_scored.emplace_back(k, exact_distance(x, k, false));
            }
            double best = m_scored.front().second;
            for (const auto& sc : m_scored) best = std::min(best, sc.second);
            const double threshold = threshold_of(best);
            m_picks.clear();
            for (const auto& sc : m_scored)
                if (sc.second <= threshold) m_picks.push_back(sc.first);
            choose(x, m_picks);
        }
        commit_frame();
    }

    // --- fast path ----------------------------------------------------------------------------
    // Per frame: the windowed distance of every channel to every candidate at once,
    //   E(k, y) = S(k, y) - 2 C(k, y) + A(y),
    // with S the input's Gaussian-weighted sums of squares (precomputed), A the output
    // window's, and C the cross term (n shifted column sums); then D = E W^T (one matrix
    // product, or sparse sums for physical and top-k weights). D is exact up to rounding; the
    // few candidates it cannot rule out are rescored with exact_distance(), so the choice is
    // the reference's.
    void prepare_fast_path() {
        const int candidates = static_cast<int>(m_cand_row.size());
        m_S.setZero(candidates, m_columns);
        for (const Segment& s : m_segments)
            for (int i = 1; i <= m_n; ++i)
                m_S.middleRows(s.first_candidate, s.length) +=
                    m_g[i - 1] * m_z.middleRows(s.first_row - i, s.length).array().square().matrix();
        m_S_max = m_S.colwise().maxCoeff();
        m_E.resize(candidates, m_columns);
        m_D.resize(candidates, m_columns);
        m_cache.resize(candidates, m_columns);
        m_stamp.setConstant(candidates, m_columns, -1);
        m_wt = m_nb.weights.transpose();
        m_dense = m_nb.nonzeros * 4 > static_cast<long long>(m_columns) * m_columns;
        m_A.resize(m_columns);
        m_margin.resize(m_columns);
    }

    void window_distances() {
        m_E = m_S;
        for (int y = 0; y < m_columns; ++y) {
            double a = 0.0;
            for (int i = 1; i <= m_n; ++i) a += m_g[i - 1] * m_zout(m_t - i, y) * m_zout(m_t - i, y);
            m_A(y) = a;
            for (const Segment& s : m_segments) {
                auto e = m_E.col(y).segment(s.first_candidate, s.length);
                for (int i = 1; i <= m_n; ++i)
                    e.noalias() -=
                        (2.0 * m_g[i - 1] * m_zout(m_t - i, y)) * m_z.col(y).segment(s.first_row - i, s.length);
                e.array() += a;
            }
        }
        if (m_dense) {
            m_D.noalias() = m_E * m_wt;
        } else {
            for (int x = 0; x < m_columns; ++x) {
                m_D.col(x).setZero();
                for (const auto& [y, w] : m_nb.of[x]) m_D.col(x) += w * m_E.col(y);
            }
        }
        // Each E(k, y) is a sum of ~n + 3 terms bounded by A(y) + S(k, y); D adds columns more.
        m_margin.noalias() = kFastErrorScale * (m_nb.weights * (m_A + m_S_max.transpose()));
    }

    void fast_frame() {
        begin_frame();
        window_distances();
        const int candidates = static_cast<int>(m_cand_row.size());
        for (int x = 0; x < m_columns; ++x) {
            const auto [ex_begin, ex_end] = excluded_range(x);
            const double* d = m_D.col(x).data();
            double lowest = std::numeric_limits<double>::infinity();
            for (int k = 0; k < candidates; ++k)
                if ((k < ex_begin || k >= ex_end) && d[k] < lowest) lowest = d[k];
            // |fast - exact| <= margin for every candidate (see the class comment). The exact
            // minimum lies among the candidates within 2 margins of the fast one; then only the
            // candidates within a margin of the threshold need their exact distance.
            const double margin = 2.0 * m_margin(x) + 1e-300;
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < candidates; ++k) {
                if ((k >= ex_begin && k < ex_end) || d[k] > lowest + 2.0 * margin) continue;
                best = std::min(best, exact_distance(x, k, true));
                ++m_rescored;
            }
            const double threshold = threshold_of(best);
            m_picks.clear();
            for (int k = 0; k < candidates; ++k) {
                if ((k >= ex_begin && k < ex_end) || d[k] > threshold + margin) continue;
                if (d[k] < threshold - margin) {
                    m_picks.push_back(k);
                    continue;
                }
                ++m_rescored;
                if (exact_distance(x, k, true) <= threshold) m_picks.push_back(k);
            }
            choose(x, m_picks);
        }
        commit_frame();
    }

    void describe() {
        const int clip = m_row_clip[m_seed_start];
        m_out.notes.push_back(
            "pixel: n=" + std::to_string(m_n) + ", " +
            (m_p.weighting == Weighting::Physical
                 ? "physical radius " + std::to_string(m_p.physical_radius)
                 : "correlation" + (m_p.top_k > 0 ? " top " + std::to_string(m_p.top_k) : std::string())) +
            ", epsilon " + std::to_string(m_p.epsilon) + ", max run " + std::to_string(m_max_run) + " frames" +
            (m_p.reference ? ", brute-force reference" : ""));
        m_out.notes.push_back("seed block: clip " + std::to_string(clip) + " frame " +
                              std::to_string(m_seed_start - m_clip_offset[clip]));
        if (!m_p.reference && m_p.frames > m_n)
            m_out.notes.push_back("rescored per sample: " + std::to_string(static_cast<double>(m_rescored) /
                                                                           (double(m_p.frames - m_n) * m_columns)));
    }

    struct Segment {
        int first_candidate = 0, first_row = 0, length = 0, clip = 0;
    };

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

    std::vector<int> m_clip_offset, m_row_clip, m_cand_row;
    std::vector<Segment> m_segments;
    Eigen::MatrixXd m_raw, m_z, m_zout, m_rho;  // rows x columns
    Eigen::RowVectorXd m_mean;
    Eigen::VectorXd m_scale, m_g;
    Neighbours m_nb;
    MethodOutput m_out;
    std::vector<int> m_source, m_run, m_pending, m_picks;
    std::vector<std::pair<int, double>> m_scored;

    // fast path
    Eigen::MatrixXd m_S, m_E, m_D, m_cache, m_wt;
    Eigen::MatrixXi m_stamp;
    Eigen::RowVectorXd m_S_max;
    Eigen::VectorXd m_A, m_margin;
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
