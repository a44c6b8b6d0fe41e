#include "core/texture.h"

#include <algorithm>
#include <cmath>

namespace motex {

namespace {

const char* const kRootDeltaNames[kRootDeltaColumns] = {"forward_speed", "sideways_speed", "yaw_rate", "height",
                                                        "tilt_x",        "tilt_y",         "tilt_z"};

bool is_root_delta_angle(int column) { return column >= kTiltX; }

// Shifts a rotation column by whole turns so its mean lies in [-180, 180).
void center_turns(Eigen::Ref<Eigen::VectorXd> column) {
    if (column.size() == 0) return;
    const double turns = std::floor((column.mean() + 180.0) / 360.0);
    if (turns != 0.0) column.array() -= 360.0 * turns;
}

struct ColumnStats {
    Eigen::RowVectorXd mean, std;
};

// Mean and standard deviation of every column over all inputs' frames together.
ColumnStats pooled_column_stats(const std::vector<Texture>& inputs) {
    const Eigen::Index columns = inputs.front().values.cols();
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(columns), sum_sq = Eigen::RowVectorXd::Zero(columns);
    double count = 0.0;
    for (const Texture& t : inputs) {
        sum += t.values.colwise().sum();
        count += static_cast<double>(t.values.rows());
    }
    ColumnStats stats;
    stats.mean = sum / std::max(count, 1.0);
    for (const Texture& t : inputs)
        sum_sq += (t.values.rowwise() - stats.mean).array().square().colwise().sum().matrix();
    stats.std = (sum_sq / std::max(count - 1.0, 1.0)).array().sqrt().matrix();
    return stats;
}

}  // namespace

std::vector<TextureColumn> texture_columns(const Skeleton& skeleton, int root_joint) {
    std::vector<TextureColumn> out;
    for (int k = 0; k < kRootDeltaColumns; ++k) out.push_back({root_joint, k, -1, is_root_delta_angle(k)});
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        if (j == root_joint) continue;
        const Joint& joint = skeleton.joints[j];
        for (size_t i = 0; i < joint.channels.size(); ++i)
            out.push_back({j, -1, joint.first_column + static_cast<int>(i), is_rotation(joint.channels[i])});
    }
    return out;
}

std::string texture_column_name(const Skeleton& skeleton, const TextureColumn& column) {
    if (column.root_delta >= 0) return skeleton.joints[column.joint].name + "." + kRootDeltaNames[column.root_delta];
    const Joint& joint = skeleton.joints[column.joint];
    return joint.name + "." + channel_name(joint.channels[column.motion_column - joint.first_column]);
}

Texture make_texture(const Motion& motion) {
    Texture texture;
    const RootDeltas deltas = encode_root_motion(motion);
    texture.root_joint = deltas.joint;
    texture.columns = texture_columns(motion.skeleton, deltas.joint);
    texture.fps = motion.fps;
    texture.start_position = deltas.start_position;
    texture.start_heading = deltas.start_heading;
    texture.values.resize(motion.frame_count(), static_cast<Eigen::Index>(texture.columns.size()));
    for (size_t c = 0; c < texture.columns.size(); ++c) {
        const TextureColumn& column = texture.columns[c];
        if (column.root_delta >= 0)
            texture.values.col(c) = deltas.values.col(column.root_delta);
        else
            texture.values.col(c) = motion.frames.col(column.motion_column);
        if (column.is_angle) center_turns(texture.values.col(c));
    }
    return texture;
}

Motion make_motion(const Texture& texture, const Motion& skeleton_of) {
    Motion out;
    out.skeleton = skeleton_of.skeleton;
    out.fps = texture.fps;
    out.unit = skeleton_of.unit;
    out.up_axis = skeleton_of.up_axis;
    out.source_format = "synthesized";
    out.frames = FrameImage::Zero(texture.frame_count(), skeleton_of.channel_count());
    RootDeltas deltas;
    deltas.joint = texture.root_joint;
    deltas.fps = texture.fps;
    deltas.start_position = texture.start_position;
    deltas.start_heading = texture.start_heading;
    deltas.values.resize(texture.frame_count(), kRootDeltaColumns);
    for (size_t c = 0; c < texture.columns.size(); ++c) {
        const TextureColumn& column = texture.columns[c];
        if (column.root_delta >= 0)
            deltas.values.col(column.root_delta) = texture.values.col(c);
        else
            out.frames.col(column.motion_column) = texture.values.col(c);
    }
    decode_root_motion(deltas, out);
    return out;
}

Status check_same_skeleton(const std::vector<const Motion*>& motions) {
    if (motions.empty()) return engine_error("expected at least one motion");
    const Motion& first = *motions.front();
    for (size_t i = 1; i < motions.size(); ++i) {
        const Motion& m = *motions[i];
        const std::string which = "motion " + std::to_string(i + 1);
        if (m.skeleton.joint_count() != first.skeleton.joint_count())
            return engine_error(which + " has " + std::to_string(m.skeleton.joint_count()) + " joints, the first has " +
                                std::to_string(first.skeleton.joint_count()));
        for (int j = 0; j < first.skeleton.joint_count(); ++j) {
            const Joint& a = first.skeleton.joints[j];
            const Joint& b = m.skeleton.joints[j];
            if (a.name != b.name || a.parent != b.parent || a.channels != b.channels ||
                !(a.rotation_order == b.rotation_order))
                return engine_error(which + " differs from the first at joint '" + b.name + "'");
        }
        if (root_motion_joint(m) != root_motion_joint(first))
            return engine_error(which + " travels with joint '" + m.skeleton.joints[root_motion_joint(m)].name +
                                "', the first with '" + first.skeleton.joints[root_motion_joint(first)].name + "'");
        if (std::abs(m.fps - first.fps) > 1e-6 * first.fps)
            return engine_error(which + " runs at " + std::to_string(m.fps) + " fps, the first at " +
                                std::to_string(first.fps));
    }
    return Ok{};
}

Eigen::RowVectorXd texture_column_weights(const std::vector<Texture>& inputs) {
    if (inputs.empty()) return {};
    const ColumnStats stats = pooled_column_stats(inputs);
    const std::vector<TextureColumn>& columns = inputs.front().columns;
    double angle_var = 0.0;
    int angles = 0;
    for (Eigen::Index c = 0; c < stats.std.size(); ++c)
        if (static_cast<size_t>(c) < columns.size() && columns[static_cast<size_t>(c)].is_angle) {
            angle_var += stats.std[c] * stats.std[c];
            ++angles;
        }
    const double angle_scale = angles > 0 && angle_var > 0.0 ? std::sqrt(angle_var / angles) : 1.0;
    Eigen::RowVectorXd w(stats.std.size());
    for (Eigen::Index c = 0; c < w.size(); ++c) {
        const bool angle = static_cast<size_t>(c) < columns.size() && columns[static_cast<size_t>(c)].is_angle;
        if (angle)
            w[c] = 1.0 / angle_scale;
        else
            w[c] = stats.std[c] > 1e-9 * (1.0 + std::abs(stats.mean[c])) ? 1.0 / stats.std[c] : 0.0;
    }
    return w;
}

}  // namespace motex
