#pragma once
// The motion texture: what every synthesis method reads and writes (paper Sec. 3; DESIGN.md
// "Data model"). It is the frame image with the root's absolute position and rotation
// replaced by the root deltas of core/root_motion.h, so that a walk repeats: a window of
// frames from stride 3 looks like one from stride 7, wherever the character stands.
//
// Columns: the kRootDeltaColumns root deltas first (forward speed, sideways speed, yaw rate,
// height, tilt x/y/z) of the joint that carries the travel (root_motion_joint, usually 0),
// then every channel of the other joints in frame-image order. Rotation
// columns are in degrees, continuous, and shifted by whole turns so each column's mean lies
// in [-180, 180): the same pose reads the same in every clip of one skeleton.
#include <string>
#include <vector>

#include "core/eigen.h"
#include "core/error.h"
#include "core/motion.h"
#include "core/provenance.h"
#include "core/root_motion.h"

namespace motex {

// Column-major: the per-channel searches of the pixel method read one column at a time.
using TextureMatrix = Eigen::MatrixXd;

struct TextureColumn {
    int joint = 0;           // joint of the skeleton (the root-motion joint for root deltas)
    int root_delta = -1;     // RootDeltaColumn for root columns, -1 otherwise
    int motion_column = -1;  // the frame-image column it came from, -1 for root deltas
    bool is_angle = false;   // degrees (rotations, tilt); distances wrap nowhere: values are unwrapped
};

struct Texture {
    TextureMatrix values;  // frames x columns
    std::vector<TextureColumn> columns;
    double fps = 120.0;
    int root_joint = 0;        // the joint the root deltas describe
    Vec3 start_position{0.0};  // where the root starts (decode uses it)
    double start_heading = 0.0;

    int frame_count() const { return static_cast<int>(values.rows()); }
    int column_count() const { return static_cast<int>(values.cols()); }
};

// The columns of a texture of `skeleton` whose root deltas describe `root_joint`.
std::vector<TextureColumn> texture_columns(const Skeleton& skeleton, int root_joint);

// Names for plots and reports: "root.forward_speed", "LeftUpLeg.Xrotation", ...
std::string texture_column_name(const Skeleton& skeleton, const TextureColumn& column);

// The texture of a motion (root deltas of root_motion_joint(motion)).
Texture make_texture(const Motion& motion);

// The motion a texture describes: `skeleton_of` gives the skeleton, unit, up axis and
// frame rate; the root trajectory is integrated from the deltas starting at the texture's
// start position and heading. make_motion(make_texture(m), m) reproduces m's poses.
Motion make_motion(const Texture& texture, const Motion& skeleton_of);

// Ok when every motion has the same skeleton (joint names, parents and channels), frame
// rate and root-motion joint, so their textures can be searched together; otherwise says
// what differs.
Status check_same_skeleton(const std::vector<const Motion*>& motions);

// Per-column factor that makes distances compare across units: rotation columns share one
// scale (1 / the RMS of their standard deviations over all inputs, so a still joint's noise
// does not count as much as a swinging leg), every other column (speeds, yaw rate, height,
// positions) is divided by its own standard deviation. Constant non-angle columns get 0.
// All inputs must have the same column count (check_textures, core/synth/join.h). What the
// synthesis joins search in and what coverage (core/analysis/metrics.h) measures in.
Eigen::RowVectorXd texture_column_weights(const std::vector<Texture>& inputs);

}  // namespace motex
