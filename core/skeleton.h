#pragma once
// Skeleton: joints ordered parents before children (DESIGN.md "Data model").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace motex {

// One degree of freedom of a joint, as a column of the frame image.
enum class ChannelType : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

inline bool is_rotation(ChannelType c) { return c >= ChannelType::Xrotation; }
inline bool is_position(ChannelType c) { return c <= ChannelType::Zposition; }
inline Axis channel_axis(ChannelType c) { return static_cast<Axis>(static_cast<int>(c) % 3); }
const char* channel_name(ChannelType c);  // "Xposition", ... as BVH spells them

struct DofLimit {
    double min = 0.0;
    double max = 0.0;
};

struct Joint {
    std::string name;
    int parent = -1;                    // index into Skeleton::joints, always smaller than this joint's
    Vec3 offset{0.0};                   // rest translation from the parent, in the motion's length unit
    std::vector<ChannelType> channels;  // the joint's columns of the frame image, in file order
    RotationOrder rotation_order;       // how the rotation channels compose (see math.h)
    int first_column = 0;               // column of channels[0] in the frame image
    bool is_end_site = false;           // BVH "End Site" / ASF bone tip: no channels, a leaf

    // ASF bones rotate in their own axis frame: local rotation = axis * R(dof) * axis^-1.
    // Identity for BVH and glTF joints.
    Quat axis{1.0, 0.0, 0.0, 0.0};
    std::vector<DofLimit> limits;  // ASF limits, one per rotation channel, in channel order

    bool has_position_channels() const;
    bool has_rotation_channels() const;
};

class Skeleton {
public:
    std::vector<Joint> joints;

    int joint_count() const { return static_cast<int>(joints.size()); }
    // Joints that are not end sites (what `info` reports as the joint count).
    int animated_joint_count() const;
    int channel_count() const;
    std::optional<int> find(const std::string& name) const;
    std::vector<int> children(int joint) const;

    // Assigns first_column in joint order. Call after editing channels.
    void assign_columns();
    // Ok when the skeleton is well formed (parents before children, names unique,
    // columns contiguous); otherwise an error saying what is wrong.
    Status validate() const;
};

}  // namespace motex
