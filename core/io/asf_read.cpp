// ASF skeletons: a raw form first (STYLE.md rule 2), then the Skeleton.
#include <array>
#include <limits>
#include <optional>
#include <unordered_map>

#include "core/io/asf_amc.h"
#include "core/io/asf_amc_internal.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

using asf_amc::is_blank_text;
using asf_amc::lower;
using asf_amc::reject_binary;

constexpr const char* kRootName = "root";

std::optional<ChannelType> parse_dof(std::string_view token) {
    const std::string t = lower(token);
    if (t == "tx") return ChannelType::Xposition;
    if (t == "ty") return ChannelType::Yposition;
    if (t == "tz") return ChannelType::Zposition;
    if (t == "rx") return ChannelType::Xrotation;
    if (t == "ry") return ChannelType::Yrotation;
    if (t == "rz") return ChannelType::Zrotation;
    return std::nullopt;
}

// An application order such as "XYZ" (X applied first) as the matrix product R = Rz*Ry*Rx.
RotationOrder matrix_order_of_application(const std::array<Axis, 3>& applied) {
    return RotationOrder{{applied[2], applied[1], applied[0]}};
}

// ASF applies the listed rotation dofs first to last, so R is their product in reverse;
// axes the joint does not rotate about are appended (their angle is always 0).
RotationOrder rotation_order_of_dofs(const std::vector<ChannelType>& dofs) {
    std::array<Axis, 3> axes{};
    bool used[3] = {false, false, false};
    int n = 0;
    for (auto it = dofs.rbegin(); it != dofs.rend(); ++it) {
        if (!is_rotation(*it)) continue;
        const Axis a = channel_axis(*it);
        axes[n++] = a;
        used[static_cast<int>(a)] = true;
    }
    for (int a = 0; a < 3; ++a)
        if (!used[a]) axes[n++] = static_cast<Axis>(a);
    return RotationOrder{axes};
}

// C = product of the axis rotations in `applied` order, angles (degrees) indexed by axis.
Quat axis_rotation(const Vec3& angles_by_axis, const std::array<Axis, 3>& applied) {
    const RotationOrder order = matrix_order_of_application(applied);
    Vec3 angles;
    for (int k = 0; k < 3; ++k) angles[k] = angles_by_axis[static_cast<int>(order.axes[k])];
    return euler_to_quat(order, angles);
}

struct RawBone {
    std::string name;
    TextLocation where;  // of the bone's "begin"
    Vec3 direction{0.0};
    double length = 0.0;
    Vec3 axis_angles{0.0};  // file angle unit, by axis
    std::array<Axis, 3> axis_order{Axis::X, Axis::Y, Axis::Z};
    std::vector<ChannelType> dofs;
    std::vector<DofLimit> limits;  // file angle unit for rotations
};

struct RawRoot {
    std::vector<ChannelType> order{ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                                   ChannelType::Xrotation, ChannelType::Yrotation, ChannelType::Zrotation};
    std::array<Axis, 3> axis_order{Axis::X, Axis::Y, Axis::Z};
    Vec3 position{0.0};
    Vec3 orientation{0.0};  // file angle unit, by axis
};

struct NamedAt {
    std::string name;
    TextLocation where;
};

struct HierarchyLine {
    NamedAt parent;
    std::vector<NamedAt> children;
};

struct RawAsf {
    double mass = 1.0;
    double length_scale = 1.0;
    bool degrees = true;
    RawRoot root;
    std::vector<RawBone> bones;
    bool has_hierarchy = false;
    std::vector<HierarchyLine> hierarchy;
};

class AsfReader {
public:
    AsfReader(std::string_view text, const std::string& file) : m_in(text, file) {}

    Status read(RawAsf& raw, std::vector<std::string>& warnings) {
        m_raw = &raw;
        m_warnings = &warnings;
        while (!m_in.at_end()) {
            TextLocation where;
            const std::string_view token = m_in.next_token(&where);
            if (token.front() == '#') {
                m_in.skip_line();
                continue;
            }
            if (token.front() != ':')
                return m_in.error_at(where,
                                     "expected a section keyword such as ':bonedata', found " + quote_token(token));
            if (Status s = read_section(token, where); !s) return s;
        }
        return Ok{};
    }

private:
    Status read_section(std::string_view keyword, TextLocation where) {
        const std::string k = lower(keyword);
        if (k == ":version" || k == ":name") {
            m_in.rest_of_line();
            return Ok{};
        }
        if (k == ":units") return read_units();
        if (k == ":documentation") {
            skip_section();
            return Ok{};
        }
        if (k == ":root") return read_root();
        if (k == ":bonedata") return read_bonedata();
        if (k == ":hierarchy") return read_hierarchy();
        warn(where, "unknown section " + quote_token(keyword) + " skipped");
        skip_section();
        return Ok{};
    }

    void warn(TextLocation where, const std::string& message) {
        m_warnings->push_back(format_warning(m_in.file(), message, where.line, where.column));
    }

    // Lines up to the next ':' keyword.
    void skip_section() {
        m_in.skip_line();
        while (!at_section_end()) m_in.skip_line();
    }

    bool at_section_end() {
        if (m_in.at_end()) return true;
        return m_in.peek_token().front() == ':';
    }

    // The next keyword line of a section, skipping comment lines; empty at the section end.
    std::string_view next_keyword(TextLocation& where) {
        for (;;) {
            if (at_section_end()) return {};
            const std::string_view token = m_in.next_token(&where);
            if (token.front() != '#') return token;
            m_in.skip_line();
        }
    }

    Status read_number(const std::string& what, double& out) {
        TextLocation where;
        const std::string_view token = m_in.next_token_on_line(&where);
        if (token.empty()) return m_in.error_at(where, "expected " + what + ", found the end of the line");
        if (!parse_double(token, out))
            return m_in.error_at(where, "expected " + what + ", found " + quote_token(token));
        return Ok{};
    }

    Status read_vector(const std::string& what, Vec3& out) {
        for (int k = 0; k < 3; ++k)
            if (Status s = read_number(what, out[k]); !s) return s;
        return Ok{};
    }

    Status expect_line_end(const std::string& after) {
        TextLocation where;
        const std::string_view token = m_in.next_token_on_line(&where);
        if (!token.empty())
            return m_in.error_at(where,
                                 "expected the end of the line after " + after + ", found " + quote_token(token));
        return Ok{};
    }

    Status read_axis_order(std::array<Axis, 3>& out) {
        TextLocation where;
        const std::string_view token = m_in.next_token_on_line(&where);
        RotationOrder parsed;
        if (!RotationOrder::parse(std::string(token), parsed))
            return m_in.error_at(where, "expected an axis order such as XYZ, found " +
                                            (token.empty() ? std::string("the end of the line") : quote_token(token)));
        out = parsed.axes;
        return Ok{};
    }

    Status read_units() {
        m_in.skip_line();
        TextLocation where;
        for (std::string_view key = next_keyword(where); !key.empty(); key = next_keyword(where)) {
            const std::string k = lower(key);
            if (k == "mass") {
                if (Status s = read_number("a mass", m_raw->mass); !s) return s;
            } else if (k == "length") {
                TextLocation at = m_in.location();
                if (Status s = read_number("a length scale", m_raw->length_scale); !s) return s;
                if (!(m_raw->length_scale > 0.0)) return m_in.error_at(at, "expected a positive length scale");
            } else if (k == "angle") {
                TextLocation at;
                const std::string unit = lower(m_in.next_token_on_line(&at));
                if (unit == "deg" || unit == "degree" || unit == "degrees") {
                    m_raw->degrees = true;
                } else if (unit == "rad" || unit == "radian" || unit == "radians") {
                    m_raw->degrees = false;
                } else {
                    return m_in.error_at(at, "expected the angle unit 'deg' or 'rad', found " + quote_token(unit));
                }
            } else {
                warn(where, "unknown unit " + quote_token(key) + " ignored");
                m_in.skip_line();
                continue;
            }
            if (Status s = expect_line_end("'" + k + "'"); !s) return s;
        }
        return Ok{};
    }

    Status read_root() {
        m_in.skip_line();
        RawRoot& root = m_raw->root;
        TextLocation where;
        for (std::string_view key = next_keyword(where); !key.empty(); key = next_keyword(where)) {
            const std::string k = lower(key);
            if (k == "order") {
                if (Status s = read_dofs(root.order, "a root channel such as TX or RZ"); !s) return s;
                continue;
            }
            if (k == "axis") {
                if (Status s = read_axis_order(root.axis_order); !s) return s;
            } else if (k == "position") {
                if (Status s = read_vector("a root position coordinate", root.position); !s) return s;
            } else if (k == "orientation") {
                if (Status s = read_vector("a root orientation angle", root.orientation); !s) return s;
            } else {
                warn(where, "unknown root keyword " + quote_token(key) + " ignored");
                m_in.skip_line();
                continue;
            }
            if (Status s = expect_line_end("'" + k + "'"); !s) return s;
        }
        return Ok{};
    }

    // The rest of the line as dof names (rx ry rz tx ty tz), each at most once.
    Status read_dofs(std::vector<ChannelType>& out, const std::string& what) {
        out.clear();
        for (;;) {
            TextLocation where;
            const std::string_view token = m_in.next_token_on_line(&where);
            if (token.empty()) return Ok{};
            if (lower(token) == "l")
                return m_in.error_at(
                    where, "expected a rotation or translation dof; 'l' (bone length change) is not supported");
            const std::optional<ChannelType> dof = parse_dof(token);
            if (!dof) return m_in.error_at(where, "expected " + what + ", found " + quote_token(token));
            for (ChannelType c : out)
                if (c == *dof)
                    return m_in.error_at(where, "expected each dof once, found " + quote_token(token) + " twice");
            out.push_back(*dof);
        }
    }

    Status read_bonedata() {
        m_in.skip_line();
        TextLocation where;
        for (std::string_view key = next_keyword(where); !key.empty(); key = next_keyword(where)) {
            if (lower(key) != "begin")
                return m_in.error_at(where, "expected 'begin' of a bone, found " + quote_token(key));
            if (Status s = expect_line_end("'begin'"); !s) return s;
            RawBone bone;
            bone.where = where;
            if (Status s = read_bone(bone); !s) return s;
            m_raw->bones.push_back(std::move(bone));
        }
        return Ok{};
    }

    Status read_bone(RawBone& bone) {
        const std::string unterminated = "expected 'end' of the bone begun at line " + std::to_string(bone.where.line);
        for (;;) {
            TextLocation where;
            const std::string_view key = next_keyword(where);
            if (key.empty()) return m_in.error(unterminated);
            const std::string k = lower(key);
            if (k == "end") break;
            if (k == "begin") return m_in.error_at(where, unterminated + ", found 'begin'");
            if (Status s = read_bone_keyword(bone, k, key, where); !s) return s;
        }
        if (bone.name.empty()) return m_in.error_at(bone.where, "expected a 'name' in the bone begun here");
        return expect_line_end("'end'");
    }

    Status read_bone_keyword(RawBone& bone, const std::string& k, std::string_view key, TextLocation where) {
        if (k == "id" || k == "bodymass" || k == "cofmass") {
            double ignored = 0.0;
            if (Status s = read_number("a number after '" + k + "'", ignored); !s) return s;
        } else if (k == "name") {
            TextLocation at;
            const std::string_view name = m_in.next_token_on_line(&at);
            if (name.empty()) return m_in.error_at(at, "expected a bone name");
            bone.name = std::string(name);
        } else if (k == "direction") {
            if (Status s = read_vector("a direction component", bone.direction); !s) return s;
        } else if (k == "length") {
            TextLocation at = m_in.location();
            if (Status s = read_number("a bone length", bone.length); !s) return s;
            if (bone.length < 0.0) return m_in.error_at(at, "expected a bone length of 0 or more");
        } else if (k == "axis") {
            if (Status s = read_vector("an axis angle", bone.axis_angles); !s) return s;
            if (Status s = read_axis_order(bone.axis_order); !s) return s;
        } else if (k == "dof") {
            // Each limit belongs to the dof at its place: a second dof line would orphan them.
            if (!bone.limits.empty())
                return m_in.error_at(where, "expected 'dof' before 'limits', found another 'dof' after them");
            if (Status s = read_dofs(bone.dofs, "a dof such as rx or tz"); !s) return s;
            return Ok{};
        } else if (k == "limits") {
            return read_limits(bone, where);
        } else {
            warn(where, "unknown bone keyword " + quote_token(key) + " ignored");
            m_in.skip_line();
            return Ok{};
        }
        return expect_line_end("'" + k + "'");
    }

    // One "(min max)" pair per dof; pairs may span lines and parentheses may stand apart.
    Status read_limits(RawBone& bone, TextLocation where) {
        if (bone.dofs.empty()) return m_in.error_at(where, "expected 'dof' before 'limits'");
        if (!bone.limits.empty()) return m_in.error_at(where, "expected one 'limits' per bone, found a second");
        const size_t needed = 2 * bone.dofs.size();
        std::vector<double> values;
        while (values.size() < needed) {
            TextLocation at;
            std::string_view token = m_in.next_token(&at);
            const std::string what = "expected " + std::to_string(needed) + " limit values for the " +
                                     std::to_string(bone.dofs.size()) + " dofs of bone " + quote_token(bone.name);
            if (token.empty()) return m_in.error_at(at, what + ", found the end of the file");
            while (!token.empty() && token.front() == '(') token.remove_prefix(1);
            while (!token.empty() && token.back() == ')') token.remove_suffix(1);
            if (token.empty()) continue;
            double value = 0.0;
            if (!parse_limit(token, value)) return m_in.error_at(at, what + ", found " + quote_token(token));
            values.push_back(value);
        }
        for (size_t i = 0; i < bone.dofs.size(); ++i) bone.limits.push_back({values[2 * i], values[2 * i + 1]});
        // Only a closing parenthesis standing apart may follow the last value.
        for (;;) {
            TextLocation at;
            const std::string_view token = m_in.next_token_on_line(&at);
            if (token.empty()) return Ok{};
            if (token.find_first_not_of(')') != std::string_view::npos)
                return m_in.error_at(at, "expected the end of the line after the limits, found " + quote_token(token));
        }
    }

    static bool parse_limit(std::string_view token, double& out) {
        const std::string t = lower(token);
        if (t == "inf" || t == "+inf") {
            out = std::numeric_limits<double>::infinity();
            return true;
        }
        if (t == "-inf") {
            out = -std::numeric_limits<double>::infinity();
            return true;
        }
        return parse_double(token, out);
    }

    Status read_hierarchy() {
        m_in.skip_line();
        m_raw->has_hierarchy = true;
        TextLocation where;
        std::string_view key = next_keyword(where);
        if (lower(key) != "begin")
            return m_in.error_at(where, "expected 'begin' of the hierarchy, found " +
                                            (key.empty() ? std::string("the end of the section") : quote_token(key)));
        if (Status s = expect_line_end("'begin'"); !s) return s;
        for (;;) {
            key = next_keyword(where);
            if (key.empty()) return m_in.error("expected 'end' of the hierarchy");
            if (lower(key) == "end") return expect_line_end("'end'");
            HierarchyLine line{{std::string(key), where}, {}};
            for (;;) {
                TextLocation at;
                const std::string_view child = m_in.next_token_on_line(&at);
                if (child.empty()) break;
                line.children.push_back({std::string(child), at});
            }
            m_raw->hierarchy.push_back(std::move(line));
        }
    }

    TextScanner m_in;
    RawAsf* m_raw = nullptr;
    std::vector<std::string>* m_warnings = nullptr;
};

class SkeletonBuilder {
public:
    SkeletonBuilder(const RawAsf& raw, const std::string& file, std::vector<std::string>& warnings)
        : m_raw(raw), m_file(file), m_warnings(warnings) {}

    Result<Skeleton> build() {
        if (!m_raw.has_hierarchy) return make_error(m_file, "expected a ':hierarchy' section");
        if (Status s = index_bones(); !s) return s.error();
        if (Status s = link_children(); !s) return s.error();
        add_root();
        walk_from_root();
        warn_unreached();
        m_skeleton.assign_columns();
        if (Status valid = m_skeleton.validate(); !valid) return make_error(m_file, valid.error().message);
        return std::move(m_skeleton);
    }

private:
    static constexpr int kRoot = -1;

    double to_degrees(double file_angle) const { return m_raw.degrees ? file_angle : degrees(file_angle); }
    Vec3 to_degrees(const Vec3& v) const { return {to_degrees(v.x), to_degrees(v.y), to_degrees(v.z)}; }

    Error error_at(TextLocation where, std::string message) const {
        return make_error(m_file, std::move(message), where.line, where.column);
    }

    Status index_bones() {
        for (int b = 0; b < int(m_raw.bones.size()); ++b) {
            const RawBone& bone = m_raw.bones[b];
            if (bone.name == kRootName) return error_at(bone.where, "expected a bone name other than 'root'");
            if (!m_index.emplace(bone.name, b).second)
                return error_at(bone.where, "expected unique bone names, found " + quote_token(bone.name) + " twice");
        }
        m_children.assign(m_raw.bones.size(), {});
        m_has_parent.assign(m_raw.bones.size(), false);
        return Ok{};
    }

    // A bone index, kRoot for "root", or nullopt when the name is unknown.
    std::optional<int> lookup(const std::string& name) const {
        if (name == kRootName) return kRoot;
        const auto it = m_index.find(name);
        if (it == m_index.end()) return std::nullopt;
        return it->second;
    }

    Status link_children() {
        for (const HierarchyLine& line : m_raw.hierarchy) {
            const std::optional<int> parent = lookup(line.parent.name);
            if (!parent)
                return error_at(line.parent.where,
                                "expected a bone of ':bonedata' or 'root', found " + quote_token(line.parent.name));
            for (const NamedAt& child : line.children) {
                const std::optional<int> c = lookup(child.name);
                if (!c || *c == kRoot)
                    return error_at(child.where,
                                    "expected a bone of ':bonedata' as a child, found " + quote_token(child.name));
                if (m_has_parent[*c])
                    return error_at(child.where,
                                    "expected one parent per bone, bone " + quote_token(child.name) + " has a second");
                m_has_parent[*c] = true;
                (*parent == kRoot ? m_root_children : m_children[*parent]).push_back(*c);
            }
        }
        return Ok{};
    }

    void add_root() {
        const RawRoot& root = m_raw.root;
        Joint joint;
        joint.name = kRootName;
        joint.channels = root.order;
        joint.rotation_order = rotation_order_of_dofs(root.order);
        joint.axis = axis_rotation(to_degrees(root.orientation), root.axis_order);
        m_skeleton.joints.push_back(std::move(joint));
    }

    Joint bone_joint(const RawBone& bone, int parent_joint, const Vec3& offset) const {
        Joint joint;
        joint.name = bone.name;
        joint.parent = parent_joint;
        joint.offset = offset;
        joint.channels = bone.dofs;
        joint.rotation_order = rotation_order_of_dofs(bone.dofs);
        joint.axis = axis_rotation(to_degrees(bone.axis_angles), bone.axis_order);
        for (size_t i = 0; i < bone.limits.size(); ++i) {
            DofLimit limit = bone.limits[i];
            if (is_rotation(bone.dofs[i])) limit = {to_degrees(limit.min), to_degrees(limit.max)};
            joint.limits.push_back(limit);
        }
        return joint;
    }

    static Vec3 bone_vector(const RawBone& bone) { return bone.direction * bone.length; }

    // Depth-first, children in file order, so parents come before children; iterative
    // because a hostile file may nest thousands of bones.
    void walk_from_root() {
        struct Pending {
            int bone;
            int parent_joint;
        };
        std::vector<Pending> stack;
        m_reached.assign(m_raw.bones.size(), false);
        for (auto it = m_root_children.rbegin(); it != m_root_children.rend(); ++it) stack.push_back({*it, 0});
        while (!stack.empty()) {
            const Pending next = stack.back();
            stack.pop_back();
            const RawBone& bone = m_raw.bones[next.bone];
            m_reached[next.bone] = true;
            const Vec3 offset = next.parent_joint == 0 ? m_raw.root.position : parent_bone_vector(next.parent_joint);
            const int joint = m_skeleton.joint_count();
            m_skeleton.joints.push_back(bone_joint(bone, next.parent_joint, offset));
            m_joint_bone.resize(m_skeleton.joints.size(), -1);
            m_joint_bone[joint] = next.bone;
            const std::vector<int>& children = m_children[next.bone];
            if (children.empty()) add_end_site(bone, joint);
            for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, joint});
        }
    }

    Vec3 parent_bone_vector(int parent_joint) const { return bone_vector(m_raw.bones[m_joint_bone[parent_joint]]); }

    void add_end_site(const RawBone& bone, int joint) {
        Joint end;
        end.name = bone.name + "_end";
        end.parent = joint;
        end.offset = bone_vector(bone);
        end.is_end_site = true;
        m_skeleton.joints.push_back(std::move(end));
        m_joint_bone.resize(m_skeleton.joints.size(), -1);
    }

    void warn_unreached() {
        for (size_t b = 0; b < m_raw.bones.size(); ++b) {
            if (m_reached[b]) continue;
            const RawBone& bone = m_raw.bones[b];
            m_warnings.push_back(m_file + ":" + std::to_string(bone.where.line) + ":" +
                                 std::to_string(bone.where.column) + ": bone " + quote_token(bone.name) +
                                 " is not connected to the root in ':hierarchy'; ignored");
        }
    }

    const RawAsf& m_raw;
    const std::string& m_file;
    std::vector<std::string>& m_warnings;
    std::unordered_map<std::string, int> m_index;
    std::vector<std::vector<int>> m_children;
    std::vector<int> m_root_children;
    std::vector<bool> m_has_parent;
    std::vector<bool> m_reached;
    std::vector<int> m_joint_bone;  // bone index of each joint, -1 for the root and end sites
    Skeleton m_skeleton;
};

}  // namespace

Result<AsfSkeleton> parse_asf(std::string_view text, const std::string& file) {
    if (is_blank_text(text)) return make_error(file, "expected an ASF skeleton, the file is empty");
    if (Status s = reject_binary(text, file); !s) return s.error();
    AsfSkeleton out;
    RawAsf raw;
    AsfReader reader(text, file);
    if (Status s = reader.read(raw, out.warnings); !s) return s.error();
    Result<Skeleton> skeleton = SkeletonBuilder(raw, file, out.warnings).build();
    if (!skeleton) return skeleton.error();
    out.skeleton = std::move(skeleton).value();
    out.unit = LengthUnit::asf(raw.length_scale);
    // The skeleton's angles (axis, limits) are converted to degrees; AMC values follow
    // this flag unless the AMC header says :DEGREES or :RADIANS itself.
    out.angles_in_degrees = raw.degrees;
    out.mass = raw.mass;
    return out;
}

Result<AsfSkeleton> load_asf(const std::string& path) {
    std::string text;
    if (Status s = read_text_file(path, text); !s) return s.error();
    return parse_asf(text, path);
}

}  // namespace motex
