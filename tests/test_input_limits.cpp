// Untrusted sizes and nesting depth (issue 5): hierarchies 100000 deep load, run FK and write
// without overflowing the stack, and sizes a file claims (frames, channels, accessor counts,
// buffer lengths, JSON nesting) are refused with a clear error before anything is allocated.
#include <catch2/catch.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/fk.h"
#include "core/io/asf_amc.h"
#include "core/io/bvh.h"
#include "core/io/gltf.h"
#include "core/io/json_limits.h"

using namespace motex;

namespace {

constexpr int kDeep = 100000;

// ROOT + kDeep nested JOINTs, each 1 unit above its parent, and an End Site; one frame whose
// root stands at (5, 0, 0) and whose joints do not rotate.
std::string deep_bvh() {
    std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
    for (int i = 1; i <= kDeep; ++i)
        text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
    text += "End Site\n{\nOFFSET 0 2 0\n}\n";
    for (int i = 0; i <= kDeep; ++i) text += "}\n";
    text += "MOTION\nFrames: 1\nFrame Time: 0.033333\n5 0 0";
    for (int i = 1; i <= kDeep; ++i) text += " 0";
    return text + "\n";
}

// A chain root -> b1 -> ... -> b<kDeep>, each bone 1 unit along +Y, without dofs.
std::string deep_asf() {
    std::string text =
        ":version 1.10\n:name chain\n:units\n  length 1\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n"
        "  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n:bonedata\n";
    for (int i = 1; i <= kDeep; ++i)
        text += "begin\nname b" + std::to_string(i) + "\ndirection 0 1 0\nlength 1\naxis 0 0 0 XYZ\nend\n";
    text += ":hierarchy\nbegin\nroot b1\n";
    for (int i = 1; i < kDeep; ++i) text += "b" + std::to_string(i) + " b" + std::to_string(i + 1) + "\n";
    return text + "end\n";
}

// A glTF whose nodes form one chain of `nodes` joints, 1 m apart along +Y, with a single-key
// rotation animation on the first joint; `patch` edits the document before it is written.
std::string gltf_chain(int nodes, const std::function<void(nlohmann::json&)>& patch = {}) {
    using nlohmann::json;
    json doc;
    doc["asset"] = {{"version", "2.0"}};
    json node_list = json::array();
    json joints = json::array();
    for (int i = 0; i < nodes; ++i) {
        json node = {{"name", "n" + std::to_string(i)}, {"translation", {0, i == 0 ? 0 : 1, 0}}};
        if (i + 1 < nodes) node["children"] = {i + 1};
        node_list.push_back(std::move(node));
        joints.push_back(i);
    }
    doc["nodes"] = std::move(node_list);
    doc["skins"] = json::array({{{"joints", std::move(joints)}}});
    // One key time (0.0f) and one identity quaternion: 20 bytes.
    doc["buffers"] = json::array(
        {{{"byteLength", 20}, {"uri", "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAgD8="}}});
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 4}},
                                      {{"buffer", 0}, {"byteOffset", 4}, {"byteLength", 16}}});
    doc["accessors"] = json::array(
        {{{"bufferView", 0}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"}, {"min", {0}}, {"max", {0}}},
         {{"bufferView", 1}, {"componentType", 5126}, {"count", 1}, {"type", "VEC4"}}});
    doc["animations"] =
        json::array({{{"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}})},
                      {"samplers", json::array({{{"input", 0}, {"output", 1}}})}}});
    if (patch) patch(doc);
    return doc.dump();
}

}  // namespace

TEST_CASE("a BVH of 100000 nested joints loads, runs FK and writes back", "[limits][bvh]") {
    Result<Motion> motion = parse_bvh(deep_bvh(), "deep.bvh");
    REQUIRE(motion.ok());
    REQUIRE(motion->skeleton.joint_count() == kDeep + 2);  // joints and the end site
    CHECK(motion->channel_count() == 3 + kDeep);
    CHECK(motion->skeleton.joints.back().name == "j100000_end");

    const PoseTrack poses = forward_kinematics(*motion);
    const Vec3 tip = poses.frame(0).back().position;
    CHECK(tip.x == Approx(5.0));
    CHECK(tip.y == Approx(kDeep + 2.0));

    const std::string written = write_bvh(*motion);
    CHECK(written.size() < size_t(64) << 20);  // indents are capped, not 100000 tabs deep
    Result<Motion> back = parse_bvh(written, "deep-written.bvh");
    REQUIRE(back.ok());
    CHECK(back->skeleton.joint_count() == motion->skeleton.joint_count());
    CHECK(back->skeleton.joints[kDeep].parent == kDeep - 1);
}

TEST_CASE("an ASF chain of 100000 bones loads and its AMC frames run FK", "[limits][asf]") {
    Result<AsfSkeleton> asf = parse_asf(deep_asf(), "chain.asf");
    REQUIRE(asf.ok());
    REQUIRE(asf->skeleton.joint_count() == kDeep + 2);  // root, the bones, the last bone's end site
    CHECK(asf->skeleton.joints[kDeep].parent == kDeep - 1);

    Result<Motion> motion = parse_amc(":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 3 0 0 0\n", "chain.amc", *asf);
    REQUIRE(motion.ok());
    const PoseTrack poses = forward_kinematics(*motion);
    CHECK(poses.frame(0).back().position.y == Approx(double(kDeep)));
    CHECK(poses.frame(0).back().position.z == Approx(3.0));
}

TEST_CASE("a glTF node chain of 100000 joints loads without recursion", "[limits][gltf]") {
    Result<Motion> motion = parse_gltf(gltf_chain(kDeep), "chain.gltf");
    REQUIRE(motion.ok());
    REQUIRE(motion->skeleton.joint_count() == kDeep);
    CHECK(motion->frame_count() == 1);
    CHECK(motion->skeleton.joints.back().parent == kDeep - 2);
    const PoseTrack poses = forward_kinematics(*motion);
    CHECK(poses.frame(0).back().position.y == Approx(kDeep - 1.0));
}

TEST_CASE("JSON nested deeper than the limit is refused before any JSON library parses it", "[limits][gltf]") {
    const std::string deep = std::string(size_t(kDeep), '[') + std::string(size_t(kDeep), ']');
    CHECK(json_too_deep_at(deep) == std::optional<size_t>(kMaxJsonDepth));
    CHECK_FALSE(json_too_deep_at(std::string(kMaxJsonDepth, '{') + std::string(kMaxJsonDepth, '}')).has_value());
    CHECK_FALSE(json_too_deep_at("{\"a\": \"[[[[[[[[\\\"[[[[[\"}", 2).has_value());  // brackets in strings do not count

    REQUIRE(parse_gltf(gltf_chain(2), "chain.gltf").ok());  // the file without the deep "extras" loads
    std::string hostile = gltf_chain(2);
    hostile.insert(1, "\"extras\":" + deep + ",");
    Result<Motion> refused = parse_gltf(hostile, "deep.gltf");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("nested at most 128 levels") != std::string::npos);
}

TEST_CASE("sizes a BVH claims are checked against its length", "[limits][bvh]") {
    const std::string header = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\n";
    // The rows win: the claim sizes nothing (a capture stopped early keeps its rows).
    Result<Motion> frames = parse_bvh(header + "Frames: 2000000000\nFrame Time: 0.01\n1\n", "frames.bvh");
    REQUIRE(frames.ok());
    CHECK(frames->frame_count() == 1);
    CHECK(frames->warnings ==
          std::vector<std::string>{"frames.bvh:8:9: warning: Frames: says 2000000000 frames but the file holds 1 rows; "
                                   "using 1"});
    Result<Motion> none = parse_bvh(header + "Frames: 2000000000\nFrame Time: 0.01\n", "frames.bvh");
    REQUIRE_FALSE(none.ok());
    CHECK(none.error().message.find("expected a frame count the data can hold") != std::string::npos);
    CHECK(none.error().line == 8);

    Result<Motion> channels =
        parse_bvh("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1000000000 Xposition\n}\n", "channels.bvh");
    REQUIRE_FALSE(channels.ok());
    CHECK(channels.error().message == "expected 0 to 6 channels, found 1000000000");
}

TEST_CASE("accessor counts and buffer lengths a glTF claims are checked before allocation", "[limits][gltf]") {
    Result<Motion> count = parse_gltf(
        gltf_chain(2, [](nlohmann::json& doc) { doc["accessors"][1]["count"] = 4000000000LL; }), "count.gltf");
    REQUIRE_FALSE(count.ok());
    CHECK(count.error().message.find("out of range of its buffer view") != std::string::npos);

    Result<Motion> length = parse_gltf(
        gltf_chain(2, [](nlohmann::json& doc) { doc["buffers"][0]["byteLength"] = 4000000000LL; }), "length.gltf");
    REQUIRE_FALSE(length.ok());
    CHECK_FALSE(length.error().message.empty());

    Result<Motion> view = parse_gltf(
        gltf_chain(2, [](nlohmann::json& doc) { doc["bufferViews"][1]["byteLength"] = 4000000000LL; }), "view.gltf");
    REQUIRE_FALSE(view.ok());
    CHECK_FALSE(view.error().message.empty());
}

TEST_CASE("a long, wide glTF animation is refused before its samples are allocated", "[limits][gltf]") {
    // Two keys 100000 s apart: 3 million frames at 30 fps, times 1000 joints.
    auto two_distant_keys = [](nlohmann::json& doc) {
        doc["buffers"][0] = {
            {"byteLength", 40},
            {"uri", "data:application/octet-stream;base64,AAAAAABQw0cAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw=="}};
        doc["bufferViews"][0]["byteLength"] = 8;
        doc["bufferViews"][1] = {{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 32}};
        doc["accessors"][0]["count"] = 2;
        doc["accessors"][0]["max"] = {100000};
        doc["accessors"][1]["count"] = 2;
    };
    Result<Motion> wide = parse_gltf(gltf_chain(1000, two_distant_keys), "wide.gltf");
    REQUIRE_FALSE(wide.ok());
    CHECK(wide.error().message ==
          "expected at most 16777216 sampled joint transforms, got 3000001 frames x 1000 joints (lower the fps?)");

    GltfImportOptions slow;
    slow.fps = 0.01;  // 1001 frames of 2 joints is fine
    Result<Motion> narrow = parse_gltf(gltf_chain(2, two_distant_keys), "narrow.gltf", slow);
    REQUIRE(narrow.ok());
    CHECK(narrow->frame_count() == 1001);
}
