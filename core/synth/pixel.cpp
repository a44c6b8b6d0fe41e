#include "core/synth/pixel.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <utility>

#include "core/analysis/correlation.h"
#include "core/synth/pixel_search.h"
#include "core/synth/sample_search.h"

namespace motex {

namespace {

using pixel_detail::NeighbourList;

SampleSearchParams search_params(const PixelParams& p) {
    return SampleSearchParams{p.frames, p.neighborhood, p.epsilon, p.max_run, p.seed, p.transition};
}

Status check_params(const std::vector<Texture>& inputs, const PixelParams& p) {
    if (Status checked = check_search_params(search_params(p), p.top_k, p.physical_radius); !checked) return checked;
    if (p.threads < 0) return engine_error("expected threads >= 0");
    if (Status checked = check_search_inputs(inputs, p.neighborhood); !checked) return checked;
    const int columns = inputs.front().column_count();
    if (columns == 0) return engine_error("expected a texture with columns");
    for (std::size_t c = 0; c < inputs.size(); ++c)
        if (inputs[c].column_count() != columns)
            return engine_error("expected every input to have " + std::to_string(columns) + " columns, input " +
                                std::to_string(c + 1) + " has " + std::to_string(inputs[c].column_count()));
    return Ok{};
}

// Every channel is a unit of its own.
std::vector<std::vector<int>> one_unit_per_column(int columns) {
    std::vector<std::vector<int>> units(static_cast<std::size_t>(columns));
    for (int x = 0; x < columns; ++x) units[x] = {x};
    return units;
}

// Column weights w_xy of the neighbourhood, as a dense matrix and per-row lists.
struct Neighbours {
    Eigen::MatrixXd weights;        // columns x columns
    std::vector<NeighbourList> of;  // of[x]: (y, w_xy > 0), y increasing
};

Neighbours make_neighbours(const Eigen::MatrixXd& weights) {
    Neighbours neighbours;
    neighbours.weights = weights;
    neighbours.of.resize(static_cast<std::size_t>(weights.rows()));
    for (Eigen::Index x = 0; x < weights.rows(); ++x)
        for (Eigen::Index y = 0; y < weights.cols(); ++y)
            if (weights(x, y) > 0.0) neighbours.of[x].emplace_back(static_cast<int>(y), weights(x, y));
    return neighbours;
}

Eigen::MatrixXd physical_weights(int columns, int radius) {
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(columns, columns);
    for (int x = 0; x < columns; ++x)
        for (int y = std::max(0, x - radius); y <= std::min(columns - 1, x + radius); ++y) w(x, y) = 1.0;
    return w;
}

// The pixel distance D_x, by the fast path or the brute-force scan. Both give the shared
// search picks made from distances computed by the definition's double sums (the brute-force
// scan for every candidate, the fast path only for those its bound cannot rule out), so the
// two give the same output bit for bit.
class PixelDistance final : public SampleDistance {
public:
    PixelDistance(const SampleSearch& search, const PixelParams& params)
        : m_in(search.inputs()),
          m_candidates(search.candidates()),
          m_params(params),
          m_lag_weights(gaussian_lag_weights(params.neighborhood)),
          m_neighbours(make_neighbours(column_weights())),
          m_max_run(search.run_limit()) {
        m_zout.resize(params.frames, m_in.z.cols());
        if (!params.brute_force) make_fast_search();
    }

    void find_picks(const SearchFrame& frame, FramePicks& picks) override {
        if (m_params.brute_force) return brute_force_picks(frame, picks);
        m_fast->find_picks(m_zout, frame.t, frame.banned, frame.sources, frame.runs, picks.of);
        for (std::size_t x = 0; x < picks.of.size(); ++x)
            if (m_fast->ties_everywhere(static_cast<int>(x))) picks.every_allowed[x] = true;
    }

    void copy_seed_frame(TextureMatrix& values, int t, int row) override {
        for (int x = 0; x < values.cols(); ++x) write_sample(values, t, x, row);
    }

    void write_sample(TextureMatrix& values, int t, int x, int row) override {
        values(t, x) = m_in.raw(row, x);
        m_zout(t, x) = m_in.z(row, x);
    }

    void sample_moved(const TextureMatrix& values, int t, int x) override {
        m_zout(t, x) = (values(t, x) - m_in.mean(x)) * m_in.scale(x);
    }

    void describe(std::vector<std::string>& notes) const {
        const PixelParams& p = m_params;
        notes.push_back("pixel: n=" + std::to_string(p.neighborhood) + ", " +
                        (p.weighting == Weighting::Physical
                             ? "physical radius " + std::to_string(p.physical_radius)
                             : "correlation" + (p.top_k > 0 ? " top " + std::to_string(p.top_k) : std::string())) +
                        ", epsilon " + std::to_string(p.epsilon) + ", max run " + std::to_string(m_max_run) +
                        " frames" + (p.brute_force ? ", brute-force scan" : ""));
        if (!m_fast || m_fast->stats().samples == 0) return;
        const pixel_detail::SearchStats& s = m_fast->stats();
        const auto share = [](long long part, long long whole) { return std::to_string(double(part) / double(whole)); };
        notes.push_back("fast search: samples settled by a verbatim continuation " + share(s.settled, s.samples) +
                        ", exact distances per sample " + share(s.rescored, s.samples) + ", samples rescored " +
                        share(s.undecided, s.samples) + ", candidate rows in the last stage " +
                        share(s.rows_kept, s.rows_total));
    }

private:
    Eigen::MatrixXd column_weights() const {
        if (m_params.weighting == Weighting::Physical)
            return physical_weights(static_cast<int>(m_in.z.cols()), m_params.physical_radius);
        return keep_top_k(pearson_correlation(m_in.z).cwiseAbs(), m_params.top_k);
    }

    void make_fast_search() {
        pixel_detail::SearchSetup setup;
        setup.inputs = &m_in;
        setup.candidates = &m_candidates;
        setup.neighbours = &m_neighbours.of;
        setup.lag_weights = m_lag_weights;
        setup.epsilon = m_params.epsilon;
        setup.threads = m_params.threads;
        m_fast = std::make_unique<pixel_detail::FastPixelSearch>(std::move(setup));
    }

    // D_x for candidate k as written: summed over all of x's neighbours in increasing y.
    double definition_distance(int t, int x, int k) const {
        double sum = 0.0;
        const int row = m_candidates.row[k];
        for (const auto& [y, w] : m_neighbours.of[x])
            sum = std::fma(w, pixel_detail::channel_window_distance(m_zout, t, m_in.z, row, y, m_lag_weights), sum);
        return sum;
    }

    // Every allowed candidate scored with the definition, the picks those within the threshold.
    void brute_force_picks(const SearchFrame& frame, FramePicks& picks) {
        const int candidates = m_candidates.count();
        for (std::size_t x = 0; x < picks.of.size(); ++x) {
            const auto [ban_begin, ban_end] = frame.banned[x];
            m_scored.clear();
            for (int k = 0; k < candidates; ++k)
                if (k < ban_begin || k >= ban_end)
                    m_scored.emplace_back(k, definition_distance(frame.t, static_cast<int>(x), k));
            double best = m_scored.front().second;
            for (const auto& [k, d] : m_scored) best = std::min(best, d);
            const double threshold = (1.0 + m_params.epsilon) * best;
            picks.of[x].clear();
            for (const auto& [k, d] : m_scored)
                if (d <= threshold) picks.of[x].push_back(k);
        }
    }

    const StackedInputs& m_in;
    const Candidates& m_candidates;
    PixelParams m_params;
    Eigen::VectorXd m_lag_weights;
    Neighbours m_neighbours;
    int m_max_run;
    Eigen::MatrixXd m_zout;                                 // output frames x columns, scaled like m_in.z
    std::unique_ptr<pixel_detail::FastPixelSearch> m_fast;  // null for the brute-force scan
    std::vector<std::pair<int, double>> m_scored;           // brute_force_picks' scratch
};

}  // namespace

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

Result<MethodOutput> synthesize_pixel(const MethodInput& input, const PixelParams& params, RunControl& control) {
    if (Status checked = check_params(input.textures, params); !checked)
        return engine_error("pixel: " + checked.error().message);
    SampleSearch search(input.textures, one_unit_per_column(input.textures.front().column_count()),
                        search_params(params));
    PixelDistance distance(search, params);
    Result<MethodOutput> out = search.run(distance, control);
    if (out) distance.describe(out->notes);
    return out;
}

}  // namespace motex
