// glTF 2.0 import (skin + animation -> Skeleton + frame image) through tinygltf; the export
// is gltf_write.cpp. These two are the only files that include tinygltf.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/fk.h"
#include "core/io/atomic_file.h"
#include "core/io/gltf.h"
#include "core/io/json_limits.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

// A check of the model in memory names no file; parse_gltf puts the path on its error.
Error model_error(std::string message) { return make_error("", std::move(message)); }
Error in_file(const std::string& path, const Status& failed) { return make_error(path, failed.error().message); }

// ---------------------------------------------------------------------------------------
// Rigid transforms (translation + rotation) of nodes.

struct Rigid {
    Vec3 translation{0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};
};

Rigid compose(const Rigid& parent, const Rigid& child) {
    return {parent.translation + parent.rotation * child.translation, parent.rotation * child.rotation};
}

Rigid relative(const Rigid& parent, const Rigid& child) {
    const Quat inverse = glm::conjugate(parent.rotation);
    return {inverse * (child.translation - parent.translation), inverse * child.rotation};
}

// Spherical interpolation along the shorter arc.
Quat shortest_slerp(const Quat& a, Quat b, double t) {
    double cos_theta = glm::dot(a, b);
    if (cos_theta < 0.0) {
        b = -b;
        cos_theta = -cos_theta;
    }
    if (cos_theta > 0.9995) return glm::normalize(a * (1.0 - t) + b * t);
    const double theta = std::acos(std::min(cos_theta, 1.0));
    const double sin_theta = std::sin(theta);
    return glm::normalize(a * (std::sin((1.0 - t) * theta) / sin_theta) + b * (std::sin(t * theta) / sin_theta));
}

constexpr double kScaleTolerance = 1e-3;   // relative departure from unit scale we ignore silently
constexpr double kMovingTolerance = 1e-5;  // translation change (file units) that counts as animated
constexpr long long kMaxSampledFrames = 10'000'000;
// Sampled joint transforms (frames x joints): about 100 bytes each while importing, so this
// bounds the import near 1.7 GB however long and wide a two-key animation claims to be.
constexpr long long kMaxSampledJointFrames = 1LL << 24;

// ---------------------------------------------------------------------------------------
// Import.

// One node's local transform pieces; scale is kept only to warn about it.
struct NodeTrs {
    Vec3 translation{0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};
    Vec3 scale{1.0};
};

bool is_unit_scale(const Vec3& s) {
    return std::abs(s.x - 1.0) <= kScaleTolerance && std::abs(s.y - 1.0) <= kScaleTolerance &&
           std::abs(s.z - 1.0) <= kScaleTolerance;
}

// Splits a column-major 4x4 matrix into translation, rotation and (positive) scale.
NodeTrs decompose_matrix(const std::vector<double>& m) {
    NodeTrs trs;
    trs.translation = Vec3(m[12], m[13], m[14]);
    glm::dmat3 basis;
    for (int c = 0; c < 3; ++c) {
        const Vec3 column(m[c * 4 + 0], m[c * 4 + 1], m[c * 4 + 2]);
        const double length = glm::length(column);
        trs.scale[c] = length;
        basis[c] = length > 0.0 ? column / length : Vec3(0.0);
    }
    if (glm::determinant(basis) < 0.0) {  // a mirror: fold it into one scale axis
        basis[2] = -basis[2];
        trs.scale.z = -trs.scale.z;
    }
    trs.rotation = glm::normalize(glm::quat_cast(basis));
    return trs;
}

NodeTrs rest_trs(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return decompose_matrix(node.matrix);
    NodeTrs trs;
    if (node.translation.size() == 3)
        trs.translation = Vec3(node.translation[0], node.translation[1], node.translation[2]);
    if (node.rotation.size() == 4)
        trs.rotation = glm::normalize(Quat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
    if (node.scale.size() == 3) trs.scale = Vec3(node.scale[0], node.scale[1], node.scale[2]);
    return trs;
}

// Reads a float (or normalized integer) accessor into `out`, `components` values per
// element. Its errors name no file: parse_gltf puts the path on every model error.
Status read_accessor(const tinygltf::Model& model, int index, int components, std::vector<double>& out) {
    const std::string name = "accessor " + std::to_string(index);
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        return model_error("expected an accessor index, got " + std::to_string(index));
    const tinygltf::Accessor& accessor = model.accessors[index];
    if (accessor.sparse.isSparse) return model_error(name + ": sparse accessors are not supported");
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type)) != components)
        return model_error(name + ": expected " + std::to_string(components) + " components per element");
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
    const bool is_float = accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool is_normalized_int = accessor.normalized && component_size > 0 && component_size <= 2;
    if (!is_float && !is_normalized_int) return model_error(name + ": expected float or normalized integer components");
    if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model.bufferViews.size()))
        return model_error(name + ": expected a buffer view");
    const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
        return model_error(name + ": expected a buffer");
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;

    const size_t element_size = size_t(component_size) * size_t(components);
    const size_t stride = view.byteStride != 0 ? view.byteStride : element_size;
    const size_t count = accessor.count;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        return model_error(name + ": buffer view out of range of its buffer");
    if (count == 0) return model_error(name + ": expected at least one element");
    if (stride < element_size || accessor.byteOffset > view.byteLength ||
        (count - 1) > (view.byteLength - accessor.byteOffset) / stride ||
        (count - 1) * stride + element_size > view.byteLength - accessor.byteOffset)
        return model_error(name + ": out of range of its buffer view (" + std::to_string(count) + " elements)");

    out.resize(count * size_t(components));
    const unsigned char* base = data.data() + view.byteOffset + accessor.byteOffset;
    for (size_t e = 0; e < count; ++e) {
        for (int c = 0; c < components; ++c) {
            const unsigned char* p = base + e * stride + size_t(c) * size_t(component_size);
            double v = 0.0;
            switch (accessor.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                    float f;
                    std::memcpy(&f, p, 4);
                    v = f;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_BYTE: {
                    int8_t i;
                    std::memcpy(&i, p, 1);
                    v = std::max(i / 127.0, -1.0);
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                    v = *p / 255.0;
                    break;
                case TINYGLTF_COMPONENT_TYPE_SHORT: {
                    int16_t i;
                    std::memcpy(&i, p, 2);
                    v = std::max(i / 32767.0, -1.0);
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    uint16_t i;
                    std::memcpy(&i, p, 2);
                    v = i / 65535.0;
                    break;
                }
                default:
                    return model_error(name + ": unsupported component type");
            }
            if (!std::isfinite(v)) return model_error(name + ": expected finite numbers");
            out[e * size_t(components) + size_t(c)] = v;
        }
    }
    return Ok{};
}

enum class TrsPath { Translation, Rotation, Scale };

// One animation channel with its keys read and checked.
struct Track {
    int node = 0;
    TrsPath path = TrsPath::Translation;
    std::string interpolation;  // LINEAR, STEP, CUBICSPLINE
    std::vector<double> times;
    std::vector<double> values;  // per key: n values (3 per key for CUBICSPLINE: in, value, out)
    int width() const { return path == TrsPath::Rotation ? 4 : 3; }
};

std::vector<double> evaluate_track(const Track& track, double time) {
    const int n = track.width();
    const bool cubic = track.interpolation == "CUBICSPLINE";
    auto value_at = [&](size_t key, int part) {  // part: 0 in-tangent, 1 value, 2 out-tangent
        const size_t base = cubic ? (key * 3 + size_t(part)) * size_t(n) : key * size_t(n);
        return std::vector<double>(track.values.begin() + long(base), track.values.begin() + long(base) + n);
    };
    const size_t keys = track.times.size();
    if (time <= track.times.front()) return value_at(0, 1);
    if (time >= track.times.back()) return value_at(keys - 1, 1);
    const size_t k = size_t(std::upper_bound(track.times.begin(), track.times.end(), time) - track.times.begin()) - 1;
    const double t0 = track.times[k], t1 = track.times[k + 1];
    const double dt = t1 - t0;
    const double s = dt > 0.0 ? (time - t0) / dt : 0.0;
    if (track.interpolation == "STEP") return value_at(k, 1);

    std::vector<double> out(static_cast<size_t>(n));
    if (cubic) {
        const std::vector<double> v0 = value_at(k, 1), b0 = value_at(k, 2), a1 = value_at(k + 1, 0),
                                  v1 = value_at(k + 1, 1);
        const double s2 = s * s, s3 = s2 * s;
        for (int i = 0; i < n; ++i)
            out[i] = (2 * s3 - 3 * s2 + 1) * v0[i] + dt * (s3 - 2 * s2 + s) * b0[i] + (-2 * s3 + 3 * s2) * v1[i] +
                     dt * (s3 - s2) * a1[i];
        return out;
    }
    const std::vector<double> v0 = value_at(k, 1), v1 = value_at(k + 1, 1);
    if (track.path == TrsPath::Rotation) {
        const Quat q = shortest_slerp(Quat(v0[3], v0[0], v0[1], v0[2]), Quat(v1[3], v1[0], v1[1], v1[2]), s);
        return {q.x, q.y, q.z, q.w};
    }
    for (int i = 0; i < n; ++i) out[i] = v0[i] + (v1[i] - v0[i]) * s;
    return out;
}

void apply_track_value(const Track& track, const std::vector<double>& v, NodeTrs& trs) {
    switch (track.path) {
        case TrsPath::Translation:
            trs.translation = Vec3(v[0], v[1], v[2]);
            break;
        case TrsPath::Rotation: {
            const Quat q(v[3], v[0], v[1], v[2]);
            const double length = glm::length(q);
            if (length > 1e-12) trs.rotation = q / length;
            break;
        }
        case TrsPath::Scale:
            trs.scale = Vec3(v[0], v[1], v[2]);
            break;
    }
}

// Reads every TRS channel of the animation; "weights" channels are skipped.
Status read_tracks(const tinygltf::Model& model, const tinygltf::Animation& animation, std::vector<Track>& tracks) {
    for (size_t c = 0; c < animation.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string where = "animation channel " + std::to_string(c);
        Track track;
        if (channel.target_path == "translation")
            track.path = TrsPath::Translation;
        else if (channel.target_path == "rotation")
            track.path = TrsPath::Rotation;
        else if (channel.target_path == "scale")
            track.path = TrsPath::Scale;
        else
            continue;
        if (channel.target_node < 0 || channel.target_node >= static_cast<int>(model.nodes.size()))
            return model_error(where + ": expected a target node index, got " + std::to_string(channel.target_node));
        if (channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size()))
            return model_error(where + ": expected a sampler index, got " + std::to_string(channel.sampler));
        const tinygltf::AnimationSampler& sampler = animation.samplers[channel.sampler];
        track.node = channel.target_node;
        track.interpolation = sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation;
        if (track.interpolation != "LINEAR" && track.interpolation != "STEP" && track.interpolation != "CUBICSPLINE")
            return model_error(where + ": expected interpolation LINEAR, STEP or CUBICSPLINE, got " +
                               quote_token(track.interpolation));
        if (Status s = read_accessor(model, sampler.input, 1, track.times); !s)
            return model_error(where + " input: " + s.error().message);
        if (Status s = read_accessor(model, sampler.output, track.width(), track.values); !s)
            return model_error(where + " output: " + s.error().message);
        const size_t per_key = track.interpolation == "CUBICSPLINE" ? 3 : 1;
        if (track.values.size() != track.times.size() * per_key * size_t(track.width()))
            return model_error(where + ": expected " + std::to_string(track.times.size() * per_key) +
                               " output values, one per key time");
        for (size_t k = 1; k < track.times.size(); ++k)
            if (track.times[k] < track.times[k - 1]) return model_error(where + ": expected increasing key times");
        tracks.push_back(std::move(track));
    }
    return Ok{};
}

// Parent of every node, -1 for roots; fails on a node with two parents or a cycle.
Status node_parents(const tinygltf::Model& model, std::vector<int>& parents) {
    const int count = static_cast<int>(model.nodes.size());
    parents.assign(size_t(count), -1);
    for (int n = 0; n < count; ++n) {
        for (int child : model.nodes[n].children) {
            if (child < 0 || child >= count)
                return model_error("node " + std::to_string(n) + ": expected a child node index, got " +
                                   std::to_string(child));
            if (child == n) return model_error("the node hierarchy has a cycle through node " + std::to_string(n));
            if (parents[child] != -1) return model_error("node " + std::to_string(child) + " has more than one parent");
            parents[child] = n;
        }
    }
    // Walk up from each node; meeting a node of the current walk again means a cycle.
    std::vector<char> state(size_t(count), 0);  // 0 unseen, 1 on the current walk, 2 reaches a root
    std::vector<int> walk;
    for (int n = 0; n < count; ++n) {
        walk.clear();
        int p = n;
        for (; p >= 0 && state[p] == 0; p = parents[p]) {
            state[p] = 1;
            walk.push_back(p);
        }
        if (p >= 0 && state[p] == 1)
            return model_error("the node hierarchy has a cycle through node " + std::to_string(p));
        for (int w : walk) state[w] = 2;
    }
    return Ok{};
}

std::string unique_joint_name(const tinygltf::Node& node, int node_index, std::map<std::string, int>& used) {
    std::string base = node.name.empty() ? "node_" + std::to_string(node_index) : node.name;
    std::string name = base;
    for (int suffix = 2; used.count(name); ++suffix) name = base + "_" + std::to_string(suffix);
    used[name] = node_index;
    return name;
}

// The skin's joints as skeleton order: parents (nearest joint ancestors) before children.
struct JointLayout {
    std::vector<int> node_of_joint;  // skeleton joint -> node
    std::vector<int> parent;         // skeleton joint -> parent skeleton joint or -1
};

Status layout_joints(const tinygltf::Skin& skin, const std::vector<int>& node_parent, JointLayout& layout) {
    std::map<int, int> skin_slot;  // node -> position in skin.joints
    for (size_t i = 0; i < skin.joints.size(); ++i) {
        const int node = skin.joints[i];
        if (node < 0 || node >= static_cast<int>(node_parent.size()))
            return model_error("skin: expected a joint node index, got " + std::to_string(node));
        if (!skin_slot.emplace(node, static_cast<int>(i)).second)
            return model_error("skin: node " + std::to_string(node) + " is listed twice");
    }
    std::vector<int> joint_parent_slot(skin.joints.size(), -1);
    for (size_t i = 0; i < skin.joints.size(); ++i)
        for (int p = node_parent[skin.joints[i]]; p >= 0; p = node_parent[p])
            if (auto it = skin_slot.find(p); it != skin_slot.end()) {
                joint_parent_slot[i] = it->second;
                break;
            }
    // Depth-first, children in skin order; an explicit stack so deep chains cannot overflow.
    std::vector<std::vector<int>> child_slots(skin.joints.size());
    std::vector<int> stack;
    for (size_t i = skin.joints.size(); i-- > 0;) {
        if (joint_parent_slot[i] < 0)
            stack.push_back(static_cast<int>(i));
        else
            child_slots[joint_parent_slot[i]].push_back(static_cast<int>(i));
    }
    std::vector<int> skeleton_index(skin.joints.size(), -1);
    while (!stack.empty()) {
        const int slot = stack.back();
        stack.pop_back();
        const int parent_slot = joint_parent_slot[slot];
        skeleton_index[slot] = static_cast<int>(layout.node_of_joint.size());
        layout.node_of_joint.push_back(skin.joints[slot]);
        layout.parent.push_back(parent_slot < 0 ? -1 : skeleton_index[parent_slot]);
        for (auto it = child_slots[slot].rbegin(); it != child_slots[slot].rend(); ++it) stack.push_back(*it);
    }
    return Ok{};
}

// Global rigid transforms of every node for one set of local TRS values (scale dropped).
// `order` lists the nodes parents first (see parents_first_order).
void global_transforms(const std::vector<NodeTrs>& locals, const std::vector<int>& parents,
                       const std::vector<int>& order, std::vector<Rigid>& out) {
    out.resize(locals.size());
    for (int n : order) {
        const Rigid local{locals[n].translation, locals[n].rotation};
        out[n] = parents[n] < 0 ? local : compose(out[parents[n]], local);
    }
}

// Every node once, each after its parent (the hierarchy is known to be acyclic).
std::vector<int> parents_first_order(const std::vector<int>& parents) {
    std::vector<int> order;
    std::vector<char> placed(parents.size(), 0);
    std::vector<int> path;
    for (size_t start = 0; start < parents.size(); ++start) {
        path.clear();
        for (int n = static_cast<int>(start); n >= 0 && !placed[n]; n = parents[n]) path.push_back(n);
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
            placed[*it] = 1;
            order.push_back(*it);
        }
    }
    return order;
}

Rigid joint_local(const JointLayout& layout, const std::vector<Rigid>& globals, int joint) {
    const Rigid& own = globals[layout.node_of_joint[joint]];
    const int parent = layout.parent[joint];
    return parent < 0 ? own : relative(globals[layout.node_of_joint[parent]], own);
}

// The JSON text of a .gltf, or the JSON chunk of a .glb (as far as the bytes hold it).
std::string_view json_text(std::string_view bytes, bool binary) {
    if (!binary) return bytes;
    constexpr size_t kHeader = 12, kChunkHeader = 8;
    if (bytes.size() < kHeader + kChunkHeader) return {};
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + kHeader, sizeof length);
    return bytes.substr(kHeader + kChunkHeader, length);
}

// Size checks before tinygltf allocates anything (its JSON conversion recurses on nesting).
Status check_model_size(std::string_view bytes, const std::string& path, bool binary) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        return make_error(path, "expected a glTF file below 4 GB, got " + std::to_string(bytes.size()) + " bytes");
    const std::string_view json = json_text(bytes, binary);
    if (const std::optional<size_t> at = json_too_deep_at(json)) {
        const size_t offset = *at + size_t(json.data() - bytes.data());
        return make_error(path, "expected JSON nested at most " + std::to_string(kMaxJsonDepth) +
                                    " levels deep (at byte " + std::to_string(offset) + ")");
    }
    return Ok{};
}

// External buffers: regular files only (a FIFO or a device would block or never end), no
// larger than the limit read_text_file applies to the glTF itself.
bool read_external_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (err) *err += "cannot read buffer file " + path + ": not a regular file\n";
        return false;
    }
    std::string bytes;
    if (Status read = read_text_file(path, bytes); !read) {
        if (err) *err += read.error().to_string() + "\n";
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool external_file_exists(const std::string& path, void*) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

Result<tinygltf::Model> read_model(std::string_view bytes, const std::string& path,
                                   std::vector<std::string>& warnings) {
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    if (Status s = check_model_size(bytes, path, binary); !s) return s.error();
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(
        {&external_file_exists, &tinygltf::ExpandFilePath, &read_external_file, &tinygltf::WriteWholeFile, nullptr});
    // Textures are of no use to a skeleton; skip decoding them.
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*,
                             int, void*) { return true; },
                          nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), base_dir)
               : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                            base_dir);
    auto trimmed = [](std::string s) {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        return s;
    };
    if (!ok) {
        std::string message =
            "expected a valid glTF 2.0 file: " + (err.empty() ? std::string("tinygltf failed") : trimmed(err));
        if (!warn.empty()) message += " (warnings: " + trimmed(warn) + ")";
        // The JSON parser's message carries the position: "parse error at line 1, column 33".
        int line = 0, column = 0;
        if (const size_t at = err.find("at line ");
            at != std::string::npos && std::sscanf(err.c_str() + at, "at line %9d, column %9d", &line, &column) != 2) {
            line = column = 0;
        }
        return make_error(path, message, line, column);
    }
    if (!warn.empty()) warnings.push_back(format_warning(path, "tinygltf: " + trimmed(warn)));
    return model;
}

// Builds the skeleton and frame image from sampled joint-local transforms.
Motion build_motion(const tinygltf::Model& model, const JointLayout& layout, const std::vector<Rigid>& rest_locals,
                    const std::vector<std::vector<Rigid>>& frames, double fps) {
    const RotationOrder order{{Axis::Z, Axis::Y, Axis::X}};
    const int joint_count = static_cast<int>(layout.node_of_joint.size());
    Motion motion;
    std::map<std::string, int> used_names;
    for (int j = 0; j < joint_count; ++j) {
        Joint joint;
        const int node = layout.node_of_joint[j];
        joint.name = unique_joint_name(model.nodes[node], node, used_names);
        joint.parent = layout.parent[j];
        joint.offset = rest_locals[j].translation;
        joint.rotation_order = order;
        bool moves = joint.parent < 0;
        for (size_t t = 0; t < frames.size() && !moves; ++t)
            moves = glm::length(frames[t][j].translation - joint.offset) > kMovingTolerance;
        if (moves) joint.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
        joint.channels.insert(joint.channels.end(),
                              {ChannelType::Zrotation, ChannelType::Yrotation, ChannelType::Xrotation});
        motion.skeleton.joints.push_back(std::move(joint));
    }
    motion.skeleton.assign_columns();

    motion.frames.resize(Eigen::Index(frames.size()), motion.skeleton.channel_count());
    std::vector<Vec3> previous_angles(static_cast<size_t>(joint_count), Vec3(0.0));
    for (size_t t = 0; t < frames.size(); ++t) {
        for (int j = 0; j < joint_count; ++j) {
            const Joint& joint = motion.skeleton.joints[j];
            const Rigid& local = frames[t][j];
            int column = joint.first_column;
            if (joint.has_position_channels())
                for (int a = 0; a < 3; ++a) motion.frames(Eigen::Index(t), column++) = local.translation[a];
            const Vec3 angles = quat_to_euler(order, local.rotation, previous_angles[j]);
            previous_angles[j] = angles;
            for (int a = 0; a < 3; ++a) motion.frames(Eigen::Index(t), column++) = angles[a];
        }
    }
    motion.fps = fps;
    motion.unit = LengthUnit::metres();
    motion.up_axis = UpAxis::Y;
    motion.source_format = "gltf";
    motion.unwrap_angles();
    return motion;
}

}  // namespace

Result<Motion> load_gltf(const std::string& path, const GltfImportOptions& options) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return make_error(path, "cannot open file: no such file");
    std::string bytes;
    if (Status read = read_text_file(path, bytes); !read) return read.error();
    return parse_gltf(bytes, path, options);
}

Result<Motion> parse_gltf(std::string_view bytes, const std::string& path, const GltfImportOptions& options) {
    if (!(options.fps > 0.0) || !std::isfinite(options.fps))
        return make_error(path, "expected a positive sampling rate (fps)");
    std::vector<std::string> warnings;
    Result<tinygltf::Model> loaded = read_model(bytes, path, warnings);
    if (!loaded) return loaded.error();
    const tinygltf::Model& model = loaded.value();

    if (model.skins.empty()) return make_error(path, "expected a skin: the file has none");
    if (options.skin < 0 || options.skin >= static_cast<int>(model.skins.size()))
        return make_error(path, "expected a skin index below " + std::to_string(model.skins.size()) + ", got " +
                                    std::to_string(options.skin));
    if (model.animations.empty()) return make_error(path, "expected an animation: the file has none");
    if (options.animation < 0 || options.animation >= static_cast<int>(model.animations.size()))
        return make_error(path, "expected an animation index below " + std::to_string(model.animations.size()) +
                                    ", got " + std::to_string(options.animation));
    const tinygltf::Skin& skin = model.skins[options.skin];
    if (skin.joints.empty()) return make_error(path, "expected joints in skin " + std::to_string(options.skin));

    std::vector<int> parents;
    if (Status s = node_parents(model, parents); !s) return in_file(path, s);
    JointLayout layout;
    if (Status s = layout_joints(skin, parents, layout); !s) return in_file(path, s);
    std::vector<Track> tracks;
    if (Status s = read_tracks(model, model.animations[options.animation], tracks); !s) return in_file(path, s);
    if (tracks.empty())
        return make_error(
            path, "expected translation, rotation or scale channels in animation " + std::to_string(options.animation));

    double start = std::numeric_limits<double>::infinity(), end = -start;
    for (const Track& track : tracks) {
        start = std::min(start, track.times.front());
        end = std::max(end, track.times.back());
    }
    const double span_frames = (end - start) * options.fps;
    if (span_frames > double(kMaxSampledFrames))
        return make_error(path, "expected an animation shorter than 10 million frames at this fps");
    // Key times are floats: a last key a hundredth of a frame short still counts as that frame.
    const int frame_count = static_cast<int>(std::floor(span_frames + 0.01)) + 1;
    const long long joint_frames = (long long)frame_count * (long long)layout.node_of_joint.size();
    if (joint_frames > kMaxSampledJointFrames)
        return make_error(path, "expected at most " + std::to_string(kMaxSampledJointFrames) +
                                    " sampled joint transforms, got " + std::to_string(frame_count) + " frames x " +
                                    std::to_string(layout.node_of_joint.size()) + " joints (lower the fps?)");

    std::vector<NodeTrs> rest(model.nodes.size());
    for (size_t n = 0; n < model.nodes.size(); ++n) rest[n] = rest_trs(model.nodes[n]);

    // Which nodes matter: the joints and their ancestors (their transforms fold into the roots).
    std::vector<char> relevant(model.nodes.size(), 0);
    for (int node : layout.node_of_joint)
        for (int n = node; n >= 0 && !relevant[n]; n = parents[n]) relevant[n] = 1;
    std::vector<char> warned_scale(model.nodes.size(), 0);
    auto check_scale = [&](int node, const Vec3& scale) {
        if (!relevant[node] || warned_scale[node] || is_unit_scale(scale)) return;
        warned_scale[node] = 1;
        warnings.push_back(
            format_warning(path, "node " + std::to_string(node) +
                                     (model.nodes[node].name.empty() ? "" : " (" + model.nodes[node].name + ")") +
                                     ": non-unit scale ignored"));
    };
    for (size_t n = 0; n < rest.size(); ++n) check_scale(static_cast<int>(n), rest[n].scale);

    const std::vector<int> order = parents_first_order(parents);
    std::vector<Rigid> globals;
    global_transforms(rest, parents, order, globals);
    std::vector<Rigid> rest_locals(layout.node_of_joint.size());
    for (size_t j = 0; j < rest_locals.size(); ++j) rest_locals[j] = joint_local(layout, globals, static_cast<int>(j));

    std::vector<std::vector<Rigid>> frames(size_t(frame_count), std::vector<Rigid>(layout.node_of_joint.size()));
    std::vector<NodeTrs> locals;
    for (int t = 0; t < frame_count; ++t) {
        const double time = start + t / options.fps;
        locals = rest;
        for (const Track& track : tracks) apply_track_value(track, evaluate_track(track, time), locals[track.node]);
        for (const Track& track : tracks)
            if (track.path == TrsPath::Scale) check_scale(track.node, locals[track.node].scale);
        global_transforms(locals, parents, order, globals);
        for (size_t j = 0; j < layout.node_of_joint.size(); ++j)
            frames[t][j] = joint_local(layout, globals, static_cast<int>(j));
    }

    Motion motion = build_motion(model, layout, rest_locals, frames, options.fps);
    motion.warnings = std::move(warnings);
    if (Status valid = motion.validate(); !valid)
        return make_error(path, "expected a well-formed skeleton: " + valid.error().message);
    return motion;
}

}  // namespace motex
