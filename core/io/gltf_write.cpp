// glTF 2.0 export (joint nodes, a skin, a bone mesh and one animation) through tinygltf; the
// import is gltf_read.cpp.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/fk.h"
#include "core/io/atomic_file.h"
#include "core/io/gltf.h"
#include "core/io/text_scanner.h"

namespace motex {

namespace {

// Z-up motions are turned to Y up by a -90 degree rotation about X: (x, y, z) -> (x, z, -y).
Quat up_conversion(const Motion& motion) {
    return motion.up_axis == UpAxis::Z ? glm::angleAxis(radians(-90.0), Vec3(1.0, 0.0, 0.0)) : Quat(1.0, 0.0, 0.0, 0.0);
}

// Appends typed data to the one binary buffer, one 4-byte-aligned buffer view per accessor.
class BufferBuilder {
public:
    explicit BufferBuilder(tinygltf::Model& model) : m_model(model) { m_model.buffers.assign(1, tinygltf::Buffer()); }

    int add_floats(const std::vector<float>& values, int type, bool with_bounds, int target = 0) {
        const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
        const int view = add_view(values.data(), values.size() * sizeof(float), target);
        tinygltf::Accessor accessor;
        accessor.bufferView = view;
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.type = type;
        accessor.count = values.size() / size_t(components);
        if (with_bounds) {
            accessor.minValues.assign(size_t(components), std::numeric_limits<double>::infinity());
            accessor.maxValues.assign(size_t(components), -std::numeric_limits<double>::infinity());
            for (size_t i = 0; i < values.size(); ++i) {
                const size_t c = i % size_t(components);
                accessor.minValues[c] = std::min(accessor.minValues[c], double(values[i]));
                accessor.maxValues[c] = std::max(accessor.maxValues[c], double(values[i]));
            }
        }
        m_model.accessors.push_back(std::move(accessor));
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

    // Unsigned joint indices, VEC4: bytes when they fit, shorts otherwise.
    int add_joint_indices(const std::vector<int>& values, int max_index) {
        const bool bytes = max_index < 256;
        std::vector<unsigned char> raw;
        for (int v : values) {
            if (bytes)
                raw.push_back(static_cast<unsigned char>(v));
            else {
                const uint16_t s = static_cast<uint16_t>(v);
                raw.push_back(static_cast<unsigned char>(s & 0xff));
                raw.push_back(static_cast<unsigned char>(s >> 8));
            }
        }
        const int view = add_view(raw.data(), raw.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
        tinygltf::Accessor accessor;
        accessor.bufferView = view;
        accessor.componentType = bytes ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE : TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        accessor.type = TINYGLTF_TYPE_VEC4;
        accessor.count = values.size() / 4;
        m_model.accessors.push_back(std::move(accessor));
        return static_cast<int>(m_model.accessors.size()) - 1;
    }

private:
    int add_view(const void* bytes, size_t size, int target) {
        std::vector<unsigned char>& data = m_model.buffers[0].data;
        while (data.size() % 4 != 0) data.push_back(0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = size;
        view.target = target;
        const unsigned char* p = static_cast<const unsigned char*>(bytes);
        data.insert(data.end(), p, p + size);
        m_model.bufferViews.push_back(std::move(view));
        return static_cast<int>(m_model.bufferViews.size()) - 1;
    }

    tinygltf::Model& m_model;
};

void push(std::vector<float>& out, const Vec3& v) {
    out.push_back(static_cast<float>(v.x));
    out.push_back(static_cast<float>(v.y));
    out.push_back(static_cast<float>(v.z));
}

// Any unit vector perpendicular to `d`.
Vec3 perpendicular(const Vec3& d) {
    const Vec3 helper = std::abs(d.y) < 0.9 ? Vec3(0.0, 1.0, 0.0) : Vec3(1.0, 0.0, 0.0);
    return glm::normalize(glm::cross(d, helper));
}

struct BoneMesh {
    std::vector<float> positions, normals;
    std::vector<int> joints;
    std::vector<float> weights;
};

// A flat-shaded octahedron from `a` to `b`, its waist at 15 % of the length, rigid to `joint`.
void add_bone(BoneMesh& mesh, const Vec3& a, const Vec3& b, double radius, int joint) {
    const Vec3 axis = glm::normalize(b - a);
    const Vec3 u = perpendicular(axis), v = glm::cross(axis, u);
    const Vec3 waist = a + (b - a) * 0.15;
    const Vec3 ring[4] = {waist + u * radius, waist + v * radius, waist - u * radius, waist - v * radius};
    auto triangle = [&](const Vec3& p0, const Vec3& p1, const Vec3& p2) {
        const Vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        for (const Vec3* p : {&p0, &p1, &p2}) {
            push(mesh.positions, *p);
            push(mesh.normals, n);
            mesh.joints.insert(mesh.joints.end(), {joint, 0, 0, 0});
            mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
        }
    };
    for (int i = 0; i < 4; ++i) {
        const Vec3& r0 = ring[i];
        const Vec3& r1 = ring[(i + 1) % 4];
        triangle(a, r1, r0);  // counter-clockwise seen from outside
        triangle(b, r0, r1);
    }
}

BoneMesh build_bone_mesh(const Skeleton& skeleton, const std::vector<Vec3>& rest_world) {
    BoneMesh mesh;
    double height = 0.0;
    for (const Vec3& p : rest_world) height = std::max(height, glm::length(p - rest_world[0]));
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const int parent = skeleton.joints[j].parent;
        if (parent < 0) continue;
        const double length = glm::length(rest_world[j] - rest_world[parent]);
        if (length < 1e-6) continue;
        add_bone(mesh, rest_world[parent], rest_world[j], std::min(0.12 * length, 0.05 * std::max(height, length)),
                 parent);
    }
    if (mesh.positions.empty()) {  // a lone joint or only zero-length bones: a small marker on the root
        const Vec3 root = rest_world[0];
        add_bone(mesh, root - Vec3(0.0, 0.05, 0.0), root + Vec3(0.0, 0.05, 0.0), 0.03, 0);
    }
    return mesh;
}

Result<tinygltf::Model> build_model(const Motion& motion) {
    const Skeleton& skeleton = motion.skeleton;
    const int joint_count = skeleton.joint_count();
    const double scale = motion.unit.metres_per_unit;
    const Quat up = up_conversion(motion);
    const Quat up_inverse = glm::conjugate(up);
    auto convert_point = [&](const Vec3& p) { return up * (p * scale); };
    auto convert_rotation = [&](const Quat& q) { return up * q * up_inverse; };

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "motex";
    BufferBuilder buffers(model);

    // Joint nodes: rest pose = offsets only (identity rotations), as the bind pose below.
    std::vector<Vec3> rest_world(static_cast<size_t>(joint_count));
    for (int j = 0; j < joint_count; ++j) {
        const Joint& joint = skeleton.joints[j];
        tinygltf::Node node;
        node.name = joint.name;
        const Vec3 offset = convert_point(joint.offset);
        node.translation = {offset.x, offset.y, offset.z};
        rest_world[j] = joint.parent < 0 ? offset : rest_world[joint.parent] + offset;
        if (joint.parent >= 0) model.nodes[joint.parent].children.push_back(j);
        model.nodes.push_back(std::move(node));
    }

    // Skin: inverse bind matrices undo each joint's rest world translation.
    tinygltf::Skin skin;
    skin.name = "skeleton";
    std::vector<float> inverse_binds;
    for (int j = 0; j < joint_count; ++j) {
        skin.joints.push_back(j);
        const float m[16] = {1,
                             0,
                             0,
                             0,
                             0,
                             1,
                             0,
                             0,
                             0,
                             0,
                             1,
                             0,
                             float(-rest_world[j].x),
                             float(-rest_world[j].y),
                             float(-rest_world[j].z),
                             1};
        inverse_binds.insert(inverse_binds.end(), m, m + 16);
    }
    skin.inverseBindMatrices = buffers.add_floats(inverse_binds, TINYGLTF_TYPE_MAT4, false);
    std::vector<int> roots;
    for (int j = 0; j < joint_count; ++j)
        if (skeleton.joints[j].parent < 0) roots.push_back(j);
    if (roots.size() == 1) skin.skeleton = roots[0];
    model.skins.push_back(std::move(skin));

    // The bone mesh sits on a root node of its own: a skinned mesh ignores its node's parents.
    const BoneMesh bones = build_bone_mesh(skeleton, rest_world);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] =
        buffers.add_floats(bones.positions, TINYGLTF_TYPE_VEC3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["NORMAL"] =
        buffers.add_floats(bones.normals, TINYGLTF_TYPE_VEC3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["JOINTS_0"] = buffers.add_joint_indices(bones.joints, joint_count - 1);
    primitive.attributes["WEIGHTS_0"] =
        buffers.add_floats(bones.weights, TINYGLTF_TYPE_VEC4, false, TINYGLTF_TARGET_ARRAY_BUFFER);
    tinygltf::Mesh mesh;
    mesh.name = "bones";
    mesh.primitives.push_back(std::move(primitive));
    model.meshes.push_back(std::move(mesh));
    tinygltf::Node mesh_node;
    mesh_node.name = "bones";
    mesh_node.mesh = 0;
    mesh_node.skin = 0;
    model.nodes.push_back(std::move(mesh_node));

    tinygltf::Scene scene;
    scene.nodes = roots;
    scene.nodes.push_back(joint_count);
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    // Animation: key times 0, 1/fps, ...; one rotation track per animated joint, translation
    // tracks for joints with position channels.
    const int frames = motion.frame_count();
    if (frames > 0) {
        std::vector<float> times(static_cast<size_t>(frames));
        for (int t = 0; t < frames; ++t) times[t] = static_cast<float>(t / motion.fps);
        tinygltf::Animation animation;
        animation.name = "motion";
        const int input = buffers.add_floats(times, TINYGLTF_TYPE_SCALAR, true);
        auto add_track = [&](int node, const char* path, const std::vector<float>& values, int type) {
            tinygltf::AnimationSampler sampler;
            sampler.input = input;
            sampler.output = buffers.add_floats(values, type, false);
            sampler.interpolation = "LINEAR";
            animation.samplers.push_back(std::move(sampler));
            tinygltf::AnimationChannel channel;
            channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
            channel.target_node = node;
            channel.target_path = path;
            animation.channels.push_back(std::move(channel));
        };
        for (int j = 0; j < joint_count; ++j) {
            const Joint& joint = skeleton.joints[j];
            if (joint.is_end_site || joint.channels.empty()) continue;
            std::vector<float> rotations, translations;
            Quat previous(1.0, 0.0, 0.0, 0.0);
            for (int t = 0; t < frames; ++t) {
                const JointTransform local = local_transform(joint, frame_span(motion.frames, t));
                Quat q = glm::normalize(convert_rotation(local.rotation));
                if (glm::dot(q, previous) < 0.0) q = -q;  // keep neighbours on one hemisphere for slerp
                previous = q;
                rotations.insert(rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
                if (joint.has_position_channels()) push(translations, convert_point(local.position));
            }
            add_track(j, "rotation", rotations, TINYGLTF_TYPE_VEC4);
            if (joint.has_position_channels()) add_track(j, "translation", translations, TINYGLTF_TYPE_VEC3);
        }
        if (!animation.channels.empty()) model.animations.push_back(std::move(animation));
    }
    return model;
}

// Whether `text` is well-formed UTF-8 (JSON strings must be; a Latin-1 BVH name is not):
// no overlong forms, surrogates or code points past U+10FFFF.
bool is_utf8(std::string_view text) {
    size_t i = 0;
    while (i < text.size()) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        size_t extra = 0;
        unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
        if (c < 0x80) {
            extra = 0;
        } else if (c >= 0xC2 && c <= 0xDF) {
            extra = 1;
        } else if (c >= 0xE0 && c <= 0xEF) {
            extra = 2;
            if (c == 0xE0) low = 0xA0;
            if (c == 0xED) high = 0x9F;
        } else if (c >= 0xF0 && c <= 0xF4) {
            extra = 3;
            if (c == 0xF0) low = 0x90;
            if (c == 0xF4) high = 0x8F;
        } else {
            return false;
        }
        if (text.size() - i <= extra) return false;
        for (size_t k = 1; k <= extra; ++k) {
            const unsigned char next = static_cast<unsigned char>(text[i + k]);
            if (k == 1 ? (next < low || next > high) : (next < 0x80 || next > 0xBF)) return false;
        }
        i += extra + 1;
    }
    return true;
}

// A node's name is a JSON string the reader gives back as it is; an empty one it would
// replace ("node_3"), JSON holds no bytes that are not UTF-8, and tinygltf ends a name at
// a NUL.
Status check_joint_names(const Skeleton& skeleton) {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const std::string& name = skeleton.joints[j].name;
        if (name.empty()) return engine_error("joint " + std::to_string(j) + " has no name");
        if (!is_utf8(name)) return engine_error("joint name " + quote_token(name) + " is not UTF-8");
        if (name.find('\0') != std::string::npos)
            return engine_error("joint name " + quote_token(name) + " holds a NUL byte");
    }
    return Ok{};
}

// Percent-encodes a file name for use as a relative URI.
std::string uri_encode(const std::string& name) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~')
            out += static_cast<char>(c);
        else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

Status save_gltf(const Motion& motion, const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext != ".gltf" && ext != ".glb") return make_error(path, "expected a file name ending in .gltf or .glb");
    if (motion.skeleton.joint_count() == 0) return make_error(path, "expected a motion with at least one joint");
    if (Status valid = motion.validate(); !valid)
        return make_error(path, "cannot export an invalid motion: " + valid.error().message);
    if (!(motion.fps > 0.0) || !(motion.unit.metres_per_unit > 0.0))
        return make_error(path, "expected a positive fps and length unit");

    if (Status names = check_joint_names(motion.skeleton); !names)
        return make_error(path, "cannot write this motion as glTF: " + names.error().message);
    Result<tinygltf::Model> built = build_model(motion);
    if (!built) return built.error();
    tinygltf::Model& model = built.value();
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;

    if (ext == ".glb") {
        if (!writer.WriteGltfSceneToStream(&model, stream, false, true))
            return make_error(path, "tinygltf could not serialize the model");
        return write_file_atomic(path, stream.str());
    }

    // .gltf: tinygltf's stream writer only embeds buffers as data URIs, so serialize without
    // the bytes and point the buffer at the .bin written beside the file.
    const std::filesystem::path bin_path = std::filesystem::path(path).replace_extension(".bin");
    std::vector<unsigned char> bin_bytes;
    bin_bytes.swap(model.buffers[0].data);
    if (!writer.WriteGltfSceneToStream(&model, stream, true, false))
        return make_error(path, "tinygltf could not serialize the model");
    nlohmann::json document = nlohmann::json::parse(stream.str(), nullptr, false);
    if (document.is_discarded() || !document.contains("buffers"))
        return make_error(path, "tinygltf produced unreadable JSON");
    document["buffers"][0] = {{"byteLength", bin_bytes.size()}, {"uri", uri_encode(bin_path.filename().string())}};

    if (Status written = write_file_atomic(
            bin_path.string(), std::string_view(reinterpret_cast<const char*>(bin_bytes.data()), bin_bytes.size()));
        !written)
        return written;
    return write_file_atomic(path, document.dump(1) + "\n");
}

}  // namespace motex
