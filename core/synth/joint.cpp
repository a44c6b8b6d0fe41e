#include "core/synth/joint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/eigen_dense.h"
#include "core/fk.h"
#include "core/synth/pixel.h"
#include "core/synth/sample_search.h"

namespace motex {

namespace {

// Geodesic angle (radians) between the rotations of unit quaternions a and b.
double geodesic_angle(const Quat& a, const Quat& b) {
    const Quat s = glm::dot(a, b) < 0.0 ? -b : b;
    const Quat diff = a - s, sum = a + s;
    return 2.0 * std::atan2(std::sqrt(glm::dot(diff, diff)), std::sqrt(glm::dot(sum, sum)));
}

// Log map of a unit quaternion: axis x angle, radians.
Eigen::Vector3d log_map(Quat q) {
    if (q.w < 0.0) q = -q;
    const double v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (v < 1e-15) return Eigen::Vector3d::Zero();
    const double angle = 2.0 * std::atan2(v, q.w);
    return Eigen::Vector3d(q.x, q.y, q.z) * (angle / v);
}

// Normalized sign-aligned average: the mean rotation of a joint's samples.
Quat mean_rotation(const std::vector<Quat>& qs) {
    if (qs.empty()) return Quat(1.0, 0.0, 0.0, 0.0);
    Quat sum(0.0, 0.0, 0.0, 0.0);
    for (const Quat& q : qs) sum = sum + (glm::dot(q, qs.front()) < 0.0 ? -q : q);
    const double len = std::sqrt(glm::dot(sum, sum));
    return len > 1e-12 ? sum / len : qs.front();
}

double rv_coefficient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    const Eigen::MatrixXd xc = x.rowwise() - x.colwise().mean();
    const Eigen::MatrixXd yc = y.rowwise() - y.colwise().mean();
    const Eigen::MatrixXd sxy = xc.transpose() * yc;
    const Eigen::MatrixXd sxx = xc.transpose() * xc;
    const Eigen::MatrixXd syy = yc.transpose() * yc;
    const double den = std::sqrt((sxx * sxx).trace() * (syy * syy).trace());
    return den > 1e-300 ? (sxy * sxy.transpose()).trace() / den : 0.0;
}

// Tree distance (parent/child steps) between every pair of joints.
Eigen::MatrixXi tree_steps(const Skeleton& skeleton) {
    const int n = skeleton.joint_count();
    Eigen::MatrixXi d = Eigen::MatrixXi::Constant(n, n, std::numeric_limits<int>::max() / 2);
    for (int j = 0; j < n; ++j) {
        d(j, j) = 0;
        if (skeleton.joints[j].parent >= 0) d(j, skeleton.joints[j].parent) = d(skeleton.joints[j].parent, j) = 1;
    }
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) d(i, j) = std::min(d(i, j), d(i, k) + d(k, j));
    return d;
}

SampleSearchParams search_params(const JointParams& p) {
    return SampleSearchParams{p.frames, p.neighborhood, p.epsilon, p.max_run, p.seed, p.transition};
}

Status check_inputs(const std::vector<Texture>& inputs, const Skeleton& skeleton, const JointParams& p) {
    if (Status checked = check_search_params(search_params(p), p.top_k, p.physical_radius); !checked) return checked;
    if (Status checked = check_search_inputs(inputs, p.neighborhood); !checked) return checked;
    const std::vector<TextureColumn> expected = texture_columns(skeleton, inputs.front().root_joint);
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        const Texture& t = inputs[c];
        if (t.column_count() != static_cast<int>(expected.size()) || t.root_joint != inputs.front().root_joint)
            return engine_error("expected input " + std::to_string(c + 1) + " to be a texture of the skeleton (" +
                                std::to_string(expected.size()) + " columns)");
        for (std::size_t k = 0; k < expected.size(); ++k)
            if (t.columns[k].joint != expected[k].joint || t.columns[k].motion_column != expected[k].motion_column ||
                t.columns[k].root_delta != expected[k].root_delta)
                return engine_error("expected input " + std::to_string(c + 1) + " column " + std::to_string(k) +
                                    " to match the skeleton");
    }
    return Ok{};
}

std::vector<std::vector<int>> columns_of(const std::vector<JointUnit>& units) {
    std::vector<std::vector<int>> columns;
    columns.reserve(units.size());
    for (const JointUnit& unit : units) columns.push_back(unit.columns);
    return columns;
}

// Every pair distance's bound lies this much below the definition's double: far above the
// rounding of the bound's arithmetic and of the definition's (about 1e-13 relative).
constexpr double kLowerBoundShare = 1.0 - 1e-9;
// The definition's distances are at most this many times their bounds: the bound's series
// stops with a tail under 1e-5 of its sum (kAsinSquared below), the rest is rounding.
constexpr double kUpperOverLower = 1.0 + 1.2e-5;
// asin(r)^2 = sum_m c_m x^m, x = r^2, c_m = 4^m / (2 m^2 C(2m, m)): all positive and
// decreasing, so the first 12 terms are below it and the tail is under c_13 x^13 / (1 - x),
// for x <= 1/2 at most 1e-5 of the sum.
constexpr int kAsinSquaredTerms = 12;
constexpr std::array<double, kAsinSquaredTerms> asin_squared_coefficients() {
    std::array<double, kAsinSquaredTerms> c{};
    double central = 1.0;  // C(2m, m)
    for (int m = 1; m <= kAsinSquaredTerms; ++m) {
        central = central * (2.0 * m) * (2.0 * m - 1.0) / (static_cast<double>(m) * m);
        double power = 1.0;
        for (int i = 0; i < m; ++i) power *= 4.0;
        c[static_cast<std::size_t>(m - 1)] = power / (2.0 * m * m * central);
    }
    return c;
}
constexpr std::array<double, kAsinSquaredTerms> kAsinSquared = asin_squared_coefficients();

// The joint distance: per unit, the Gaussian-weighted window sum of its per-sample distances
// (unit_distance), combined across units by the unit weights. The definition computes every
// pair distance of every output frame to every input row (one atan2 each for a rotation) and
// every window sum; the search computes instead, per frame, bounds L of all distances D with
// L <= D <= kUpperOverLower L (the geodesic angle by a series below it, no atan2), which place
// almost every candidate on its side of the (1 + epsilon) threshold, and the definition's
// doubles (summed in its order) only for the few they cannot place: the picks are the
// definition's, bit for bit. On CMU 07_05 (1200 frames) 2.3 times faster than the definition.
class JointDistance final : public SampleDistance {
public:
    JointDistance(const SampleSearch& search, const std::vector<Texture>& inputs, const Skeleton& skeleton,
                  std::vector<JointUnit> units, const JointParams& params)
        : m_in(search.inputs()),
          m_candidates(search.candidates()),
          m_columns(inputs.front().columns),
          m_skeleton(skeleton),
          m_units(std::move(units)),
          m_unit_count(static_cast<int>(m_units.size())),
          m_params(params),
          m_n(params.neighborhood),
          m_lag_weights(gaussian_lag_weights(params.neighborhood)),
          m_max_run(search.run_limit()) {
        make_rotations();
        make_weights(inputs);
        m_weights_transposed = m_weights.transpose();
        make_neighbour_lists();
        m_out_source.resize(params.frames, m_unit_count);  // each row is written before it is read
        const int rows = m_in.row_count(), candidates = m_candidates.count();
        m_lower_ring.assign(static_cast<std::size_t>(m_n), Eigen::MatrixXd(rows, m_unit_count));
        m_lower_frame.assign(static_cast<std::size_t>(m_n), -1);
        m_exact_ring.assign(static_cast<std::size_t>(m_n), Eigen::MatrixXd(m_unit_count, rows));
        m_exact_stamp.assign(static_cast<std::size_t>(m_n), std::vector<int>(static_cast<std::size_t>(rows), -1));
        m_lower_windows.resize(candidates, m_unit_count);
        m_lower.resize(candidates, m_unit_count);
        m_windows.resize(m_unit_count, candidates);
        m_window_stamp.assign(static_cast<std::size_t>(candidates), -1);
        m_exact.resize(m_unit_count, candidates);
        m_exact_stamp_of.setConstant(m_unit_count, candidates, -1);
    }

    void find_picks(const SearchFrame& frame, FramePicks& picks) override {
        m_t = frame.t;
        lower_bounds();
        for (int u = 0; u < m_unit_count; ++u) unit_picks(u, frame.banned[u], picks.of[u]);
    }

    void copy_seed_frame(TextureMatrix& values, int t, int row) override {
        values.row(t) = m_in.raw.row(row);
        m_out_source.row(t).setConstant(row);
    }

    // Position columns as they are, rotations through the quaternion back to Euler angles near
    // frame t-1's.
    void write_sample(TextureMatrix& values, int t, int u, int row) override {
        const JointUnit& unit = m_units[u];
        m_out_source(t, u) = row;
        if (!unit.rotation) {
            for (int c : unit.columns) values(t, c) = m_in.raw(row, c);
            return;
        }
        const Joint& joint = m_skeleton.joints[unit.joint];
        m_hint.assign(joint.channels.size(), 0.0);
        for (int c : unit.columns) m_hint[m_columns[c].motion_column - joint.first_column] = values(t - 1, c);
        m_angles = m_hint;
        set_rotation_channels(joint, m_quats[u][row], m_hint, m_angles);
        for (int c : unit.columns) values(t, c) = m_angles[m_columns[c].motion_column - joint.first_column];
    }

    void describe(std::vector<std::string>& notes) const {
        notes.push_back(
            "joint: n=" + std::to_string(m_n) + ", " + std::to_string(m_unit_count) + " units, " +
            (m_params.weighting == Weighting::Physical ? "physical (tree steps)" : "RV-coefficient weights") +
            ", max run " + std::to_string(m_max_run) + " frames");
    }

private:
    // The quaternions of the rotation units for every stacked row (also as columns w, x, y, z
    // for the bounds), and each unit's spread.
    void make_rotations() {
        const int rows = m_in.row_count();
        std::vector<double> frame(static_cast<std::size_t>(m_skeleton.channel_count()), 0.0);
        m_quats.assign(static_cast<std::size_t>(m_unit_count), std::vector<Quat>());
        m_quat_columns.assign(static_cast<std::size_t>(m_unit_count), Eigen::MatrixX4d());
        for (int u = 0; u < m_unit_count; ++u)
            if (m_units[u].rotation) {
                m_quats[u].resize(static_cast<std::size_t>(rows));
                m_quat_columns[u].resize(rows, 4);
            }
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < static_cast<int>(m_columns.size()); ++c)
                if (m_columns[c].motion_column >= 0) frame[m_columns[c].motion_column] = m_in.raw(r, c);
            for (int u = 0; u < m_unit_count; ++u)
                if (m_units[u].rotation) {
                    const Quat q = glm::normalize(local_transform(m_skeleton.joints[m_units[u].joint], frame).rotation);
                    m_quats[u][r] = q;
                    m_quat_columns[u].row(r) << q.w, q.x, q.y, q.z;
                }
        }
        // Each unit's spread, so that its distances are in units of its own variation.
        m_spread.resize(m_unit_count);
        for (int u = 0; u < m_unit_count; ++u) {
            double spread = static_cast<double>(m_units[u].columns.size());
            if (m_units[u].rotation) {
                const Quat mean = mean_rotation(m_quats[u]);
                double sum = 0.0;
                for (const Quat& q : m_quats[u]) sum += std::pow(geodesic_angle(q, mean), 2);
                spread = rows > 0 ? sum / rows : 0.0;
            }
            m_spread(u) = spread > 1e-18 ? spread : 1.0;
        }
    }

    void make_weights(const std::vector<Texture>& inputs) {
        if (m_params.weighting == Weighting::Physical) {
            const Eigen::MatrixXi steps = tree_steps(m_skeleton);
            m_weights.setZero(m_unit_count, m_unit_count);
            for (int u = 0; u < m_unit_count; ++u)
                for (int v = 0; v < m_unit_count; ++v)
                    if (steps(m_units[u].joint, m_units[v].joint) <= m_params.physical_radius) m_weights(u, v) = 1.0;
            return;
        }
        m_weights = keep_top_k(joint_rv_coefficients(inputs, m_skeleton, m_units), m_params.top_k);
    }

    // Per unit its weighted units, increasing: the product's terms that are not exactly 0.
    void make_neighbour_lists() {
        m_neighbours.assign(static_cast<std::size_t>(m_unit_count), {});
        for (int u = 0; u < m_unit_count; ++u)
            for (int v = 0; v < m_unit_count; ++v)
                if (m_weights(u, v) != 0.0) m_neighbours[u].push_back(v);
    }

    // Distance of unit u between input rows a and b: the definition. Not inlined, so that every
    // caller gets the doubles of one compiled copy.
    [[gnu::noinline]] double unit_distance(int u, int a, int b) const {
        const JointUnit& unit = m_units[u];
        if (unit.rotation) {
            const double angle = geodesic_angle(m_quats[u][a], m_quats[u][b]);
            return angle * angle / m_spread(u);
        }
        double sum = 0.0;
        for (int c : unit.columns) sum += (m_in.z(a, c) - m_in.z(b, c)) * (m_in.z(a, c) - m_in.z(b, c));
        return sum / m_spread(u);
    }

    // A lower bound of unit_distance(u, source, r) for every input row r into `out`. For a
    // rotation the angle is 2 atan2(|d|, |s|) = 2 asin(rho), rho^2 = |d|^2 / (|d|^2 + |s|^2)
    // (d, s the difference and sum of the sign-aligned quaternions), and asin^2 is its Taylor
    // series (kAsinSquared; rho^2 <= 1/2 by the sign alignment).
    void lower_pair_distances(int u, int source, double* out) {
        const int rows = m_in.row_count();
        const double scale = kLowerBoundShare / m_spread(u);
        if (!m_units[u].rotation) {
            std::fill(out, out + rows, 0.0);
            for (int c : m_units[u].columns) {
                const double* z = m_in.z.col(c).data();
                const double a = z[source];
                for (int r = 0; r < rows; ++r) out[r] += (a - z[r]) * (a - z[r]);
            }
            for (int r = 0; r < rows; ++r) out[r] *= scale;
            return;
        }
        const Eigen::MatrixX4d& q = m_quat_columns[u];
        const auto qw = q.col(0).array(), qx = q.col(1).array(), qy = q.col(2).array(), qz = q.col(3).array();
        const double aw = qw[source], ax = qx[source], ay = qy[source], az = qz[source];
        // Eigen's array expressions are vectorized by its intrinsics; GCC's -O2 leaves this loop scalar.
        m_sign = (aw * qw + ax * qx + ay * qy + az * qz < 0.0).select(-1.0, Eigen::ArrayXd::Ones(rows));
        m_dd = (aw - m_sign * qw).square() + (ax - m_sign * qx).square() + (ay - m_sign * qy).square() +
               (az - m_sign * qz).square();
        m_x = m_dd / (m_dd + (aw + m_sign * qw).square() + (ax + m_sign * qx).square() + (ay + m_sign * qy).square() +
                      (az + m_sign * qz).square());
        const auto& c = kAsinSquared;
        m_dd = c[11] * m_x + c[10];  // the series by Horner's scheme (see asin_squared_coefficients)
        for (int m = kAsinSquaredTerms - 3; m >= 0; --m) m_dd = m_dd * m_x + c[static_cast<std::size_t>(m)];
        Eigen::Map<Eigen::ArrayXd>(out, rows) = (4.0 * scale) * m_dd * m_x;
    }

    // The lower-bound pairs of output frame `frame` (its ring slot, computed once).
    const Eigen::MatrixXd& lower_pairs(int frame) {
        const auto slot = static_cast<std::size_t>(frame % m_n);
        Eigen::MatrixXd& pairs = m_lower_ring[slot];
        if (m_lower_frame[slot] != frame) {
            for (int u = 0; u < m_unit_count; ++u) lower_pair_distances(u, m_out_source(frame, u), pairs.col(u).data());
            m_lower_frame[slot] = frame;
        }
        return pairs;
    }

    // Lower bounds of every candidate's distance per unit this frame: the window sums of the
    // pair bounds, weighted across units (all terms >= 0, so each sum stays below the
    // definition's, the rounding inside the bounds' margin).
    void lower_bounds() {
        m_lower_windows.setZero();
        for (int i = 1; i <= m_n; ++i) {
            const Eigen::MatrixXd& pairs = lower_pairs(m_t - i);
            const double g = m_lag_weights[i - 1];
            for (int u = 0; u < m_unit_count; ++u) {
                double* windows = m_lower_windows.col(u).data();
                const double* column = pairs.col(u).data();
                for (const CandidateSegment& s : m_candidates.segments)
                    Eigen::Map<Eigen::VectorXd>(windows + s.first_candidate, s.length) +=
                        g * Eigen::Map<const Eigen::VectorXd>(column + s.first_row - i, s.length);
            }
        }
        m_lower.noalias() = m_lower_windows * m_weights_transposed;
    }

    // The definition's pair distances of output frame t - i's units to input row r (one per
    // unit), computed once and kept for the n frames that look back at them.
    const double* exact_pairs(int i, int r) {
        const int frame = m_t - i;
        const auto slot = static_cast<std::size_t>(frame % m_n);
        double* pairs = m_exact_ring[slot].col(r).data();
        int& stamp = m_exact_stamp[slot][static_cast<std::size_t>(r)];
        if (stamp != frame) {
            for (int v = 0; v < m_unit_count; ++v) pairs[v] = unit_distance(v, m_out_source(frame, v), r);
            stamp = frame;
        }
        return pairs;
    }

    // Every unit's window sum before candidate k as the definition sums it (lag 1 first, one
    // multiply-add each, from 0).
    const double* exact_windows(int k) {
        double* sums = m_windows.col(k).data();
        if (m_window_stamp[static_cast<std::size_t>(k)] == m_t) return sums;
        const int row = m_candidates.row[static_cast<std::size_t>(k)];
        std::fill(sums, sums + m_unit_count, 0.0);
        for (int i = 1; i <= m_n; ++i) {
            const double g = m_lag_weights[i - 1];
            const double* pairs = exact_pairs(i, row - i);
            for (int v = 0; v < m_unit_count; ++v) sums[v] = std::fma(g, pairs[v], sums[v]);
        }
        m_window_stamp[static_cast<std::size_t>(k)] = m_t;
        return sums;
    }

    // Unit u's distance at candidate k as the definition's product sums it (over the units in
    // order, one multiply-add each, from 0; the zero weights add exactly 0).
    double exact_distance(int u, int k) {
        if (m_exact_stamp_of(u, k) == m_t) return m_exact(u, k);
        const double* windows = exact_windows(k);
        double sum = 0.0;
        for (int v : m_neighbours[u]) sum = std::fma(windows[v], m_weights_transposed(v, u), sum);
        m_exact_stamp_of(u, k) = m_t;
        return m_exact(u, k) = sum;
    }

    // The candidates within (1 + epsilon) of unit u's best allowed, by the definition. Every
    // distance D lies in [L, kUpperOverLower L] (L its bound), so the best in [Lmin,
    // kUpperOverLower Lmin]: a candidate whose D is surely below (1 + epsilon) Lmin is a pick,
    // one whose L is above (1 + epsilon) times the best's upper bound is none. Only the rest
    // (a band of a few 1e-5 at the threshold, usually empty) needs the definition's doubles,
    // and then the best's too.
    void unit_picks(int u, std::pair<int, int> banned, std::vector<int>& picks) {
        // Not a structured binding: clang 14's lambdas cannot capture one.
        const int ban_begin = banned.first, ban_end = banned.second;
        const auto allowed = [&](int k) { return k < ban_begin || k >= ban_end; };
        const double* lower = m_lower.col(u).data();
        const int candidates = m_candidates.count();
        const Eigen::Map<const Eigen::VectorXd> bounds(lower, candidates);
        double lowest = std::numeric_limits<double>::infinity();
        if (ban_begin > 0) lowest = bounds.head(ban_begin).minCoeff();
        if (ban_end < candidates) lowest = std::min(lowest, bounds.tail(candidates - ban_end).minCoeff());
        const double rounding = 1e-12;  // of the threshold's own product, many times over
        const double surely_in = (1.0 + m_params.epsilon) * lowest * (1.0 - rounding) / kUpperOverLower;
        const double surely_out = (1.0 + m_params.epsilon) * lowest * kUpperOverLower * (1.0 + rounding);
        picks.clear();
        m_undecided.clear();
        for (int k = 0; k < candidates; ++k) {
            if (!allowed(k) || lower[k] > surely_out) continue;
            if (lower[k] <= surely_in)
                picks.push_back(k);
            else
                m_undecided.push_back(k);
        }
        if (m_undecided.empty()) return;
        double best = std::numeric_limits<double>::infinity();
        const double best_at_most = lowest * kUpperOverLower * (1.0 + rounding);
        for (int k = 0; k < candidates; ++k)
            if (allowed(k) && lower[k] <= best_at_most) best = std::min(best, exact_distance(u, k));
        const double threshold = (1.0 + m_params.epsilon) * best;
        for (int k : m_undecided)
            if (exact_distance(u, k) <= threshold) picks.push_back(k);
        std::sort(picks.begin(), picks.end());
    }

    const StackedInputs& m_in;
    const Candidates& m_candidates;
    const std::vector<TextureColumn>& m_columns;
    const Skeleton& m_skeleton;
    std::vector<JointUnit> m_units;
    int m_unit_count;
    JointParams m_params;
    int m_n;
    Eigen::VectorXd m_lag_weights;
    int m_max_run;
    Eigen::MatrixXd m_weights, m_weights_transposed;  // units x units
    std::vector<std::vector<int>> m_neighbours;       // per unit: the units it weighs, increasing
    Eigen::VectorXd m_spread;
    std::vector<std::vector<Quat>> m_quats;        // per rotation unit, per stacked row
    std::vector<Eigen::MatrixX4d> m_quat_columns;  // the same as rows x (w, x, y, z)
    Eigen::MatrixXi m_out_source;                  // output frames x units: input row copied
    int m_t = 0;                                   // the frame being searched
    // Bounds: per ring slot [frame % n] the lower-bound pairs (input rows x units) of that frame.
    std::vector<Eigen::MatrixXd> m_lower_ring;
    std::vector<int> m_lower_frame;            // per slot: the frame its pairs are of, -1: none
    Eigen::MatrixXd m_lower_windows, m_lower;  // candidates x units: window bounds, weighted bounds
    // The definition's doubles, computed on demand, each with the frame it is of: pairs per ring
    // slot (units x input rows), window sums and distances (units x candidates).
    std::vector<Eigen::MatrixXd> m_exact_ring;
    std::vector<std::vector<int>> m_exact_stamp;  // per slot, per input row
    Eigen::MatrixXd m_windows, m_exact;
    std::vector<int> m_window_stamp;  // per candidate
    Eigen::MatrixXi m_exact_stamp_of;
    Eigen::ArrayXd m_sign, m_dd, m_x;      // lower_pair_distances' scratch: per input row
    std::vector<int> m_undecided;          // unit_picks' scratch: candidates its bounds cannot place
    std::vector<double> m_hint, m_angles;  // write_sample's scratch: one joint's channels
};

}  // namespace

std::vector<JointUnit> joint_units(const Skeleton& skeleton, const std::vector<TextureColumn>& columns) {
    std::vector<JointUnit> units;
    JointUnit root;
    for (int c = 0; c < static_cast<int>(columns.size()); ++c)
        if (columns[c].root_delta >= 0) {
            root.joint = columns[c].joint;
            root.columns.push_back(c);
        }
    if (!root.columns.empty()) units.push_back(root);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        JointUnit positions{j, false, {}}, rotations{j, true, {}};
        for (int c = 0; c < static_cast<int>(columns.size()); ++c) {
            if (columns[c].root_delta >= 0 || columns[c].joint != j) continue;
            const Joint& joint = skeleton.joints[j];
            const ChannelType type = joint.channels[columns[c].motion_column - joint.first_column];
            (is_rotation(type) ? rotations : positions).columns.push_back(c);
        }
        if (!positions.columns.empty()) units.push_back(positions);
        if (!rotations.columns.empty()) units.push_back(rotations);
    }
    return units;
}

Eigen::MatrixXd joint_rv_coefficients(const std::vector<Texture>& inputs, const Skeleton& skeleton,
                                      const std::vector<JointUnit>& units) {
    int rows = 0;
    for (const Texture& t : inputs) rows += t.frame_count();
    const int count = static_cast<int>(units.size());
    // Per unit a frames x dims matrix: log map about the mean rotation, or scaled columns.
    std::vector<Eigen::MatrixXd> vectors(static_cast<std::size_t>(count));
    std::vector<double> frame(static_cast<std::size_t>(skeleton.channel_count()), 0.0);
    for (int u = 0; u < count; ++u) {
        const JointUnit& unit = units[u];
        Eigen::MatrixXd& v = vectors[u];
        if (!unit.rotation) {
            v.resize(rows, static_cast<Eigen::Index>(unit.columns.size()));
            int r = 0;
            for (const Texture& t : inputs)
                for (int f = 0; f < t.frame_count(); ++f, ++r)
                    for (std::size_t i = 0; i < unit.columns.size(); ++i) v(r, i) = t.values(f, unit.columns[i]);
            const Eigen::RowVectorXd mean = v.colwise().mean();
            v.rowwise() -= mean;
            for (Eigen::Index i = 0; i < v.cols(); ++i) {
                const double norm = v.col(i).norm();
                if (norm > 1e-12) v.col(i) /= norm;
            }
            continue;
        }
        std::vector<Quat> qs;
        qs.reserve(static_cast<std::size_t>(rows));
        for (const Texture& t : inputs)
            for (int f = 0; f < t.frame_count(); ++f) {
                for (int c : unit.columns) frame[t.columns[c].motion_column] = t.values(f, c);
                qs.push_back(glm::normalize(local_transform(skeleton.joints[unit.joint], frame).rotation));
            }
        const Quat mean = mean_rotation(qs);
        v.resize(rows, 3);
        for (int r = 0; r < rows; ++r) v.row(r) = log_map(glm::conjugate(mean) * qs[r]).transpose();
    }
    Eigen::MatrixXd rv = Eigen::MatrixXd::Identity(count, count);
    for (int a = 0; a < count; ++a)
        for (int b = a + 1; b < count; ++b) rv(a, b) = rv(b, a) = rv_coefficient(vectors[a], vectors[b]);
    return rv;
}

Result<MethodOutput> synthesize_joint(const MethodInput& input, const JointParams& params, RunControl& control) {
    if (Status checked = check_inputs(input.textures, input.skeleton, params); !checked)
        return engine_error("joint: " + checked.error().message);
    std::vector<JointUnit> units = joint_units(input.skeleton, input.textures.front().columns);
    SampleSearch search(input.textures, columns_of(units), search_params(params));
    JointDistance distance(search, input.textures, input.skeleton, std::move(units), params);
    Result<MethodOutput> out = search.run(distance, control);
    if (out) distance.describe(out->notes);
    return out;
}

}  // namespace motex
