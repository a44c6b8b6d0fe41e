#include "core/skeleton.h"

#include <algorithm>
#include <unordered_set>

namespace motex {

const char* channel_name(ChannelType c) {
    static const char* const names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    return names[static_cast<int>(c)];
}

bool Joint::has_position_channels() const { return std::any_of(channels.begin(), channels.end(), is_position); }

bool Joint::has_rotation_channels() const { return std::any_of(channels.begin(), channels.end(), is_rotation); }

int Skeleton::animated_joint_count() const {
    return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return !j.is_end_site; }));
}

int Skeleton::channel_count() const {
    int n = 0;
    for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
    return n;
}

std::optional<int> Skeleton::find(const std::string& name) const {
    for (int i = 0; i < joint_count(); ++i)
        if (joints[i].name == name) return i;
    return std::nullopt;
}

std::vector<int> Skeleton::children(int joint) const {
    std::vector<int> out;
    for (int i = joint + 1; i < joint_count(); ++i)
        if (joints[i].parent == joint) out.push_back(i);
    return out;
}

void Skeleton::assign_columns() {
    int column = 0;
    for (Joint& j : joints) {
        j.first_column = column;
        column += static_cast<int>(j.channels.size());
    }
}

Status Skeleton::validate() const {
    std::unordered_set<std::string> names;
    int column = 0;
    for (int i = 0; i < joint_count(); ++i) {
        const Joint& j = joints[i];
        if (j.parent >= i) return engine_error("joint '" + j.name + "' comes before its parent");
        if (i > 0 && j.parent < 0 && joints[0].parent >= 0) return engine_error("joint '" + j.name + "' has no parent");
        if (!names.insert(j.name).second) return engine_error("joint name '" + j.name + "' is used twice");
        if (j.first_column != column) return engine_error("joint '" + j.name + "' has a wrong first column");
        if (j.is_end_site && !j.channels.empty()) return engine_error("end site '" + j.name + "' has channels");
        column += static_cast<int>(j.channels.size());
    }
    return Ok{};
}

}  // namespace motex
