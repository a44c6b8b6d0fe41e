#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/fk.h"
#include "core/io/bvh.h"
#include "core/io/text_scanner.h"
#include "support.h"

using namespace motex;

namespace {

Motion load_ok(const std::string& path) {
    Result<Motion> m = load_bvh(path);
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

Motion parse_ok(const std::string& text) {
    Result<Motion> m = parse_bvh(text, "mem.bvh");
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

Error parse_error(const std::string& text) {
    Result<Motion> m = parse_bvh(text, "mem.bvh");
    REQUIRE_FALSE(m.ok());
    return m.error();
}

std::string read_all(const std::string& path) {
    std::string text;
    REQUIRE(read_text_file(path, text).ok());
    return text;
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    for (size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == '\n') {
            lines.push_back(text.substr(start, i - start));
            start = i + 1;
        }
    return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

Vec3 world_position(const Motion& m, int frame, const std::string& joint) {
    std::vector<JointTransform> world(m.skeleton.joint_count());
    world_transforms(m.skeleton, frame_span(m.frames, frame), world);
    const std::optional<int> j = m.skeleton.find(joint);
    REQUIRE(j.has_value());
    return world[*j].position;
}

void check_vec(const Vec3& got, const Vec3& want, double tol = 1e-9) {
    CHECK(got.x == Approx(want.x).margin(tol));
    CHECK(got.y == Approx(want.y).margin(tol));
    CHECK(got.z == Approx(want.z).margin(tol));
}

std::vector<ChannelType> channels(std::initializer_list<const char*> names) {
    std::vector<ChannelType> out;
    for (const char* n : names)
        for (int c = 0; c < 6; ++c)
            if (std::string(channel_name(ChannelType(c))) == n) out.push_back(ChannelType(c));
    return out;
}

RotationOrder order(const char* name) {
    RotationOrder o;
    REQUIRE(RotationOrder::parse(name, o));
    return o;
}

// A 2-joint hierarchy with 9 channels; the error tests edit single lines of it.
const std::vector<std::string> kSmall = {
    "HIERARCHY",                                                                 // 1
    "ROOT Hips",                                                                 // 2
    "{",                                                                         // 3
    "\tOFFSET 0 0 0",                                                            // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",  // 5
    "\tJOINT Chest",                                                             // 6
    "\t{",                                                                       // 7
    "\t\tOFFSET 0 10 0",                                                         // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation",                              // 9
    "\t\tEnd Site",                                                              // 10
    "\t\t{",                                                                     // 11
    "\t\t\tOFFSET 0 5 0",                                                        // 12
    "\t\t}",                                                                     // 13
    "\t}",                                                                       // 14
    "}",                                                                         // 15
    "MOTION",                                                                    // 16
    "Frames: 2",                                                                 // 17
    "Frame Time: 0.01",                                                          // 18
    "1 2 3 0 0 0 10 20 30",                                                      // 19
    "4 5 6 0 0 0 10 20 30",                                                      // 20
};

std::string small_with(int line, const std::string& replacement) {
    std::vector<std::string> lines = kSmall;
    lines[line - 1] = replacement;
    return join_lines(lines);
}

std::string small_without(int line) {
    std::vector<std::string> lines = kSmall;
    lines.erase(lines.begin() + (line - 1));
    return join_lines(lines);
}

void check_error(const Error& e, int line, int column, const std::string& message) {
    INFO(e.to_string());
    CHECK(e.file == "mem.bvh");
    CHECK(e.line == line);
    CHECK(e.column == column);
    CHECK(e.message == message);
}

struct RealFile {
    const char* path;  // under shared/mocap, or absolute
    int frames;
    int joints;  // ROOT + JOINT
    int end_sites;
    int channels;
    double frame_time;
    size_t warnings;
};

// The README table (frames are data rows); /usr/share/assimp holds assimp's own copies.
const RealFile kRealFiles[] = {
    {"cmu-bvh/InverseKinematics/02_01.bvh", 343, 31, 7, 96, 0.008333, 0},
    {"cmu-bvh/assimp/01_01.bvh", 2752, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/bvh11/131_01.bvh", 994, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/bvh11/131_02.bvh", 1247, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/delfem2/walk.bvh", 344, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/02_03.bvh", 174, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/07_01.bvh", 317, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/07_03.bvh", 416, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/07_05.bvh", 518, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/09_06.bvh", 142, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/motion-viewer/09_12.bvh", 1919, 31, 7, 96, 0.0083333, 0},
    {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", 524, 31, 7, 96, 0.0083333, 0},
    {"bvh-dialects/assimp/Boxing_Toes.bvh", 3070, 21, 5, 66, 0.01, 1},
    {"bvh-dialects/bandai-namco/dataset-1_run_normal_001.bvh", 24, 22, 5, 132, 0.0333333, 0},
    {"bvh-dialects/bandai-namco/dataset-1_walk_normal_001.bvh", 195, 22, 5, 132, 0.0333333, 0},
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", 273, 22, 5, 132, 0.0333333, 0},
    {"bvh-dialects/bvh-matlab/louise.bvh", 2998, 18, 5, 57, 0.01, 0},
    {"bvh-dialects/games-105/walk_forward.bvh", 100, 20, 5, 63, 0.01, 0},
    {"bvh-dialects/pybvh/bvh_test2.bvh", 61, 23, 5, 72, 0.008333, 0},
    {"/usr/share/assimp/models/BVH/01_01.bvh", 2752, 31, 7, 96, 0.0083333, 0},
    {"/usr/share/assimp/models/BVH/01_03.bvh", 4511, 31, 7, 96, 0.0083333, 0},
    {"/usr/share/assimp/models/BVH/Boxing_Toes.bvh", 3070, 21, 5, 66, 0.01, 1},
};
const char* const kAssimpDir = "/usr/share/assimp/models/BVH";

std::string real_path(const RealFile& f) { return f.path[0] == '/' ? std::string(f.path) : test::mocap(f.path); }

double max_frame_difference(const Motion& a, const Motion& b) { return (a.frames - b.frames).cwiseAbs().maxCoeff(); }

}  // namespace

// ---------------------------------------------------------------------------------------
// Real files.

TEST_CASE("every real BVH loads with the README's frame, joint and channel counts", "[bvh][real]") {
    std::set<std::string> listed;
    for (const RealFile& f : kRealFiles) {
        const std::string path = real_path(f);
        if (f.path[0] == '/' && !std::filesystem::exists(path)) continue;  // assimp's package not installed
        INFO(path);
        listed.insert(std::filesystem::canonical(path).string());
        const Motion m = load_ok(path);
        CHECK(m.frame_count() == f.frames);
        CHECK(m.skeleton.animated_joint_count() == f.joints);
        CHECK(m.skeleton.joint_count() - m.skeleton.animated_joint_count() == f.end_sites);
        CHECK(m.channel_count() == f.channels);
        CHECK(m.fps == Approx(1.0 / f.frame_time).epsilon(1e-12));
        CHECK(m.warnings.size() == f.warnings);
        CHECK(m.source_format == "bvh");
        CHECK(m.validate().ok());
        CHECK(m.skeleton.joints[0].parent == -1);
    }
    // A .bvh added to the shared folders must be added to the table too.
    for (const std::string& dir : {test::mocap(""), std::string(kAssimpDir)}) {
        if (!std::filesystem::exists(dir)) continue;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
            if (entry.path().extension() == ".bvh") {
                INFO(entry.path().string());
                CHECK(listed.count(std::filesystem::canonical(entry.path()).string()) == 1);
            }
    }
    CHECK(listed.size() >= 19);
}

TEST_CASE("Boxing_Toes: the 3070 rows win over Frames: 3069, with a warning", "[bvh][real]") {
    const Motion m = load_ok(test::mocap("bvh-dialects/assimp/Boxing_Toes.bvh"));
    REQUIRE(m.frame_count() == 3070);
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].find("Boxing_Toes.bvh:128:12: warning:") != std::string::npos);
    CHECK(m.warnings[0].find("3069") != std::string::npos);
    CHECK(m.warnings[0].find("3070") != std::string::npos);
    CHECK(m.frames(3069, 65) == -1.277767);
    CHECK(m.unit.name == "cm");
    // Root Yrotation (column 5) wraps at +-180 in the file; imported, it is continuous.
    double max_step = 0.0, max_abs = 0.0;
    for (int t = 0; t < m.frame_count(); ++t) {
        max_abs = std::max(max_abs, std::abs(m.frames(t, 5)));
        if (t > 0) max_step = std::max(max_step, std::abs(m.frames(t, 5) - m.frames(t - 1, 5)));
    }
    CHECK(m.frames(0, 5) == Approx(179.842245));
    CHECK(max_step < 20.0);
    CHECK(max_abs > 180.0);
}

TEST_CASE("07_05: channel layout, values and names of the cgspeed conversion", "[bvh][real]") {
    const Motion m = load_ok(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    const Joint& hips = m.skeleton.joints[0];
    CHECK(hips.name == "Hips");
    CHECK(hips.channels == channels({"Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"}));
    CHECK(hips.rotation_order == order("ZYX"));
    for (const Joint& j : m.skeleton.joints)
        if (!j.is_end_site) CHECK(j.rotation_order == order("ZYX"));
    CHECK(m.frames(0, 0) == 7.4659);
    CHECK(m.frames(0, 1) == 15.9937);
    CHECK(m.frames(0, 2) == -36.7321);
    CHECK(m.frames(0, 9) == -21.0);
    CHECK(m.fps == Approx(1.0 / 0.0083333));
    CHECK(m.unit.name == "cmu");
    CHECK(m.up_axis == UpAxis::Y);

    const std::optional<int> toe_end = m.skeleton.find("LeftToeBase_end");
    REQUIRE(toe_end.has_value());
    const Joint& site = m.skeleton.joints[*toe_end];
    CHECK(site.is_end_site);
    CHECK(site.channels.empty());
    CHECK(m.skeleton.joints[site.parent].name == "LeftToeBase");
    CHECK(site.offset.z == 1.00661);
    // The hierarchy's order is kept: parents before children, columns contiguous.
    CHECK(m.skeleton.joints[1].name == "LHipJoint");
    CHECK(m.skeleton.joints[1].first_column == 6);
    CHECK(m.skeleton.joints[2].first_column == 9);
}

TEST_CASE("bvh11 mixes ZYX and ZXY joints in one file", "[bvh][real]") {
    const Motion m = load_ok(test::mocap("cmu-bvh/bvh11/131_01.bvh"));
    int zyx = 0, zxy = 0;
    for (const Joint& j : m.skeleton.joints) {
        if (j.is_end_site) continue;
        if (j.rotation_order == order("ZYX")) ++zyx;
        if (j.rotation_order == order("ZXY")) ++zxy;
    }
    CHECK(zyx == 19);
    CHECK(zxy == 12);
    const Joint& elbow = m.skeleton.joints[*m.skeleton.find("LeftElbow")];
    CHECK(elbow.channels == channels({"Zrotation", "Xrotation", "Yrotation"}));
    CHECK(elbow.rotation_order == order("ZXY"));
}

TEST_CASE("dialects: YXZ, 6 channels on every joint, exponents, CRLF", "[bvh][real]") {
    SECTION("pybvh bvh_test2 is YXZ everywhere") {
        const Motion m = load_ok(test::mocap("bvh-dialects/pybvh/bvh_test2.bvh"));
        for (const Joint& j : m.skeleton.joints)
            if (!j.is_end_site) CHECK(j.rotation_order == order("YXZ"));
        CHECK(m.frames(0, 0) == 148.829378);
    }
    SECTION("Bandai puts 6 channels on every joint and writes 5.1072e-06") {
        const Motion m = load_ok(test::mocap("bvh-dialects/bandai-namco/dataset-1_run_normal_001.bvh"));
        for (const Joint& j : m.skeleton.joints) {
            if (j.is_end_site) continue;
            CHECK(j.channels.size() == 6);
            CHECK(j.rotation_order == order("ZXY"));
        }
        CHECK(m.skeleton.joints[0].name == "joint_Root");
        CHECK(m.frames(0, 8) == 8.33909e-14);
        CHECK(m.frames(0, 13) == 5.1072e-06);
        CHECK(m.fps == Approx(30.0).epsilon(1e-5));
        // Its rest pose lies along X; the posed character is a 1.6 m person in centimetres.
        CHECK(m.unit.name == "cm");
        CHECK(m.unit.detected);
    }
    SECTION("louise is CRLF with spaces") {
        const Motion m = load_ok(test::mocap("bvh-dialects/bvh-matlab/louise.bvh"));
        CHECK(m.skeleton.joints[1].name == "Chest");
        CHECK(m.skeleton.joints[1].offset.y == 30.833075);
        CHECK(m.frames(0, 0) == 12.629708);
        CHECK(m.unit.name == "cm");
    }
    SECTION("games-105 is XYZ in metres, leading spaces on rows, CRLF") {
        const Motion m = load_ok(test::mocap("bvh-dialects/games-105/walk_forward.bvh"));
        CHECK(m.skeleton.joints[0].rotation_order == order("XYZ"));
        CHECK(m.frames(0, 0) == -2.417790);
        CHECK(m.unit.name == "m");
    }
    SECTION("delfem2 walk.bvh mixes CRLF and LF") {
        const Motion m = load_ok(test::mocap("cmu-bvh/delfem2/walk.bvh"));
        CHECK(m.frame_count() == 344);
        CHECK(m.skeleton.joints[0].name == "Hips");
    }
}

TEST_CASE("every imported rotation column is unwrapped", "[bvh][real]") {
    for (const char* path :
         {"bvh-dialects/assimp/Boxing_Toes.bvh", "cmu-bvh/bvh11/131_01.bvh", "bvh-dialects/bvh-matlab/louise.bvh"}) {
        INFO(path);
        const Motion m = load_ok(test::mocap(path));
        const std::vector<ColumnInfo> columns = m.columns();
        double worst = 0.0;
        for (int c = 0; c < m.channel_count(); ++c) {
            if (!is_rotation(columns[c].channel)) continue;
            for (int t = 1; t < m.frame_count(); ++t)
                worst = std::max(worst, std::abs(m.frames(t, c) - m.frames(t - 1, c)));
        }
        CHECK(worst <= 180.0);
    }
}

// ---------------------------------------------------------------------------------------
// Hand-made fixtures.

TEST_CASE("quirks: CR-only lines, names, two ROOTs, partial channels, end site names", "[bvh]") {
    const Motion m = load_ok(test::data("bvh/quirks_cr.bvh"));
    REQUIRE(m.skeleton.joint_count() == 6);
    const std::vector<Joint>& j = m.skeleton.joints;
    CHECK(j[0].name == "Body Root:1");
    CHECK(j[0].parent == -1);
    CHECK(j[0].offset == Vec3(0.5, 0.0, -0.25));
    CHECK(j[0].channels == channels({"Xposition", "Yposition", "Zposition", "Yrotation"}));
    CHECK(j[0].rotation_order == order("YXZ"));  // Y from the file, then X and Z appended
    CHECK(j[1].name == "mixamorig:Left Arm.001");
    CHECK(j[1].parent == 0);
    CHECK(j[1].channels.size() == 6);
    CHECK(j[1].rotation_order == order("ZYX"));
    CHECK(j[2].name == "mixamorig:Left Arm.001_end");
    CHECK(j[3].name == "mixamorig:Left Arm.001_end2");
    CHECK(j[3].offset == Vec3(0.0, 1.0, 0.0));
    CHECK((j[2].is_end_site && j[3].is_end_site && j[2].parent == 1 && j[3].parent == 1));
    CHECK(j[4].name == "prop");
    CHECK(j[4].parent == -1);
    CHECK(j[4].rotation_order == order("ZXY"));
    CHECK(j[4].first_column == 10);
    CHECK(j[5].name == "prop_end");

    REQUIRE(m.frame_count() == 2);
    REQUIRE(m.channel_count() == 12);
    CHECK(m.fps == 2.0);
    CHECK(m.frames(0, 9) == 5.1e-06);
    CHECK(m.frames(0, 11) == 0.25);
    CHECK(m.frames(1, 11) == 10.0);
    // 45 -> -170 and -170 -> 170 are unwrapped to the short way round.
    CHECK(m.frames(1, 3) == 190.0);
    CHECK(m.frames(1, 10) == -190.0);
    CHECK(m.warnings.empty());
}

TEST_CASE("end site names never collide with the file's own names", "[bvh]") {
    std::vector<std::string> lines = kSmall;
    lines[5] = "\tJOINT Hips_end";
    const Motion m = parse_ok(join_lines(lines));
    CHECK(m.skeleton.joints[1].name == "Hips_end");
    CHECK(m.skeleton.joints[2].name == "Hips_end_end");
    CHECK(m.validate().ok());
}

TEST_CASE("a Frames: count off by a little is a warning, and the rows win", "[bvh]") {
    const Motion more = parse_ok(small_with(17, "Frames: 1"));
    CHECK(more.frame_count() == 2);
    REQUIRE(more.warnings.size() == 1);
    CHECK(more.warnings[0] == "mem.bvh:17:9: warning: Frames: says 1 frames but the file holds 2 rows; using 2");
    const Motion fewer = parse_ok(small_with(17, "Frames: 3"));
    CHECK(fewer.frame_count() == 2);
    CHECK(fewer.warnings.size() == 1);
    // However many more it claims: a capture stopped early keeps what it holds.
    const Motion claims = parse_ok(small_with(17, "Frames: 1000000000000"));
    CHECK(claims.frame_count() == 2);
    REQUIRE(claims.warnings.size() == 1);
    CHECK(claims.warnings[0] ==
          "mem.bvh:17:9: warning: Frames: says 1000000000000 frames but the file holds 2 rows; using 2");
    // No final newline, blank lines between rows, a blank line after MOTION.
    std::string text = join_lines(kSmall);
    text.insert(text.find("Frames:"), "\n\n");
    text.insert(text.find("4 5 6"), "\n \t\n");
    text.pop_back();
    const Motion tolerant = parse_ok(text);
    CHECK(tolerant.frame_count() == 2);
    CHECK(tolerant.frames(1, 2) == 6.0);
    CHECK(tolerant.warnings.empty());
}

// ---------------------------------------------------------------------------------------
// Bad input: Error values with line and column.

TEST_CASE("bad BVH input gives errors with line and column", "[bvh][errors]") {
    check_error(parse_error(small_with(8, "\t\tOFFSET 0 abc 0")), 8, 12, "expected a number, found 'abc'");
    check_error(parse_error(small_without(7)), 7, 3, "expected '{' after JOINT 'Chest', found 'OFFSET'");
    check_error(parse_error(small_without(15)), 15, 1, "expected '}' to close joint 'Hips', found 'MOTION'");
    check_error(parse_error(small_with(9, "\t\tCHANNEL 3 Zrotation Xrotation Yrotation")), 9, 3,
                "expected OFFSET, CHANNELS, JOINT, End Site or '}', found 'CHANNEL'");
    check_error(parse_error(small_with(
                    5, "\tCHANNELS 7 Xposition Yposition Zposition Zrotation Xrotation Yrotation Xrotation")),
                5, 11, "expected 0 to 6 channels, found 7");
    check_error(parse_error(small_with(9, "\t\tCHANNELS 3 Zrotation Xrotation Zrotation")), 9, 34,
                "expected distinct channels, found 'Zrotation' twice in 'Chest'");
    check_error(parse_error(small_with(9, "\t\tCHANNELS 3 Zrotation Xrotation Wrotation")), 9, 34,
                "expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation), found "
                "'Wrotation'");
    check_error(parse_error(small_with(17, "Frames: -3")), 17, 9, "expected a frame count, found '-3'");
    check_error(parse_error(small_without(18)), 18, 1, "expected 'Frame Time:', found '1'");
    check_error(parse_error(small_with(18, "Frame Time: 0")), 18, 13, "expected a positive frame time, found '0'");
    check_error(parse_error(small_with(18, "Frame Time: nan")), 18, 13, "expected a positive frame time, found 'nan'");
    check_error(parse_error(small_with(18, "Frame Time: 1e-320")), 18, 13,
                "expected a positive frame time, found '1e-320'");
    check_error(parse_error(small_with(19, "1 2 3 0 0 0 10 20")), 19, 18, "expected 9 values in frame 1, found 8");
    check_error(parse_error(small_with(20, "4 5 6 0 0 0 10 20 30 40 50")), 20, 22,
                "expected 9 values in frame 2, found 11");
    check_error(parse_error(small_with(19, "1 2 3 0 0 0 10 2O 30")), 19, 16, "expected a number, found '2O'");
    check_error(parse_error(small_with(6, "\tJOINT Hips")), 6, 8,
                "expected a unique joint name, found 'Hips' a second time");
    check_error(parse_error(small_with(6, "\tJOINT")), 6, 7, "expected a joint name after JOINT");
    check_error(parse_error(small_with(12, "\t\t\tCHANNELS 0")), 12, 4,
                "expected OFFSET in the End Site of 'Chest', found 'CHANNELS'");
    check_error(parse_error(small_with(10, "\t\tEnd Sight")), 10, 7, "expected 'Site' after End, found 'Sight'");
    check_error(parse_error(small_with(2, "ROOT  ")), 2, 7, "expected a joint name after ROOT");
    check_error(parse_error(small_with(4, "\tOFFSET 0 0")), 5, 2, "expected a number, found 'CHANNELS'");
    check_error(parse_error(small_with(16, "MOTIONS")), 16, 1, "expected ROOT or MOTION, found 'MOTIONS'");
}

TEST_CASE("bad BVH input: empty, binary, truncated, hierarchy only", "[bvh][errors]") {
    check_error(parse_error(""), 1, 1, "expected HIERARCHY, found end of file");
    check_error(parse_error(" \r\n\t\n"), 3, 1, "expected HIERARCHY, found end of file");
    check_error(parse_error(std::string("\x7f"
                                        "ELF\x02\x01\x01\0\0\0\0",
                                        12)),
                1, 1, "expected HIERARCHY, found '\\x7fELF\\x02\\x01\\x01\\x00\\x00\\x00\\x00\\x00'");
    std::vector<std::string> hierarchy_only(kSmall.begin(), kSmall.begin() + 15);
    check_error(parse_error(join_lines(hierarchy_only)), 16, 1, "expected ROOT or MOTION, found end of file");
    std::vector<std::string> no_time(kSmall.begin(), kSmall.begin() + 17);
    check_error(parse_error(join_lines(no_time)), 18, 1, "expected 'Frame Time:', found end of file");
    check_error(parse_error("HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 1\n"), 2, 1, "expected ROOT before MOTION");
    // Frames: says data follows, but nothing does.
    std::vector<std::string> no_rows(kSmall.begin(), kSmall.begin() + 18);
    check_error(parse_error(join_lines(no_rows)), 17, 9,
                "expected a frame count the data can hold, found 2 frames but the file holds 0 rows");
}

TEST_CASE("a real file cut inside a row keeps the rows before it; a short row before others is an error",
          "[bvh][errors][cut]") {
    // 07_05's data starts at line 188; cut frame 12 (line 199) after its 40th value.
    const std::vector<std::string> lines = split_lines(read_all(test::mocap("cmu-bvh/motion-viewer/07_05.bvh")));
    std::vector<std::string> kept(lines.begin(), lines.begin() + 198);
    std::string row = lines[198];
    size_t cut = 0;
    for (int values = 0; values < 40; ++values) {
        cut = row.find_first_not_of(' ', cut);
        cut = row.find(' ', cut);
    }
    row.resize(cut);
    const Motion m = parse_ok(join_lines(kept) + row);
    CHECK(m.frame_count() == 11);
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] ==
          "mem.bvh:199: warning: the last frame is cut short (40 of 96 values); kept 11 frames (Frames: says 518)");
    // The same short row with a row after it is no cut: the file is broken.
    const Error e = parse_error(join_lines(kept) + row + "\n" + lines[199] + "\n");
    check_error(e, 199, int(row.size()) + 1, "expected 96 values in frame 12, found 40");
    // A value cut to a lone sign is a cut too, at the end of the file; not before other values.
    const Motion sign = parse_ok(join_lines(kept) + row + " -");
    CHECK(sign.frame_count() == 11);
    REQUIRE(sign.warnings.size() == 1);
    CHECK(sign.warnings[0].find("(40 of 96 values)") != std::string::npos);
    check_error(parse_error(join_lines(kept) + row + " - 1"), 199, int(row.size()) + 2, "expected a number, found '-'");
    // A cut that leaves no complete frame.
    check_error(parse_error(join_lines(std::vector<std::string>(lines.begin(), lines.begin() + 187)) + "1.5 2"), 188, 1,
                "expected at least one complete frame, the only frame is cut short (2 of 96 values)");
}

namespace {

// The values of a row cut at `length` bytes that the parser takes: its tokens, but a last
// one cut to a lone '-' is no number.
int values_before_cut(const std::string& row, size_t length) {
    int values = 0;
    const std::string part = row.substr(0, length);
    for (size_t at = part.find_first_not_of(' '); at != std::string::npos; at = part.find_first_not_of(' ', at)) {
        const size_t end = std::min(part.find(' ', at), part.size());
        if (part.substr(at, end - at) != "-") ++values;
        at = end;
    }
    return values;
}

}  // namespace

// Every cut inside the last two rows of 07_05 (518 rows): a cut row is left out with a
// warning at its line, a row followed by its line break is kept, a cut inside a row's last
// value (no line break yet) is taken for cut while Frames: promises more rows.
TEST_CASE("07_05 cut at every byte of its last two frames", "[bvh][cut]") {
    const std::string text = read_all(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(text.back() == '\n');
    const size_t last = text.rfind('\n', text.size() - 2) + 1;  // start of row 518
    const size_t second = text.rfind('\n', last - 2) + 1;       // start of row 517
    const int second_line = int(std::count(text.begin(), text.begin() + long(second), '\n')) + 1;
    const std::string second_row = text.substr(second, last - 1 - second);
    const std::string last_row = text.substr(last, text.size() - 1 - last);
    REQUIRE(second_row.back() != ' ');
    REQUIRE(parse_ok(text).frame_count() == 518);
    for (size_t cut = second; cut <= text.size(); ++cut) {
        INFO("cut at byte " << cut << " of " << text.size());
        const Motion m = parse_ok(text.substr(0, cut));
        if (cut == text.size()) {
            CHECK(m.frame_count() == 518);
            CHECK(m.warnings.empty());
            continue;
        }
        const bool in_last = cut > last;
        const std::string& row = in_last ? last_row : second_row;
        const size_t length = cut - (in_last ? last : second);
        const int values = values_before_cut(row, std::min(length, row.size()));
        if (in_last && values == 96) {
            // Inside the last value of the last row Frames: counts, a cut looks like a file
            // without a final line break: the row is kept.
            CHECK(m.frame_count() == 518);
            CHECK(m.warnings.empty());
            continue;
        }
        const int kept = in_last || cut == last ? 517 : 516;
        CHECK(m.frame_count() == kept);
        REQUIRE(m.warnings.size() == 1);
        if (cut == second || cut == last) {
            CHECK(m.warnings[0] == "mem.bvh:186:9: warning: Frames: says 518 frames but the file holds " +
                                       std::to_string(kept) + " rows; using " + std::to_string(kept));
            continue;
        }
        const std::string how =
            values == 96 ? "the file ends inside its last value" : std::to_string(values) + " of 96 values";
        CHECK(m.warnings[0] == "mem.bvh:" + std::to_string(in_last ? second_line + 1 : second_line) +
                                   ": warning: the last frame is cut short (" + how + "); kept " +
                                   std::to_string(kept) + " frames" + (in_last ? "" : " (Frames: says 518)"));
    }
}

TEST_CASE("hostile input neither hangs nor allocates by the header", "[bvh][errors]") {
    // Deep nesting is read without recursion.
    std::string deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    for (int i = 0; i < 20000; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
    const Error e = parse_error(deep);
    CHECK(e.message == "expected '}' to close joint 'j19999', found end of file");
    // Every prefix of a valid file fails cleanly or parses.
    const std::string text = join_lines(kSmall);
    for (size_t n = 0; n < text.size(); ++n) {
        Result<Motion> m = parse_bvh(std::string_view(text).substr(0, n), "mem.bvh");
        if (!m) CHECK(m.error().line > 0);
    }
}

// ---------------------------------------------------------------------------------------
// Forward kinematics on BVH data, against numbers worked out by hand.

TEST_CASE("FK on the two-joint fixture matches hand-computed positions", "[bvh][fk]") {
    const Motion m = load_ok(test::data("bvh/two_joints.bvh"));
    REQUIRE(m.frame_count() == 3);
    CHECK(m.fps == Approx(25.0));
    CHECK(m.skeleton.joints[0].rotation_order == order("ZXY"));
    CHECK(m.skeleton.joints[1].rotation_order == order("XYZ"));
    // Frame 0: root at (1,2,3) turned Rz(90); the arm (0,10,0) points along -X; its end
    // (0,5,0) goes through Rx(90) to (0,0,5), which Rz(90) keeps.
    check_vec(world_position(m, 0, "base"), Vec3(1, 2, 3));
    check_vec(world_position(m, 0, "arm"), Vec3(-9, 2, 3));
    check_vec(world_position(m, 0, "arm_end"), Vec3(-9, 2, 8));
    // Frame 1: root Ry(90) at the origin, arm Rz(-90): the end (0,5,0) -> (5,0,0) -> (0,0,-5).
    check_vec(world_position(m, 1, "arm"), Vec3(0, 10, 0));
    check_vec(world_position(m, 1, "arm_end"), Vec3(0, 10, -5));
    // Frame 2: "Xrotation Yrotation Zrotation" 90 0 90 is Rx(90)*Rz(90): (0,5,0) -> (-5,0,0)
    // -> (-5,0,0). The other order, Rz*Rx, would give (0,0,5).
    check_vec(world_position(m, 2, "arm_end"), Vec3(-5, 10, 0));
}

TEST_CASE("FK on 07_05 frame 0 (the T-pose) matches a hand sum of offsets", "[bvh][fk][real]") {
    const Motion m = load_ok(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    // Frame 0: Hips at (7.4659, 15.9937, -36.7321) unrotated; the only non-zero leg angle is
    // LeftUpLeg Zrotation -21 (RightUpLeg +21), so LeftFoot = hips + LHipJoint (0) +
    // LeftUpLeg offset + Rz(-21) * (LeftLeg offset + LeftFoot offset).
    const double c = std::cos(21.0 * kPi / 180.0), s = std::sin(21.0 * kPi / 180.0);
    const double lx = 2.36836 + 2.53268, ly = -6.50702 - 6.95849;
    const Vec3 left_foot(7.4659 + 1.85590 + (lx * c + ly * s), 15.9937 - 1.73949 + (-lx * s + ly * c),
                         -36.7321 + 0.84976);
    check_vec(world_position(m, 0, "LeftFoot"), left_foot, 1e-9);
    const Vec3 left_leg(7.4659 + 1.85590 + (2.36836 * c - 6.50702 * s),
                        15.9937 - 1.73949 + (-2.36836 * s - 6.50702 * c), -36.7321 + 0.84976);
    check_vec(world_position(m, 0, "LeftLeg"), left_leg, 1e-9);
    // The spine has zero angles in frame 0, so Neck is a plain sum of offsets; Neck turns
    // Xrotation -16 (channels "Zrotation Yrotation Xrotation" = 0 0 -16) before Neck1.
    const Vec3 neck(7.4659 + 0.0 - 0.01560 + 0.05490 + 0.0, 15.9937 + 2.23971 + 2.19225, -36.7321 - 0.03712 - 0.19086);
    CHECK(m.frames(0, m.skeleton.joints[*m.skeleton.find("Neck")].first_column + 2) == -16.0);
    check_vec(world_position(m, 0, "Neck"), neck, 1e-9);
    const double c16 = std::cos(-16.0 * kPi / 180.0), s16 = std::sin(-16.0 * kPi / 180.0);
    const Vec3 neck1 = neck + Vec3(-0.12403, 1.43168 * c16 - 0.27585 * s16, 1.43168 * s16 + 0.27585 * c16);
    check_vec(world_position(m, 0, "Neck1"), neck1, 1e-9);
}

// ---------------------------------------------------------------------------------------
// Export.

TEST_CASE("written BVH re-imports to the same skeleton and frame image", "[bvh][write][real]") {
    for (const char* path :
         {"cmu-bvh/motion-viewer/07_05.bvh", "cmu-bvh/bvh11/131_01.bvh",
          "bvh-dialects/bandai-namco/dataset-1_walk_normal_001.bvh", "bvh-dialects/bvh-matlab/louise.bvh",
          "bvh-dialects/pybvh/bvh_test2.bvh", "bvh-dialects/games-105/walk_forward.bvh"}) {
        INFO(path);
        const Motion original = load_ok(test::mocap(path));
        const std::string text = write_bvh(original);
        CHECK(text.find('\r') == std::string::npos);
        CHECK(text.rfind("HIERARCHY\nROOT ", 0) == 0);
        CHECK(text.find("\n\tOFFSET ") != std::string::npos);
        const Motion back = parse_ok(text);
        REQUIRE(back.skeleton.joint_count() == original.skeleton.joint_count());
        for (int j = 0; j < original.skeleton.joint_count(); ++j) {
            const Joint& a = original.skeleton.joints[j];
            const Joint& b = back.skeleton.joints[j];
            CHECK(a.name == b.name);
            CHECK(a.parent == b.parent);
            CHECK(a.offset == b.offset);  // exact: offsets are written to round-trip
            CHECK(a.channels == b.channels);
            CHECK(a.rotation_order == b.rotation_order);
            CHECK(a.is_end_site == b.is_end_site);
        }
        REQUIRE(back.frame_count() == original.frame_count());
        REQUIRE(back.channel_count() == original.channel_count());
        CHECK(max_frame_difference(back, original) <= 1e-6);
        CHECK(back.fps == Approx(original.fps).epsilon(1e-12));
        CHECK(write_bvh(back) == text);  // stable: writing what was read back changes nothing
    }
}

TEST_CASE("the writer keeps two ROOTs, partial channels and end sites", "[bvh][write]") {
    const Motion original = load_ok(test::data("bvh/quirks_cr.bvh"));
    const std::string text = write_bvh(original);
    CHECK(text.find(
              "ROOT prop\n{\n\tOFFSET 10.000000 0.000000 0.000000\n\tCHANNELS 2 Zrotation Xrotation\n\tEnd Site\n") !=
          std::string::npos);
    CHECK(text.find("\tJOINT mixamorig:Left Arm.001\n\t{\n") != std::string::npos);
    CHECK(text.find("Frames: 2\nFrame Time: 0.5\n") != std::string::npos);
    CHECK(text.find("0.500000 1.000000 2.000000 45.000000 ") != std::string::npos);
    const Motion back = parse_ok(text);
    CHECK(back.skeleton.joints[3].name == "mixamorig:Left Arm.001_end2");
    CHECK(back.skeleton.joints[4].parent == -1);
    CHECK(max_frame_difference(back, original) <= 1e-6);
}

TEST_CASE("the writer orders rotation channels by rotation_order and moves the values", "[bvh][write]") {
    // An ASF-style joint: channels listed X Y Z, composed Z*Y*X.
    Motion m;
    Joint root;
    root.name = "root";
    root.channels = channels({"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"});
    root.rotation_order = order("ZYX");
    Joint bone;
    bone.name = "bone";
    bone.parent = 0;
    bone.offset = Vec3(0, 1.0 / 3.0, 0);
    bone.channels = channels({"Xrotation", "Zrotation"});
    bone.rotation_order = order("ZYX");
    Joint tip;
    tip.name = "bone_end";
    tip.parent = 1;
    tip.offset = Vec3(0, 2, 0);
    tip.is_end_site = true;
    m.skeleton.joints = {root, bone, tip};
    m.skeleton.assign_columns();
    m.fps = 30.0;
    m.frames.resize(1, 8);
    m.frames << 1, 2, 3, 10, 20, 30, 40, 50;
    REQUIRE(check_bvh_writable(m).ok());

    const std::string text = write_bvh(m);
    CHECK(text.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n") != std::string::npos);
    CHECK(text.find("CHANNELS 2 Zrotation Xrotation\n") != std::string::npos);
    CHECK(text.find("OFFSET 0.000000 0.3333333333333333 0.000000\n") != std::string::npos);
    CHECK(text.find("\n1.000000 2.000000 3.000000 30.000000 20.000000 10.000000 50.000000 40.000000\n") !=
          std::string::npos);
    const Motion back = parse_ok(text);
    CHECK(back.skeleton.joints[1].offset == m.skeleton.joints[1].offset);
    check_vec(world_position(back, 0, "bone_end"), world_position(m, 0, "bone_end"), 1e-9);
}

TEST_CASE("save_bvh writes atomically and refuses what BVH cannot hold", "[bvh][write]") {
    const std::string dir = test::scratch_dir("bvh-save");
    const Motion m = load_ok(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    const std::string path = dir + "/out.bvh";
    REQUIRE(save_bvh(m, path).ok());
    const Motion back = load_ok(path);
    CHECK(back.frame_count() == 518);
    CHECK(max_frame_difference(back, m) <= 1e-6);
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);

    const Status missing_dir = save_bvh(m, dir + "/no/such/dir/out.bvh");
    CHECK_FALSE(missing_dir.ok());

    Motion with_axis = m;
    with_axis.skeleton.joints[3].axis = glm::angleAxis(0.5, Vec3(0, 0, 1));
    const std::string problem = check_bvh_writable(with_axis).error().message;
    CHECK(problem.find("non-identity axis") != std::string::npos);
    CHECK(problem.find("'" + m.skeleton.joints[3].name + "'") != std::string::npos);
    const Status refused = save_bvh(with_axis, dir + "/axis.bvh");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("non-identity axis") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/axis.bvh"));

    Motion bad_name = m;
    bad_name.skeleton.joints[2].name = "two\nlines";
    CHECK(check_bvh_writable(bad_name).error().message ==
          "joint name 'two\\x0alines' holds '\\x0a' (a BVH joint name holds no control characters or braces)");
}
