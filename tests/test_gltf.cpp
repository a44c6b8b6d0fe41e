#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/fk.h"
#include "core/io/bvh.h"
#include "core/io/gltf.h"
#include "core/io/text_scanner.h"
#include "support.h"

using namespace motex;
using motex::test::mocap;

namespace {

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

Motion load_or_fail(const std::string& path, double fps = 30.0) {
    GltfImportOptions options;
    options.fps = fps;
    Result<Motion> loaded = load_gltf(path, options);
    if (!loaded) FAIL(loaded.error().to_string());
    return std::move(loaded).value();
}

// ---- An independent reading of a glTF file: JSON + binary chunk (or external .bin), node
// matrices composed T * R * S, LINEAR channels only. It shares no code with core/io/gltf.cpp.
struct Reference {
    nlohmann::json doc;
    std::string bin;

    static Reference open(const std::string& path) {
        Reference ref;
        const std::string bytes = motex::test::read_file(path);
        if (bytes.compare(0, 4, "glTF") == 0) {
            uint32_t json_length = 0, bin_length = 0;
            std::memcpy(&json_length, bytes.data() + 12, 4);
            ref.doc = nlohmann::json::parse(bytes.substr(20, json_length));
            const size_t bin_header = 20 + json_length;
            std::memcpy(&bin_length, bytes.data() + bin_header, 4);
            ref.bin = bytes.substr(bin_header + 8, bin_length);
        } else {
            ref.doc = nlohmann::json::parse(bytes);
            const std::string uri = ref.doc["buffers"][0]["uri"];
            ref.bin = motex::test::read_file((std::filesystem::path(path).parent_path() / uri).string());
        }
        return ref;
    }

    std::vector<float> floats(int accessor_index) const {
        const auto& accessor = doc["accessors"][accessor_index];
        const auto& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
        const std::map<std::string, int> widths{{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
        const int n = widths.at(accessor["type"].get<std::string>());
        const size_t offset = view.value("byteOffset", 0) + accessor.value("byteOffset", 0);
        const size_t stride = view.value("byteStride", 4 * n);
        std::vector<float> out;
        for (int e = 0; e < accessor["count"].get<int>(); ++e)
            for (int c = 0; c < n; ++c) {
                float f;
                std::memcpy(&f, bin.data() + offset + e * stride + 4 * c, 4);
                out.push_back(f);
            }
        return out;
    }

    double start_time() const {
        double start = 1e30;
        for (const auto& sampler : doc["animations"][0]["samplers"])
            start = std::min(start, double(floats(sampler["input"])[0]));
        return start;
    }

    // Node TRS at `time` (rest values overridden by the first animation's channels).
    std::vector<Mat4> local_matrices(double time) const {
        const auto& nodes = doc["nodes"];
        std::vector<Vec3> t(nodes.size(), Vec3(0.0)), s(nodes.size(), Vec3(1.0));
        std::vector<Quat> r(nodes.size(), Quat(1, 0, 0, 0));
        std::vector<Mat4> matrix(nodes.size(), Mat4(1.0));
        std::vector<bool> has_matrix(nodes.size(), false);
        for (size_t n = 0; n < nodes.size(); ++n) {
            const auto& node = nodes[n];
            if (node.contains("matrix")) {
                has_matrix[n] = true;
                for (int i = 0; i < 16; ++i) matrix[n][i / 4][i % 4] = node["matrix"][i].get<double>();
            }
            if (node.contains("translation"))
                t[n] = Vec3(node["translation"][0], node["translation"][1], node["translation"][2]);
            if (node.contains("rotation"))
                r[n] = Quat(node["rotation"][3], node["rotation"][0], node["rotation"][1], node["rotation"][2]);
            if (node.contains("scale")) s[n] = Vec3(node["scale"][0], node["scale"][1], node["scale"][2]);
        }
        const auto& animation = doc["animations"][0];
        for (const auto& channel : animation["channels"]) {
            const auto& sampler = animation["samplers"][channel["sampler"].get<int>()];
            const std::vector<float> keys = floats(sampler["input"]);
            const std::vector<float> values = floats(sampler["output"]);
            const std::string path = channel["target"]["path"];
            const int node = channel["target"]["node"];
            const int n = path == "rotation" ? 4 : 3;
            size_t k = 0;
            while (k + 1 < keys.size() && keys[k + 1] <= time) ++k;
            const size_t k1 = std::min(k + 1, keys.size() - 1);
            const double u =
                (k1 == k || time <= keys[k]) ? 0.0 : std::min(1.0, (time - keys[k]) / (keys[k1] - keys[k]));
            auto at = [&](size_t key, int c) { return double(values[key * n + c]); };
            if (path == "rotation") {
                const Quat a(at(k, 3), at(k, 0), at(k, 1), at(k, 2)), b(at(k1, 3), at(k1, 0), at(k1, 1), at(k1, 2));
                r[node] = glm::slerp(glm::normalize(a), glm::normalize(b), u);
            } else {
                const Vec3 a(at(k, 0), at(k, 1), at(k, 2)), b(at(k1, 0), at(k1, 1), at(k1, 2));
                (path == "translation" ? t[node] : s[node]) = a + (b - a) * u;
            }
        }
        std::vector<Mat4> out(nodes.size());
        for (size_t n = 0; n < nodes.size(); ++n) {
            if (has_matrix[n])
                out[n] = matrix[n];
            else
                out[n] = glm::translate(Mat4(1.0), t[n]) * glm::mat4_cast(r[n]) * glm::scale(Mat4(1.0), s[n]);
        }
        return out;
    }

    // World position of node `target` at `time`.
    Vec3 world_position(int target, double time) const {
        const std::vector<Mat4> locals = local_matrices(time);
        std::vector<int> parent(locals.size(), -1);
        for (size_t n = 0; n < locals.size(); ++n)
            for (const auto& child : doc["nodes"][n].value("children", nlohmann::json::array()))
                parent[child.get<int>()] = int(n);
        Mat4 world(1.0);
        for (int n = target; n >= 0; n = parent[n]) world = locals[n] * world;
        return Vec3(world[3]);
    }
};

// FK world positions (metres, Y up) of every joint at frame t.
std::vector<Vec3> world_positions_metres(const Motion& motion, int t) {
    std::vector<JointTransform> world(static_cast<size_t>(motion.skeleton.joint_count()));
    world_transforms(motion.skeleton, frame_span(motion.frames, t), world);
    const Quat up = motion.up_axis == UpAxis::Z ? glm::angleAxis(radians(-90.0), Vec3(1, 0, 0)) : Quat(1, 0, 0, 0);
    std::vector<Vec3> out;
    for (const JointTransform& w : world) out.push_back(up * (w.position * motion.unit.metres_per_unit));
    return out;
}

// Largest distance, over every frame and joint (matched by name), between two motions' world positions.
double max_world_difference(const Motion& original, const Motion& reloaded) {
    double worst = 0.0;
    for (int t = 0; t < original.frame_count(); ++t) {
        const std::vector<Vec3> a = world_positions_metres(original, t);
        const std::vector<Vec3> b = world_positions_metres(reloaded, t);
        for (int j = 0; j < original.skeleton.joint_count(); ++j) {
            const std::optional<int> other = reloaded.skeleton.find(original.skeleton.joints[j].name);
            if (!other) return 1e30;
            worst = std::max(worst, glm::length(a[j] - b[*other]));
        }
    }
    return worst;
}

struct ValidatorSummary {
    int errors = -1, warnings = -1, infos = -1, hints = -1;
    std::string codes;  // the error and warning codes, for the failure message
};

// Runs tests/gltf_validate.mjs on `file`; FAILs (never skips) when node or the validator is missing.
ValidatorSummary validate(const std::string& file) {
    const std::string validator_dir = MOTEX_VALIDATOR_DIR;
    if (!std::filesystem::exists(validator_dir + "/node_modules/gltf-validator/package.json"))
        FAIL("the Khronos glTF validator is not installed in " << validator_dir << ": run bash scripts/setup.sh "
                                                               << MOTEX_BUILD_DIR);
    if (motex::test::run_command("command -v node").exit_code != 0) FAIL("node is not on PATH: run scripts/setup.sh");
    const std::string script = std::string(MOTEX_SOURCE_DIR) + "/tests/gltf_validate.mjs";
    const auto result =
        motex::test::run_command("node " + motex::test::shell_quote(script) + " --validator-dir " +
                                 motex::test::shell_quote(validator_dir) + " " + motex::test::shell_quote(file));
    INFO(result.err);
    REQUIRE((result.exit_code == 0 || result.exit_code == 1));
    const nlohmann::json report = nlohmann::json::parse(result.out);
    ValidatorSummary summary;
    summary.errors = report["issues"]["numErrors"];
    summary.warnings = report["issues"]["numWarnings"];
    summary.infos = report["issues"]["numInfos"];
    summary.hints = report["issues"]["numHints"];
    for (const auto& message : report["issues"]["messages"])
        if (message["severity"].get<int>() <= 1)
            summary.codes += message["code"].get<std::string>() + " at " + message.value("pointer", "") + ": " +
                             message["message"].get<std::string>() + "\n";
    CHECK(result.exit_code == (summary.errors > 0 ? 1 : 0));
    return summary;
}

void check_export_is_valid(const Motion& motion, const std::string& file) {
    const Status saved = save_gltf(motion, file);
    if (!saved) FAIL(saved.error().to_string());
    const ValidatorSummary summary = validate(file);
    INFO(file << "\n" << summary.codes);
    WARN("validator on " << std::filesystem::path(file).filename().string() << ": " << summary.errors << " errors, "
                         << summary.warnings << " warnings, " << summary.infos << " infos, " << summary.hints
                         << " hints");
    CHECK(summary.errors == 0);
    CHECK(summary.warnings == 0);
}

void check_round_trip(const Motion& original, const std::string& file) {
    REQUIRE(save_gltf(original, file));
    const Motion reloaded = load_or_fail(file, original.fps);
    REQUIRE(reloaded.frame_count() == original.frame_count());
    REQUIRE(reloaded.skeleton.joint_count() == original.skeleton.joint_count());
    CHECK(max_world_difference(original, reloaded) < 1e-4);
}

Motion load_bvh_or_fail(const std::string& relative) {
    Result<Motion> loaded = load_bvh(mocap(relative));
    if (!loaded) FAIL(loaded.error().to_string());
    return std::move(loaded).value();
}

double joint_value(const Motion& motion, const std::string& joint, ChannelType channel, int frame) {
    const int column = motion.column_of(*motion.skeleton.find(joint), channel);
    REQUIRE(column >= 0);
    return motion.frames(frame, column);
}

}  // namespace

TEST_CASE("load_gltf rejects bad input with errors naming the file", "[gltf]") {
    const std::string dir = motex::test::scratch_dir("gltf-invalid");

    SECTION("missing file") {
        const Result<Motion> r = load_gltf(dir + "/absent.glb");
        REQUIRE_FALSE(r);
        CHECK(r.error().file == dir + "/absent.glb");
        CHECK(r.error().to_string().find("absent.glb") != std::string::npos);
    }
    SECTION("bad JSON, forwarding tinygltf's message") {
        write_text(dir + "/bad.gltf", "{ \"asset\": { \"version\": \"2.0\" , ");
        const Result<Motion> r = load_gltf(dir + "/bad.gltf");
        REQUIRE_FALSE(r);
        CHECK(r.error().file == dir + "/bad.gltf");
        INFO(r.error().to_string());
        CHECK(r.error().message.find("parse error") != std::string::npos);
        CHECK(r.error().line == 1);
        CHECK(r.error().column == 33);
    }
    SECTION("truncated GLB") {
        const std::string bytes = motex::test::read_file(mocap("gltf/delfem2/RiggedSimple.glb"));
        write_text(dir + "/cut.glb", bytes.substr(0, bytes.size() / 2));
        REQUIRE_FALSE(load_gltf(dir + "/cut.glb"));
    }
    SECTION("no skin") {
        const Result<Motion> r = load_gltf(motex::test::data("gltf/no_skin.gltf"));
        REQUIRE_FALSE(r);
        CHECK(r.error().message.find("skin") != std::string::npos);
    }
    SECTION("no animation") {
        const Result<Motion> r = load_gltf(motex::test::data("gltf/no_animation.gltf"));
        REQUIRE_FALSE(r);
        CHECK(r.error().message.find("animation") != std::string::npos);
    }
    SECTION("accessor out of range of its buffer") {
        const Result<Motion> r = load_gltf(motex::test::data("gltf/accessor_out_of_range.gltf"));
        REQUIRE_FALSE(r);
        CHECK(r.error().to_string().find("accessor_out_of_range.gltf") != std::string::npos);
        CHECK(r.error().message.find("accessor 1") != std::string::npos);
    }
    SECTION("skin and animation indices out of range, bad fps") {
        GltfImportOptions options;
        options.skin = 3;
        CHECK_FALSE(load_gltf(motex::test::data("gltf/two_joints.gltf"), options));
        options = {};
        options.animation = -1;
        CHECK_FALSE(load_gltf(motex::test::data("gltf/two_joints.gltf"), options));
        options = {};
        options.fps = 0.0;
        CHECK_FALSE(load_gltf(motex::test::data("gltf/two_joints.gltf"), options));
    }
    SECTION("save_gltf refuses other extensions") {
        const Motion m = load_or_fail(motex::test::data("gltf/two_joints.gltf"));
        CHECK_FALSE(save_gltf(m, dir + "/out.fbx"));
        CHECK_FALSE(std::filesystem::exists(dir + "/out.fbx"));
    }
}

TEST_CASE("glTF samples import with the skin's joints and the sampled duration", "[gltf]") {
    const Motion cesium = load_or_fail(mocap("gltf/delfem2/CesiumMan.glb"));
    CHECK(cesium.skeleton.joint_count() == 19);
    CHECK(cesium.frame_count() == 61);  // 0 .. 2.0 s at 30 fps
    CHECK(cesium.fps == 30.0);
    CHECK(cesium.unit.metres_per_unit == 1.0);
    CHECK(cesium.up_axis == UpAxis::Y);
    CHECK(cesium.source_format == "gltf");
    CHECK(cesium.validate().ok());
    // One root (node 2, nameless in the file). Every joint rotates; besides the root, the
    // translation keys of nodes 3, 7, 11, 13 and 16 move 0.4 to 3 mm off their rest values.
    CHECK(cesium.skeleton.joints[0].name == "node_2");
    CHECK(cesium.skeleton.joints[0].parent == -1);
    int translating = 0;
    for (const Joint& joint : cesium.skeleton.joints) translating += joint.has_position_channels() ? 1 : 0;
    CHECK(translating == 6);
    CHECK(cesium.skeleton.find("node_12"));
    CHECK_FALSE(cesium.skeleton.joints[*cesium.skeleton.find("node_12")].has_position_channels());
    CHECK(cesium.skeleton.joints[*cesium.skeleton.find("node_11")].has_position_channels());
    CHECK(cesium.skeleton.channel_count() == 19 * 3 + 6 * 3);

    const Motion figure = load_or_fail(mocap("gltf/delfem2/RiggedFigure.glb"));
    CHECK(figure.skeleton.joint_count() == 19);
    CHECK(figure.frame_count() == 38);  // 1.25 s at 30 fps: 0, 1/30, ..., 37/30

    const Motion simple = load_or_fail(mocap("gltf/delfem2/RiggedSimple.glb"));
    CHECK(simple.skeleton.joint_count() == 2);
    CHECK(simple.frame_count() == 62);  // keys 0.0417 .. 2.0833 s: 2.0417 s -> 61 steps + 1

    const Motion cylinder = load_or_fail(mocap("gltf/glTF-Blender-IO/03_skinned_cylinder.gltf"));
    CHECK(cylinder.skeleton.joint_count() == 4);
    CHECK(cylinder.frame_count() == 61);
    CHECK(cylinder.skeleton.joints[0].name == "Joint_One");
    CHECK(cylinder.skeleton.joints[3].name == "Joint_Four");
    CHECK(cylinder.skeleton.joints[3].parent == 2);

    // The data-URI variants are the same assets.
    const Motion cesium_embedded = load_or_fail(mocap("gltf/ozz-animation/cesium_man.gltf"));
    REQUIRE(cesium_embedded.frames.rows() == cesium.frames.rows());
    REQUIRE(cesium_embedded.frames.cols() == cesium.frames.cols());
    CHECK((cesium_embedded.frames - cesium.frames).cwiseAbs().maxCoeff() < 1e-9);
    const Motion simple_embedded = load_or_fail(mocap("gltf/ozz-animation/rigged_simple.gltf"));
    CHECK(simple_embedded.frame_count() == 62);
    CHECK(simple_embedded.skeleton.joint_count() == 2);

    const Motion at_120 = load_or_fail(mocap("gltf/delfem2/CesiumMan.glb"), 120.0);
    CHECK(at_120.frame_count() == 241);
}

TEST_CASE("RiggedSimple world positions match a hand computation from its nodes", "[gltf]") {
    const Motion motion = load_or_fail(mocap("gltf/delfem2/RiggedSimple.glb"));
    // Node 0 is matrix [1 0 0 0, 0 0 -1 0, 0 1 0 0, 0 0 0 1] (column-major): (x, y, z) -> (x, z, -y).
    // Node 4 is an empty group. Joint node 2: T = (0, -3.156e-7, -4.18033), R = (-0.70474, 0, 0, -0.70947).
    // Joint node 3: T = (0, 4.18717, 0); rotation keys at 0.0417, 1.0417, 2.0833 s.
    auto y_up = [](const Vec3& p) { return Vec3(p.x, p.z, -p.y); };
    const Vec3 t2(0.0, -3.1560600177726883e-07, -4.1803297996521);
    const Quat r2(-0.7094652056694031, -0.7047404050827026, 0.0, 0.0);
    const Vec3 t3(0.0, 4.18717098236084, 0.0);
    const Quat r3_key1(-0.9559963345527649, 0.2933785021305084, -8.614854596089572e-05, -0.0002783441450446844);

    const Vec3 root = y_up(t2);
    const Vec3 joint3 = y_up(t2 + glm::normalize(r2) * t3);
    // The tip of bone 3 (a point 4.18717 along its local Y) at the middle key, frame 30 (t = 1.0417 s).
    const Vec3 tip_at_key1 = y_up(t2 + glm::normalize(r2) * (t3 + glm::normalize(r3_key1) * t3));

    std::vector<JointTransform> world(2);
    for (int t : {0, 30, 61}) {
        world_transforms(motion.skeleton, frame_span(motion.frames, t), world);
        CHECK(glm::length(world[0].position - root) < 1e-5);
        CHECK(glm::length(world[1].position - joint3) < 1e-5);
    }
    world_transforms(motion.skeleton, frame_span(motion.frames, 30), world);
    const Vec3 tip = world[1].position + world[1].rotation * t3;
    CHECK(glm::length(tip - tip_at_key1) < 1e-4);
    CHECK(root.y == Approx(-4.18033).margin(1e-5));  // the bone hangs 4.18 below the origin, bent at frame 30
    CHECK(glm::length(tip - joint3) == Approx(4.18717).epsilon(1e-5));
}

TEST_CASE("imported world positions match an independent evaluation of the node tree", "[gltf]") {
    struct Case {
        const char* file;
        std::vector<int> frames;
    };
    for (const Case& c :
         {Case{"gltf/delfem2/CesiumMan.glb", {0, 7, 33, 60}}, Case{"gltf/delfem2/RiggedFigure.glb", {0, 11, 37}},
          Case{"gltf/glTF-Blender-IO/03_skinned_cylinder.gltf", {0, 13, 45}}}) {
        INFO(c.file);
        const Motion motion = load_or_fail(mocap(c.file));
        const Reference ref = Reference::open(mocap(c.file));
        const std::vector<int> skin_joints = ref.doc["skins"][0]["joints"].get<std::vector<int>>();
        for (int t : c.frames) {
            const std::vector<Vec3> positions = world_positions_metres(motion, t);
            const double time = ref.start_time() + t / motion.fps;
            for (int node : skin_joints) {
                const std::string name = ref.doc["nodes"][node].value("name", "node_" + std::to_string(node));
                const std::optional<int> j = motion.skeleton.find(name);
                REQUIRE(j);
                INFO("frame " << t << " joint " << name);
                CHECK(glm::length(positions[*j] - ref.world_position(node, time)) < 1e-4);
            }
        }
    }
}

TEST_CASE("LINEAR, STEP and CUBICSPLINE samplers interpolate as the spec says", "[gltf]") {
    const std::string dir = motex::test::scratch_dir("gltf-interpolation");
    std::string linear_text = motex::test::read_file(motex::test::data("gltf/two_joints.gltf"));
    std::string step_text = linear_text;
    step_text.replace(step_text.find("\"LINEAR\""), 8, "\"STEP\"");
    write_text(dir + "/step.gltf", step_text);

    // A 90 degree turn about Y from t = 0 to 1, sampled at 4 fps: t = 0.25 is frame 1.
    const Motion linear = load_or_fail(motex::test::data("gltf/two_joints.gltf"), 4.0);
    const Motion step = load_or_fail(dir + "/step.gltf", 4.0);
    const Motion cubic = load_or_fail(motex::test::data("gltf/cubic_spline.gltf"), 4.0);
    REQUIRE(linear.frame_count() == 5);
    CHECK(joint_value(linear, "root", ChannelType::Yrotation, 1) == Approx(22.5).margin(1e-4));
    CHECK(joint_value(linear, "root", ChannelType::Yrotation, 4) == Approx(90.0).margin(1e-4));
    CHECK(joint_value(step, "root", ChannelType::Yrotation, 3) == Approx(0.0).margin(1e-9));
    CHECK(joint_value(step, "root", ChannelType::Yrotation, 4) == Approx(90.0).margin(1e-4));
    // Hermite with zero tangents at s = 0.25: weights 0.84375 / 0.15625, then normalized.
    const double expected = degrees(2.0 * std::atan2(0.15625 * 0.7071068, 0.84375 + 0.15625 * 0.7071068));
    CHECK(joint_value(cubic, "root", ChannelType::Yrotation, 1) == Approx(expected).margin(1e-3));
    CHECK(expected == Approx(13.21).margin(0.01));
    // The root keeps its rest translation; the unanimated child has no position channels.
    CHECK(joint_value(linear, "root", ChannelType::Yposition, 2) == Approx(1.0));
    CHECK_FALSE(linear.skeleton.joints[1].has_position_channels());
}

TEST_CASE("the validator harness reports the known problems of the original CesiumMan", "[gltf][validator]") {
    // COLLADA2GLTF's file has non-normalized skin weights (errors) and a skinned mesh on a
    // non-root node (a warning): proof that the checks below can fail.
    const ValidatorSummary summary = validate(mocap("gltf/delfem2/CesiumMan.glb"));
    CHECK(summary.errors == 210);
    CHECK(summary.warnings == 1);
    CHECK(summary.codes.find("NODE_SKINNED_MESH_NON_ROOT") != std::string::npos);
}

TEST_CASE("exported glTF samples pass the Khronos validator with no errors or warnings", "[gltf][validator]") {
    const std::string dir = motex::test::scratch_dir("gltf-export-samples");
    check_export_is_valid(load_or_fail(mocap("gltf/delfem2/CesiumMan.glb")), dir + "/cesium.glb");
    check_export_is_valid(load_or_fail(mocap("gltf/delfem2/CesiumMan.glb")), dir + "/cesium man.gltf");
    CHECK(std::filesystem::exists(dir + "/cesium man.bin"));
    check_export_is_valid(load_or_fail(mocap("gltf/delfem2/RiggedFigure.glb")), dir + "/figure.glb");
    check_export_is_valid(load_or_fail(mocap("gltf/delfem2/RiggedSimple.glb")), dir + "/simple.gltf");
    check_export_is_valid(load_or_fail(mocap("gltf/glTF-Blender-IO/03_skinned_cylinder.gltf")), dir + "/cylinder.glb");
}

TEST_CASE("exported .gltf has a relative .bin and the expected structure", "[gltf]") {
    const std::string dir = motex::test::scratch_dir("gltf-export-structure");
    const Motion motion = load_or_fail(mocap("gltf/delfem2/CesiumMan.glb"));
    REQUIRE(save_gltf(motion, dir + "/man.gltf"));
    const nlohmann::json doc = nlohmann::json::parse(motex::test::read_file(dir + "/man.gltf"));
    CHECK(doc["buffers"][0]["uri"] == "man.bin");
    CHECK(doc["buffers"][0]["byteLength"].get<size_t>() == std::filesystem::file_size(dir + "/man.bin"));
    CHECK(doc["nodes"].size() == 19 + 1);  // the joints and the mesh node
    CHECK(doc["skins"][0]["joints"].size() == 19);
    CHECK(doc["animations"][0]["channels"].size() == 19 + 6);  // a rotation per joint, 6 translations
    const auto& input = doc["accessors"][doc["animations"][0]["samplers"][0]["input"].get<int>()];
    CHECK(input["count"] == 61);
    CHECK(input["min"][0].get<double>() == 0.0);
    CHECK(input["max"][0].get<double>() == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("glTF round trip: export then import gives the same world positions", "[gltf]") {
    const std::string dir = motex::test::scratch_dir("gltf-round-trip");
    for (const char* file : {"gltf/delfem2/CesiumMan.glb", "gltf/delfem2/RiggedSimple.glb",
                             "gltf/glTF-Blender-IO/03_skinned_cylinder.gltf"}) {
        INFO(file);
        const Motion original = load_or_fail(mocap(file));
        check_round_trip(original, dir + "/round.glb");
        check_round_trip(original, dir + "/round.gltf");
    }
}

TEST_CASE("exported BVH clips pass the validator and round-trip in metres", "[gltf][validator][bvh]") {
    const std::string dir = motex::test::scratch_dir("gltf-export-bvh");
    struct Case {
        const char* file;
        const char* out;
    };
    for (const Case& c : {Case{"cmu-bvh/motion-viewer/07_05.bvh", "07_05.gltf"},
                          Case{"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", "bandai_walk.glb"},
                          Case{"bvh-dialects/games-105/walk_forward.bvh", "walk_forward.gltf"}}) {
        INFO(c.file);
        const Motion motion = load_bvh_or_fail(c.file);
        check_export_is_valid(motion, dir + "/" + c.out);
        const Motion reloaded = load_or_fail(dir + "/" + c.out, motion.fps);
        REQUIRE(reloaded.frame_count() == motion.frame_count());
        CHECK(reloaded.skeleton.joint_count() == motion.skeleton.joint_count());  // end sites become joints too
        CHECK(max_world_difference(motion, reloaded) < 1e-4);
    }
}

TEST_CASE("Z-up motions are exported Y up", "[gltf][bvh]") {
    const std::string dir = motex::test::scratch_dir("gltf-z-up");
    Motion motion = load_bvh_or_fail("bvh-dialects/games-105/walk_forward.bvh");
    motion.up_axis = UpAxis::Z;  // pretend the file was Z up: its height axis becomes -Z after conversion
    check_export_is_valid(motion, dir + "/z_up.glb");
    const Motion reloaded = load_or_fail(dir + "/z_up.glb", motion.fps);
    CHECK(max_world_difference(motion, reloaded) < 1e-4);
    std::vector<JointTransform> before(size_t(motion.skeleton.joint_count())),
        after(size_t(reloaded.skeleton.joint_count()));
    world_transforms(motion.skeleton, frame_span(motion.frames, 50), before);
    world_transforms(reloaded.skeleton, frame_span(reloaded.frames, 50), after);
    const double mpu = motion.unit.metres_per_unit;
    CHECK(after[0].position.y == Approx(before[0].position.z * mpu).margin(1e-5));
    CHECK(after[0].position.z == Approx(-before[0].position.y * mpu).margin(1e-5));
}

TEST_CASE("cyclic or shared node hierarchies are rejected", "[gltf]") {
    const std::string dir = motex::test::scratch_dir("gltf-cycle");
    nlohmann::json doc = nlohmann::json::parse(motex::test::read_file(motex::test::data("gltf/two_joints.gltf")));
    doc["nodes"][1]["children"] = {0};
    write_text(dir + "/cycle.gltf", doc.dump());
    const Result<Motion> cycle = load_gltf(dir + "/cycle.gltf");
    REQUIRE_FALSE(cycle);
    INFO(cycle.error().to_string());
    CHECK((cycle.error().message.find("cycle") != std::string::npos ||
           cycle.error().message.find("parent") != std::string::npos));
}

// Whatever motex writes, it reads back: joint names with odd characters, written as glTF
// and as BVH and read again, are the same names, or the writer refuses them with an error
// naming the joint (never a file the reader refuses, nor a crash on bytes JSON cannot hold).
TEST_CASE("joint names with odd characters survive glTF and BVH round trips, or are refused", "[gltf][bvh][names]") {
    const std::string dir = motex::test::scratch_dir("gltf-names");
    Result<Motion> loaded = load_bvh(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(loaded.ok());
    const Motion walk = std::move(loaded).value();
    // Any name: JSON escapes it. Printable names without braces or edge blanks: BVH too.
    const std::vector<std::pair<std::string, bool>> names = {
        {"Left Hand:1.2", true},
        {"JOINT", true},
        {"End Site", true},
        {"H\xc3\xbc"
         "fte",
         true},
        {"\xe6\x97\xa5\xe6\x9c\xac", true},
        {"q\"uote\\", true},
        {"#1 /x", true},
        {"a{b", false},
        {"b}", false},
        {"tab\there", false},
        {"vt\vx", false},
        {"ctl\x01", false},
        {" lead", false},
        {"trail ", false},
        {"line\nbreak", false},
    };
    for (const auto& [name, bvh_writable] : names) {
        INFO("name " << quote_token(name));
        Motion m = walk;
        m.frames.conservativeResize(5, Eigen::NoChange);
        m.skeleton.joints[3].name = name;
        for (const char* ext : {".glb", ".gltf"}) {
            const std::string path = dir + "/names" + ext;
            REQUIRE(save_gltf(m, path).ok());
            const Motion back = load_or_fail(path);
            REQUIRE(back.skeleton.joint_count() == m.skeleton.joint_count());
            CHECK(back.skeleton.find(name).has_value());  // the importer may order joints its own way
        }
        const Status bvh = check_bvh_writable(m);
        CHECK(bvh.ok() == bvh_writable);
        if (!bvh.ok()) {
            CHECK(bvh.error().message.find("joint name") == 0);
            continue;
        }
        Result<Motion> back = parse_bvh(write_bvh(m), "names.bvh");
        REQUIRE(back.ok());
        CHECK(back->skeleton.joints[3].name == name);
    }
    // Bytes that are not UTF-8 (a Latin-1 BVH name) cannot be a JSON string: refused by name.
    Motion latin = walk;
    latin.skeleton.joints[3].name =
        "H\xfc"
        "fte";
    const Status refused = save_gltf(latin, dir + "/latin.glb");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().to_string() ==
          dir + "/latin.glb: error: cannot write this motion as glTF: joint name 'H\\xfcfte' is not UTF-8");
    Motion nul = walk;
    nul.skeleton.joints[3].name = std::string("nu\0l", 4);
    CHECK(save_gltf(nul, dir + "/nul.glb").error().message ==
          "cannot write this motion as glTF: joint name 'nu\\x00l' holds a NUL byte");
    Motion unnamed = walk;
    unnamed.skeleton.joints[3].name.clear();
    CHECK(save_gltf(unnamed, dir + "/unnamed.glb").error().message ==
          "cannot write this motion as glTF: joint 3 has no name");
}
