#include "core/synth/joint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/eigen_dense.h"
#include "core/fk.h"
#include "core/synth/candidates.h"
#include "core/synth/pixel.h"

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

std::string check_inputs(const std::vector<Texture>& inputs, const Skeleton& skeleton, const JointParams& p) {
    if (inputs.empty()) return "expected at least one input texture";
    if (std::string problem =
            check_search_params(p.frames, p.neighborhood, p.epsilon, p.top_k, p.physical_radius, p.max_run);
        !problem.empty())
        return problem;
    const std::vector<TextureColumn> expected = texture_columns(skeleton, inputs.front().root_joint);
    bool long_enough = false;
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        const Texture& t = inputs[c];
        if (t.column_count() != static_cast<int>(expected.size()) || t.root_joint != inputs.front().root_joint)
            return "expected input " + std::to_string(c + 1) + " to be a texture of the skeleton (" +
                   std::to_string(expected.size()) + " columns)";
        for (std::size_t k = 0; k < expected.size(); ++k)
            if (t.columns[k].joint != expected[k].joint || t.columns[k].motion_column != expected[k].motion_column ||
                t.columns[k].root_delta != expected[k].root_delta)
                return "expected input " + std::to_string(c + 1) + " column " + std::to_string(k) +
                       " to match the skeleton";
        if (!t.values.allFinite()) return "expected finite values in input " + std::to_string(c + 1);
        if (t.frame_count() > p.neighborhood) long_enough = true;
    }
    if (!long_enough)
        return "expected an input longer than the neighborhood (" + std::to_string(p.neighborhood) + " frames)";
    return {};
}

class JointSynthesizer {
public:
    JointSynthesizer(const std::vector<Texture>& inputs, const Skeleton& skeleton, const JointParams& params)
        : m_inputs(inputs),
          m_skeleton(skeleton),
          m_p(params),
          m_n(params.neighborhood),
          m_columns(inputs.front().column_count()),
          m_rng(params.seed) {}

    MethodOutput run() {
        m_units = joint_units(m_skeleton, m_inputs.front().columns);
        m_unit_count = static_cast<int>(m_units.size());
        m_in = stack_inputs(m_inputs);
        make_rotations();
        make_weights();
        m_cand = list_candidates(m_in, m_n);
        m_g = gaussian_lag_weights(m_n);
        m_max_run = run_limit(m_p.max_run, m_inputs.front().fps);
        m_out.values.resize(m_p.frames, m_columns);
        m_out.provenance.resize(m_p.frames, m_columns);
        m_out_source.setConstant(m_p.frames, m_unit_count, -1);
        m_source.assign(static_cast<std::size_t>(m_unit_count), -1);
        m_run.assign(static_cast<std::size_t>(m_unit_count), 0);
        m_guard.assign(static_cast<std::size_t>(m_unit_count), ReplayGuard{});
        const int rows = m_in.row_count();
        m_pair_ring.assign(static_cast<std::size_t>(m_n), Eigen::MatrixXd(rows, m_unit_count));
        place_seed_block();
        const int candidates = m_cand.count();
        m_E.resize(candidates, m_unit_count);
        m_D.resize(candidates, m_unit_count);
        m_wt = m_weights.transpose();
        for (int t = m_n; t < m_p.frames; ++t) synthesize_frame(t);
        m_out.notes.push_back(
            "joint: n=" + std::to_string(m_n) + ", " + std::to_string(m_unit_count) + " units, " +
            (m_p.weighting == Weighting::Physical ? "physical (tree steps)" : "RV-coefficient weights") + ", max run " +
            std::to_string(m_max_run) + " frames");
        return std::move(m_out);
    }

private:
    // The quaternions of the rotation units for every stacked row, and each unit's spread.
    void make_rotations() {
        const int rows = m_in.row_count();
        // Quaternions of the rotation units, frame by frame.
        std::vector<double> frame(static_cast<std::size_t>(m_skeleton.channel_count()), 0.0);
        m_quats.assign(static_cast<std::size_t>(m_unit_count), std::vector<Quat>());
        for (int u = 0; u < m_unit_count; ++u)
            if (m_units[u].rotation) m_quats[u].resize(static_cast<std::size_t>(rows));
        const std::vector<TextureColumn>& cols = m_inputs.front().columns;
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < m_columns; ++c)
                if (cols[c].motion_column >= 0) frame[cols[c].motion_column] = m_in.raw(r, c);
            for (int u = 0; u < m_unit_count; ++u)
                if (m_units[u].rotation)
                    m_quats[u][r] =
                        glm::normalize(local_transform(m_skeleton.joints[m_units[u].joint], frame).rotation);
        }
        // Each unit's spread, so that its distances are in units of its own variation.
        m_spread.resize(m_unit_count);
        m_mean_rotation.resize(static_cast<std::size_t>(m_unit_count));
        for (int u = 0; u < m_unit_count; ++u) {
            double spread = static_cast<double>(m_units[u].columns.size());
            if (m_units[u].rotation) {
                m_mean_rotation[u] = mean_rotation(m_quats[u]);
                double sum = 0.0;
                for (const Quat& q : m_quats[u]) sum += std::pow(geodesic_angle(q, m_mean_rotation[u]), 2);
                spread = rows > 0 ? sum / rows : 0.0;
            }
            m_spread(u) = spread > 1e-18 ? spread : 1.0;
        }
    }

    void make_weights() {
        if (m_p.weighting == Weighting::Physical) {
            const Eigen::MatrixXi steps = tree_steps(m_skeleton);
            m_weights.setZero(m_unit_count, m_unit_count);
            for (int u = 0; u < m_unit_count; ++u)
                for (int v = 0; v < m_unit_count; ++v)
                    if (steps(m_units[u].joint, m_units[v].joint) <= m_p.physical_radius) m_weights(u, v) = 1.0;
            return;
        }
        m_weights = keep_top_k(joint_rv_coefficients(m_inputs, m_skeleton, m_units), m_p.top_k);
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

    void place_seed_block() {
        const int start = draw_seed_start(m_rng, m_in, m_n);
        const int block = std::min(m_n, m_p.frames);
        for (int t = 0; t < block; ++t) {
            for (int c = 0; c < m_columns; ++c) m_out.values(t, c) = m_in.raw(start + t, c);
            for (int u = 0; u < m_unit_count; ++u) set_provenance(t, u, start + t);
            record_pairs(t);
        }
        std::fill(m_run.begin(), m_run.end(), block);
        std::fill(m_source.begin(), m_source.end(), start + block - 1);
        m_out.notes.push_back("seed block: clip " + std::to_string(m_in.row_clip[start]) + " frame " +
                              std::to_string(m_in.frame_of(start)));
    }

    void set_provenance(int t, int u, int row) {
        m_out_source(t, u) = row;
        for (int c : m_units[u].columns) {
            m_out.provenance.clip(t, c) = m_in.row_clip[row];
            m_out.provenance.frame(t, c) = m_in.frame_of(row);
        }
    }

    void window_distances(int t) {
        m_E.setZero();
        for (int i = 1; i <= m_n; ++i) {
            const Eigen::MatrixXd& pairs = m_pair_ring[static_cast<std::size_t>((t - i) % m_n)];
            for (const CandidateSegment& s : m_cand.segments)
                m_E.middleRows(s.first_candidate, s.length) += m_g[i - 1] * pairs.middleRows(s.first_row - i, s.length);
        }
        m_D.noalias() = m_E * m_wt;
    }

    void synthesize_frame(int t) {
        window_distances(t);
        const int candidates = m_cand.count();
        bool jumped = false;
        std::vector<int> chosen(static_cast<std::size_t>(m_unit_count));
        for (int u = 0; u < m_unit_count; ++u) {
            const auto [ex_begin, ex_end] = m_guard[u].banned(m_cand, m_in, m_source[u], m_run[u], m_max_run, m_n);
            const double* d = m_D.col(u).data();
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < candidates; ++k)
                if ((k < ex_begin || k >= ex_end) && d[k] < best) best = d[k];
            const double threshold = (1.0 + m_p.epsilon) * best;
            m_picks.clear();
            for (int k = 0; k < candidates; ++k)
                if ((k < ex_begin || k >= ex_end) && d[k] <= threshold) m_picks.push_back(k);
            const int row = m_cand.row[m_picks[draw_index(m_rng, m_picks.size())]];
            const bool continues = row == m_source[u] + 1 && m_in.row_clip[row] == m_in.row_clip[m_source[u]];
            m_run[u] = continues ? m_run[u] + 1 : 1;
            jumped = jumped || !continues;
            chosen[u] = row;
        }
        for (int u = 0; u < m_unit_count; ++u) {
            m_source[u] = chosen[u];
            write_unit(t, u, chosen[u]);
        }
        record_pairs(t);
        if (jumped) m_out.seams.push_back(t);
    }

    // Copies unit u's sample of input row `row` into output frame t: position columns as
    // they are, rotations through the quaternion back to Euler angles near frame t-1's.
    void write_unit(int t, int u, int row) {
        const JointUnit& unit = m_units[u];
        set_provenance(t, u, row);
        if (!unit.rotation) {
            for (int c : unit.columns) m_out.values(t, c) = m_in.raw(row, c);
            return;
        }
        const Joint& joint = m_skeleton.joints[unit.joint];
        const std::vector<TextureColumn>& cols = m_inputs.front().columns;
        m_hint.assign(joint.channels.size(), 0.0);
        for (int c : unit.columns) m_hint[cols[c].motion_column - joint.first_column] = m_out.values(t - 1, c);
        m_angles = m_hint;
        set_rotation_channels(joint, m_quats[u][row], m_hint, m_angles);
        for (int c : unit.columns) m_out.values(t, c) = m_angles[cols[c].motion_column - joint.first_column];
    }

    const std::vector<Texture>& m_inputs;
    const Skeleton& m_skeleton;
    JointParams m_p;
    int m_n;
    int m_columns;
    std::mt19937_64 m_rng;
    int m_unit_count = 0;
    int m_max_run = 1;
    std::vector<JointUnit> m_units;
    StackedInputs m_in;
    Candidates m_cand;
    std::vector<int> m_source, m_run, m_picks;
    std::vector<ReplayGuard> m_guard;  // per unit
    std::vector<double> m_hint, m_angles;  // write_unit's scratch: one joint's channels
    Eigen::MatrixXd m_weights, m_wt, m_E, m_D;
    Eigen::VectorXd m_g, m_spread;
    std::vector<std::vector<Quat>> m_quats;
    std::vector<Quat> m_mean_rotation;
    std::vector<Eigen::MatrixXd> m_pair_ring;  // [t % n]: input rows x units
    Eigen::MatrixXi m_out_source;              // output frames x units: input row copied
    MethodOutput m_out;
};

}  // namespace

JointParams joint_params(const SynthesisSettings& s) {
    JointParams p;
    p.frames = s.frames;
    p.neighborhood = s.neighborhood;
    p.weighting = s.weighting;
    p.top_k = s.top_k;
    p.physical_radius = s.physical_radius;
    p.epsilon = s.epsilon;
    p.seed = s.seed;
    return p;
}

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

Result<MethodOutput> synthesize_joint(const std::vector<Texture>& inputs, const Skeleton& skeleton,
                                      const JointParams& params) {
    if (std::string problem = check_inputs(inputs, skeleton, params); !problem.empty())
        return make_error("", "joint: " + problem);
    JointSynthesizer synth(inputs, skeleton, params);
    return synth.run();
}

}  // namespace motex
