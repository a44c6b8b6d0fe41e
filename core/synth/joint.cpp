#include "core/synth/joint.h"

#include <algorithm>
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

// The joint distance: per unit, the Gaussian-weighted window sum of its per-sample distances
// (unit_distance), combined across units by the unit weights.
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
        m_out_source.resize(params.frames, m_unit_count);  // each row is written before it is read
        m_pair_ring.assign(static_cast<std::size_t>(m_n), Eigen::MatrixXd(m_in.row_count(), m_unit_count));
        m_unit_windows.resize(m_candidates.count(), m_unit_count);
        m_distances.resize(m_candidates.count(), m_unit_count);
    }

    void find_picks(const SearchFrame& frame, FramePicks& picks) override {
        window_distances(frame.t);
        const int candidates = m_candidates.count();
        for (int u = 0; u < m_unit_count; ++u) {
            const auto [ban_begin, ban_end] = frame.banned[u];
            const double* d = m_distances.col(u).data();
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < candidates; ++k)
                if ((k < ban_begin || k >= ban_end) && d[k] < best) best = d[k];
            const double threshold = (1.0 + m_params.epsilon) * best;
            std::vector<int>& of = picks.of[u];
            of.clear();
            for (int k = 0; k < candidates; ++k)
                if ((k < ban_begin || k >= ban_end) && d[k] <= threshold) of.push_back(k);
        }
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

    void frame_written(int t) override { record_pairs(t); }

    void describe(std::vector<std::string>& notes) const {
        notes.push_back(
            "joint: n=" + std::to_string(m_n) + ", " + std::to_string(m_unit_count) + " units, " +
            (m_params.weighting == Weighting::Physical ? "physical (tree steps)" : "RV-coefficient weights") +
            ", max run " + std::to_string(m_max_run) + " frames");
    }

private:
    // The quaternions of the rotation units for every stacked row, and each unit's spread.
    void make_rotations() {
        const int rows = m_in.row_count();
        std::vector<double> frame(static_cast<std::size_t>(m_skeleton.channel_count()), 0.0);
        m_quats.assign(static_cast<std::size_t>(m_unit_count), std::vector<Quat>());
        for (int u = 0; u < m_unit_count; ++u)
            if (m_units[u].rotation) m_quats[u].resize(static_cast<std::size_t>(rows));
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < static_cast<int>(m_columns.size()); ++c)
                if (m_columns[c].motion_column >= 0) frame[m_columns[c].motion_column] = m_in.raw(r, c);
            for (int u = 0; u < m_unit_count; ++u)
                if (m_units[u].rotation)
                    m_quats[u][r] =
                        glm::normalize(local_transform(m_skeleton.joints[m_units[u].joint], frame).rotation);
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

    // Distance of unit u between input rows a and b.
    double unit_distance(int u, int a, int b) const {
        const JointUnit& unit = m_units[u];
        if (unit.rotation) {
            const double angle = geodesic_angle(m_quats[u][a], m_quats[u][b]);
            return angle * angle / m_spread(u);
        }
        double sum = 0.0;
        for (int c : unit.columns) sum += (m_in.z(a, c) - m_in.z(b, c)) * (m_in.z(a, c) - m_in.z(b, c));
        return sum / m_spread(u);
    }

    // Distances of output frame t's samples (copies of input rows) to every input row,
    // kept for the n frames that look back at it.
    void record_pairs(int t) {
        Eigen::MatrixXd& pairs = m_pair_ring[static_cast<std::size_t>(t % m_n)];
        for (int u = 0; u < m_unit_count; ++u) {
            const int source = m_out_source(t, u);
            for (Eigen::Index r = 0; r < pairs.rows(); ++r) pairs(r, u) = unit_distance(u, source, static_cast<int>(r));
        }
    }

    // Per candidate and unit the window sum over the n frames before t, then weighted across units.
    void window_distances(int t) {
        m_unit_windows.setZero();
        for (int i = 1; i <= m_n; ++i) {
            const Eigen::MatrixXd& pairs = m_pair_ring[static_cast<std::size_t>((t - i) % m_n)];
            for (const CandidateSegment& s : m_candidates.segments)
                m_unit_windows.middleRows(s.first_candidate, s.length) +=
                    m_lag_weights[i - 1] * pairs.middleRows(s.first_row - i, s.length);
        }
        m_distances.noalias() = m_unit_windows * m_weights_transposed;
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
    Eigen::MatrixXd m_unit_windows;                   // candidates x units: window sums per unit
    Eigen::MatrixXd m_distances;                      // candidates x units: weighted across units
    Eigen::VectorXd m_spread;
    std::vector<std::vector<Quat>> m_quats;    // per rotation unit, per stacked row
    std::vector<Eigen::MatrixXd> m_pair_ring;  // [t % n]: input rows x units
    Eigen::MatrixXi m_out_source;              // output frames x units: input row copied
    std::vector<double> m_hint, m_angles;      // write_sample's scratch: one joint's channels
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
