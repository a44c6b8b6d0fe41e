#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "core/bake_axes.h"
#include "core/fk.h"
#include "core/io/asf_amc.h"
#include "core/io/bvh.h"
#include "core/io/motion_file.h"
#include "core/io/text_scanner.h"
#include "support.h"

using namespace motex;
using motex::test::data;
using motex::test::mocap;

namespace {

const Joint& joint_named(const Skeleton& skeleton, const std::string& name) {
    const std::optional<int> j = skeleton.find(name);
    REQUIRE(j.has_value());
    return skeleton.joints[*j];
}

int index_of(const Skeleton& skeleton, const std::string& name) {
    const std::optional<int> j = skeleton.find(name);
    REQUIRE(j.has_value());
    return *j;
}

double max_matrix_difference(const Quat& a, const Quat& b) {
    const glm::dmat3 ma = glm::mat3_cast(a);
    const glm::dmat3 mb = glm::mat3_cast(b);
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(ma[c][r] - mb[c][r]));
    return worst;
}

void check_vec(const Vec3& got, const Vec3& expected, double margin = 1e-9) {
    INFO("got (" << got.x << ", " << got.y << ", " << got.z << ") expected (" << expected.x << ", " << expected.y
                 << ", " << expected.z << ")");
    CHECK(glm::length(got - expected) < margin);
}

template <class T>
std::string error_of(const Result<T>& r) {
    return r.ok() ? std::string("(no error)") : r.error().to_string();
}

// REQUIRE(r.ok()) that shows the error when it fails.
#define REQUIRE_OK(r)      \
    do {                   \
        INFO(error_of(r)); \
        REQUIRE((r).ok()); \
    } while (false)

// Diagonal of the box holding every joint at every frame.
double clip_size(const PoseTrack& track) {
    Vec3 lo(1e300), hi(-1e300);
    for (int t = 0; t < track.frame_count(); ++t)
        for (int j = 0; j < track.joint_count(); ++j) {
            lo = glm::min(lo, track.at(t, j).position);
            hi = glm::max(hi, track.at(t, j).position);
        }
    return glm::length(hi - lo);
}

// The ASF bone whose rotation each joint of the 2008 cgspeed BVH conversion carries: a
// BVH joint sits at the start of the ASF bone of the same rotation.
const std::map<std::string, std::string> kAsfToBvh = {
    {"root", "Hips"},
    {"lhipjoint", "LHipJoint"},
    {"lfemur", "LeftUpLeg"},
    {"ltibia", "LeftLeg"},
    {"lfoot", "LeftFoot"},
    {"ltoes", "LeftToeBase"},
    {"rhipjoint", "RHipJoint"},
    {"rfemur", "RightUpLeg"},
    {"rtibia", "RightLeg"},
    {"rfoot", "RightFoot"},
    {"rtoes", "RightToeBase"},
    {"lowerback", "LowerBack"},
    {"upperback", "Spine"},
    {"thorax", "Spine1"},
    {"lowerneck", "Neck"},
    {"upperneck", "Neck1"},
    {"head", "Head"},
    {"lclavicle", "LeftShoulder"},
    {"lhumerus", "LeftArm"},
    {"lradius", "LeftForeArm"},
    {"lwrist", "LeftHand"},
    {"lhand", "LeftFingerBase"},
    {"lfingers", "LeftHandIndex1"},
    {"lthumb", "LThumb"},
    {"rclavicle", "RightShoulder"},
    {"rhumerus", "RightArm"},
    {"rradius", "RightForeArm"},
    {"rwrist", "RightHand"},
    {"rhand", "RightFingerBase"},
    {"rfingers", "RightHandIndex1"},
    {"rthumb", "RThumb"},
};

struct AmcClip {
    const char* amc;
    const char* asf;
    int frames;
};

const AmcClip kClips[] = {
    {"cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 316},
    {"cmu-amc/mocapPlayer/07_02-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 415},
    {"cmu-amc/mocapPlayer/07_04-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 449},
    {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 517},
    {"cmu-amc/mocapPlayer/07_06-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 417},
    {"cmu-amc/mocapPlayer/07_07-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 379},
    {"cmu-amc/mocapPlayer/07_08-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 362},
    {"cmu-amc/mocapPlayer/07_09-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 306},
    {"cmu-amc/mocapPlayer/07_10-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 301},
    {"cmu-amc/mocapPlayer/09_06-run.amc", "cmu-amc/mocapPlayer/09-run.asf", 141},
    {"cmu-amc/mocapPlayer/131_04-dance.amc", "cmu-amc/mocapPlayer/131-dance.asf", 1086},
    // No 02.asf exists; every CMU ASF shares bone names and dofs, so 02_xx plays on 12.asf.
    {"cmu-amc/mocapPlayer/02_01_walk.amc", "cmu-amc/mocap-roboschool-demo/12.asf", 343},
    {"cmu-amc/mocapPlayer/02_02-walk.amc", "cmu-amc/mocap-roboschool-demo/12.asf", 298},
    {"cmu-amc/mocap-roboschool-demo/02_01.amc", "cmu-amc/mocap-roboschool-demo/12.asf", 343},
};

const char* const kTinyAsf =
    ":units\n  length 1\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
    ":bonedata\n  begin\n    name a\n    direction 0 1 0\n    length 1\n    axis 0 0 0 XYZ\n    dof rx rz\n  end\n"
    ":hierarchy\n  begin\n    root a\n  end\n";

Result<Motion> tiny_amc(const std::string& text) {
    Result<AsfSkeleton> asf = parse_asf(kTinyAsf, "tiny.asf");
    REQUIRE_OK(asf);
    return parse_amc(text, "t.amc", *asf);
}

}  // namespace

TEST_CASE("a hand-made ASF maps bones to joints at their start", "[asf]") {
    Result<AsfSkeleton> asf = load_asf(data("asf/tiny.asf"));
    REQUIRE_OK(asf);
    const Skeleton& s = asf->skeleton;
    REQUIRE(s.joint_count() == 4);  // root, thigh, shin, shin_end
    CHECK(s.joints[0].name == "root");
    CHECK(s.joints[1].name == "thigh");
    CHECK(s.joints[2].name == "shin");
    CHECK(s.joints[3].name == "shin_end");
    CHECK(s.joints[3].is_end_site);
    CHECK(s.joints[3].parent == 2);
    check_vec(s.joints[1].offset, Vec3(0.0));             // root position
    check_vec(s.joints[2].offset, Vec3(0.0, -2.0, 0.0));  // thigh direction * length
    check_vec(s.joints[3].offset, Vec3(0.0, 0.0, 3.0));   // shin direction * length
    CHECK(s.channel_count() == 10);
    CHECK(s.joints[0].rotation_order.name() == "ZYX");
    CHECK(s.joints[2].rotation_order.name() == "ZYX");
    // axis 0 0 90: C = Rz(90) takes +X to +Y.
    check_vec(s.joints[1].axis * Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), 1e-12);
    REQUIRE(s.joints[2].limits.size() == 3);
    CHECK(s.joints[2].limits[0].min == -10.0);
    CHECK(s.joints[2].limits[0].max == 170.0);
    CHECK(std::isinf(s.joints[2].limits[1].max));
    CHECK(s.joints[2].limits[2].min == -45.0);
    CHECK(asf->mass == 2.5);
    CHECK(asf->unit.name == "cmu");
    CHECK(asf->unit.metres_per_unit == Approx(0.0254 / 0.45));
    CHECK(asf->warnings.empty());
}

TEST_CASE("a hand-made AMC gives the joint positions worked out by hand", "[asf][amc]") {
    Result<Motion> m = load_amc(data("asf/tiny.amc"), data("asf/tiny.asf"), 60.0);
    REQUIRE_OK(m);
    CHECK(m->frame_count() == 2);
    CHECK(m->fps == 60.0);
    CHECK(m->source_format == "asf/amc");
    CHECK(m->validate().ok());
    const PoseTrack track = forward_kinematics(*m);
    // Frame 1: thigh rx 90 inside Rz(90) is a 90 degree turn about +Y; the shin (0 0 3)
    // then points along +X.
    check_vec(track.at(0, 1).position, Vec3(1.0, 2.0, 3.0));
    check_vec(track.at(0, 2).position, Vec3(1.0, 0.0, 3.0));
    check_vec(track.at(0, 3).position, Vec3(4.0, 0.0, 3.0));
    // Frame 2: rest pose at the same root.
    check_vec(track.at(1, 3).position, Vec3(1.0, 0.0, 6.0));
}

TEST_CASE("radians in the ASF and the AMC become degrees", "[asf][amc]") {
    Result<AsfSkeleton> asf = load_asf(data("asf/tiny_radians.asf"));
    REQUIRE_OK(asf);
    CHECK_FALSE(asf->angles_in_degrees);
    CHECK(asf->skeleton.joints[1].limits[0].min == Approx(-180.0));
    CHECK(asf->skeleton.joints[1].limits[0].max == Approx(degrees(0.5)));
    CHECK(asf->skeleton.joints[2].limits[0].min == Approx(degrees(-10.0)));  // the radians file reads -10 as radians
    Result<Motion> m = load_amc(data("asf/tiny_radians.amc"), data("asf/tiny_radians.asf"));
    REQUIRE_OK(m);
    CHECK(m->frames(0, m->column_of(1, ChannelType::Xrotation)) == Approx(90.0));
    CHECK(m->frames(0, 0) == 1.0);  // positions untouched
    const PoseTrack track = forward_kinematics(*m);
    check_vec(track.at(0, 3).position, Vec3(4.0, 0.0, 3.0));
}

TEST_CASE("every CMU ASF loads with 30 bones, the root and 7 end sites", "[asf]") {
    const char* files[] = {"cmu-amc/mocapPlayer/07-walk.asf", "cmu-amc/mocapPlayer/09-run.asf",
                           "cmu-amc/mocapPlayer/131-dance.asf", "cmu-amc/mocap-roboschool-demo/12.asf"};
    for (const char* file : files) {
        INFO(file);
        Result<AsfSkeleton> asf = load_asf(mocap(file));
        REQUIRE_OK(asf);
        const Skeleton& s = asf->skeleton;
        CHECK(s.animated_joint_count() == 31);
        CHECK(s.joint_count() == 38);
        CHECK(s.channel_count() == 62);
        CHECK(s.validate().ok());
        CHECK(asf->unit.name == "cmu");
        CHECK(asf->warnings.empty());
        CHECK(joint_named(s, "lhipjoint").channels.empty());
        CHECK(joint_named(s, "ltoes_end").is_end_site);
    }
}

TEST_CASE("07-walk.asf: offsets, axes, orders and limits of the femur and foot", "[asf]") {
    Result<AsfSkeleton> asf = load_asf(mocap("cmu-amc/mocapPlayer/07-walk.asf"));
    REQUIRE_OK(asf);
    const Skeleton& s = asf->skeleton;
    const Joint& lfemur = joint_named(s, "lfemur");
    CHECK(s.joints[lfemur.parent].name == "lhipjoint");
    // The lhipjoint bone: direction 0.692024 -0.648617 0.316857, length 2.68184.
    check_vec(lfemur.offset, Vec3(0.692024, -0.648617, 0.316857) * 2.68184, 1e-12);
    check_vec(lfemur.axis * Vec3(1.0, 0.0, 0.0), Vec3(std::cos(radians(20.0)), std::sin(radians(20.0)), 0.0), 1e-12);
    CHECK(lfemur.rotation_order.name() == "ZYX");
    REQUIRE(lfemur.limits.size() == 3);
    CHECK(lfemur.limits[0].min == -160.0);
    CHECK(lfemur.limits[2].max == 70.0);
    const Joint& lfoot = joint_named(s, "lfoot");
    REQUIRE(lfoot.channels.size() == 2);
    CHECK(lfoot.channels[0] == ChannelType::Xrotation);
    CHECK(lfoot.channels[1] == ChannelType::Zrotation);
    CHECK(lfoot.rotation_order.name() == "ZXY");
    // The root's children start at the root position (0 0 0) and the thorax children at
    // the thorax tip.
    check_vec(joint_named(s, "lowerback").offset, Vec3(0.0));
    CHECK(s.joints[joint_named(s, "lclavicle").parent].name == "thorax");
    CHECK(glm::length(joint_named(s, "lclavicle").offset) == Approx(2.21).margin(0.01));
}

TEST_CASE("every CMU AMC loads with its frame count", "[amc]") {
    for (const AmcClip& clip : kClips) {
        INFO(clip.amc << " on " << clip.asf);
        Result<Motion> m = load_amc(mocap(clip.amc), mocap(clip.asf));
        REQUIRE_OK(m);
        CHECK(m->frame_count() == clip.frames);
        CHECK(m->channel_count() == 62);
        CHECK(m->fps == 120.0);
        CHECK(m->unit.name == "cmu");
        CHECK(m->up_axis == UpAxis::Y);
        CHECK(m->validate().ok());
        CHECK(m->warnings.empty());
    }
}

TEST_CASE("07_05-walk.amc frame 1 holds the file's values", "[amc]") {
    Result<Motion> m = load_amc(mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), mocap("cmu-amc/mocapPlayer/07-walk.asf"));
    REQUIRE_OK(m);
    const double root[] = {7.46593, 15.9937, -36.7321, 7.11356, 1.31487, -3.66776};
    for (int c = 0; c < 6; ++c) CHECK(m->frames(0, c) == root[c]);
    const int ltoes = index_of(m->skeleton, "ltoes");
    CHECK(m->frames(0, m->column_of(ltoes, ChannelType::Xrotation)) == -11.8487);
    const int lfoot = index_of(m->skeleton, "lfoot");
    CHECK(m->frames(0, m->column_of(lfoot, ChannelType::Zrotation)) == 8.34667);
}

TEST_CASE("the roboschool 02_01 (CRLF) equals mocapPlayer's LF copy on 12.asf", "[amc]") {
    Result<Motion> crlf =
        load_amc(mocap("cmu-amc/mocap-roboschool-demo/02_01.amc"), mocap("cmu-amc/mocap-roboschool-demo/12.asf"));
    Result<Motion> lf =
        load_amc(mocap("cmu-amc/mocapPlayer/02_01_walk.amc"), mocap("cmu-amc/mocap-roboschool-demo/12.asf"));
    REQUIRE_OK(crlf);
    REQUIRE_OK(lf);
    CHECK(crlf->frames == lf->frames);
    CHECK(crlf->frames(0, 0) == 10.4194);
    CHECK(crlf->frames(0, 5) == -3.00914);
}

TEST_CASE("07_05 AMC on 07-walk.asf agrees with the cgspeed 07_05.bvh", "[amc][bvh]") {
    Result<Motion> amc =
        load_amc(mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), mocap("cmu-amc/mocapPlayer/07-walk.asf"));
    REQUIRE_OK(amc);
    Result<Motion> bvh = load_bvh(mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE_OK(bvh);
    REQUIRE(bvh->frame_count() == amc->frame_count() + 1);  // the BVH starts with a T-pose

    const Skeleton& as = amc->skeleton;
    const Skeleton& bs = bvh->skeleton;
    std::vector<std::pair<int, int>> rotating;  // (ASF joint, BVH joint) of every bone with dofs
    for (const auto& [asf_name, bvh_name] : kAsfToBvh) {
        const int a = index_of(as, asf_name);
        const int b = index_of(bs, bvh_name);
        if (as.joints[a].has_rotation_channels()) rotating.emplace_back(a, b);
    }
    CHECK(rotating.size() == 29);  // 28 bones + root

    const char* legs[][2] = {{"root", "Hips"},       {"lfemur", "LeftUpLeg"},  {"ltibia", "LeftLeg"},
                             {"lfoot", "LeftFoot"},  {"ltoes", "LeftToeBase"}, {"rfemur", "RightUpLeg"},
                             {"rtibia", "RightLeg"}, {"rfoot", "RightFoot"},   {"rtoes", "RightToeBase"}};
    std::vector<std::pair<int, int>> leg_joints;
    for (const auto& pair : legs) leg_joints.emplace_back(index_of(as, pair[0]), index_of(bs, pair[1]));

    const PoseTrack asf_pose = forward_kinematics(*amc);
    const PoseTrack bvh_pose = forward_kinematics(*bvh);
    double worst_rotation = 0.0;
    double worst_position = 0.0;
    for (int t = 0; t < amc->frame_count(); ++t) {
        const auto amc_frame = frame_span(amc->frames, t);
        const auto bvh_frame = frame_span(bvh->frames, t + 1);
        for (const auto& [a, b] : rotating) {
            const Quat qa = local_transform(as.joints[a], amc_frame).rotation;
            const Quat qb = local_transform(bs.joints[b], bvh_frame).rotation;
            worst_rotation = std::max(worst_rotation, max_matrix_difference(qa, qb));
        }
        for (const auto& [a, b] : leg_joints)
            worst_position =
                std::max(worst_position, glm::length(asf_pose.at(t, a).position - bvh_pose.at(t + 1, b).position));
    }
    INFO("worst rotation-matrix entry difference " << worst_rotation << ", worst leg position difference "
                                                   << worst_position);
    CHECK(worst_rotation < 1e-4);
    CHECK(worst_position < 1e-3);
}

TEST_CASE("baking joint axes keeps FK of 07_05 and 131_04", "[bake]") {
    struct BakeClip {
        const char* amc;
        const char* asf;
        int frames;
        double max_step;  // degrees between frames in a baked rotation column
    };
    // 131_04's rthumb rz itself flips by about 180 degrees between frames 142 and 143 (and
    // twice more) in the AMC, so its baked angles step up to 177 degrees there.
    const BakeClip clips[] = {
        {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 517, 45.0},
        {"cmu-amc/mocapPlayer/131_04-dance.amc", "cmu-amc/mocapPlayer/131-dance.asf", 1086, 180.0}};
    for (const BakeClip& clip : clips) {
        INFO(clip.amc);
        Result<Motion> m = load_amc(mocap(clip.amc), mocap(clip.asf));
        REQUIRE_OK(m);
        const Motion baked = bake_joint_axes(*m);
        REQUIRE(baked.validate().ok());
        CHECK(baked.frame_count() == clip.frames);
        int baked_joints = 0;
        for (int j = 0; j < baked.skeleton.joint_count(); ++j) {
            const Joint& before = m->skeleton.joints[j];
            const Joint& after = baked.skeleton.joints[j];
            CHECK(is_identity_rotation(after.axis));
            if (is_identity_rotation(before.axis)) {
                CHECK(after.channels == before.channels);
                continue;
            }
            ++baked_joints;
            REQUIRE(after.channels.size() == 3);
            for (int k = 0; k < 3; ++k) CHECK(channel_axis(after.channels[k]) == after.rotation_order.axes[k]);
        }
        // The root, hip joints, spine, neck, head and clavicles have axis 0 0 0; the other
        // 20 bones (34 dofs) have an axis and get three channels each.
        CHECK(baked_joints == 20);
        CHECK(baked.channel_count() == 62 + 20 * 3 - 34);

        const PoseTrack before = forward_kinematics(*m);
        const PoseTrack after = forward_kinematics(baked);
        const double size = clip_size(before);
        double worst = 0.0;
        double worst_rotation = 0.0;
        for (int t = 0; t < before.frame_count(); ++t)
            for (int j = 0; j < before.joint_count(); ++j) {
                worst = std::max(worst, glm::length(before.at(t, j).position - after.at(t, j).position));
                worst_rotation =
                    std::max(worst_rotation, max_matrix_difference(before.at(t, j).rotation, after.at(t, j).rotation));
            }
        INFO("clip size " << size << ", worst position difference " << worst << ", worst rotation " << worst_rotation);
        CHECK(size > 10.0);
        CHECK(worst <= 1e-9 * size);
        CHECK(worst_rotation < 1e-9);
        // The baked angles are continuous: quat_to_euler follows the previous frame, so
        // no column jumps by a full turn (07_05's largest step is about 40 degrees).
        double worst_step = 0.0;
        for (int c = 0; c < baked.channel_count(); ++c)
            if (is_rotation(baked.column(c).channel) &&
                !is_identity_rotation(m->skeleton.joints[baked.column(c).joint].axis))
                for (int t = 1; t < baked.frame_count(); ++t)
                    worst_step = std::max(worst_step, std::abs(baked.frames(t, c) - baked.frames(t - 1, c)));
        INFO("worst baked step " << worst_step);
        CHECK(worst_step < clip.max_step);
    }
}

TEST_CASE("a joint with a non-identity axis and one dof bakes to three channels in ZYX", "[bake]") {
    Result<Motion> m = load_amc(data("asf/tiny.amc"), data("asf/tiny.asf"));
    REQUIRE_OK(m);
    const Motion baked = bake_joint_axes(*m);
    const Joint& thigh = baked.skeleton.joints[1];
    REQUIRE(thigh.channels.size() == 3);
    CHECK(thigh.rotation_order.name() == "ZYX");
    CHECK(thigh.channels[0] == ChannelType::Zrotation);
    CHECK(thigh.limits.empty());
    // thigh rx 90 inside Rz(90) is Ry(90): Z Y X angles 0 90 0.
    const int column = thigh.first_column;
    CHECK(baked.frames(0, column) == Approx(0.0).margin(1e-9));
    CHECK(baked.frames(0, column + 1) == Approx(90.0));
    CHECK(baked.frames(0, column + 2) == Approx(0.0).margin(1e-9));
    CHECK(baked.skeleton.joints[2].channels == m->skeleton.joints[2].channels);  // identity axis: kept
}

TEST_CASE("invalid ASF input is an error with line and column", "[asf][invalid]") {
    SECTION("empty") {
        Result<AsfSkeleton> r = parse_asf("  \n\n", "e.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("empty") != std::string::npos);
    }
    SECTION("binary junk") {
        const std::string junk(
            "\x7f"
            "ELF\x02\x01\x01\x00\x00junk",
            13);
        Result<AsfSkeleton> r = parse_asf(junk, "b.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 1);
        CHECK(r.error().column == 5);
        CHECK(r.error().message.find("binary") != std::string::npos);
    }
    SECTION("garbage number") {
        Result<AsfSkeleton> r = parse_asf(":bonedata\n  begin\n    name a\n    direction 0 x 0\n  end\n", "g.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(error_of(r) == "g.asf:4:17: error: expected a direction component, found 'x'");
    }
    SECTION("a bone that never ends") {
        Result<AsfSkeleton> r = parse_asf(":bonedata\n  begin\n    name a\n:hierarchy\n", "u.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message == "expected 'end' of the bone begun at line 2");
    }
    SECTION("the length dof l") {
        Result<AsfSkeleton> r = parse_asf(":bonedata\n  begin\n    name a\n    dof rx l\n  end\n", "l.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 4);
        CHECK(r.error().column == 12);
        CHECK(r.error().message.find("'l'") != std::string::npos);
    }
    SECTION("fewer limits than dofs") {
        Result<AsfSkeleton> r =
            parse_asf(":bonedata\n  begin\n    name a\n    dof rx ry\n    limits (-1 1)\n  end\n", "m.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(error_of(r) == "m.asf:6:3: error: expected 4 limit values for the 2 dofs of bone 'a', found 'end'");
    }
    SECTION("limits before dof") {
        Result<AsfSkeleton> r = parse_asf(":bonedata\n  begin\n    name a\n    limits (-1 1)\n  end\n", "m.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 4);
    }
    SECTION("an unknown child in the hierarchy") {
        std::string text = kTinyAsf;
        text.replace(text.find("root a"), 6, "root a b");
        Result<AsfSkeleton> r = parse_asf(text, "h.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 18);
        CHECK(r.error().column == 12);
        CHECK(r.error().message == "expected a bone of ':bonedata' as a child, found 'b'");
    }
    SECTION("a bone with two parents") {
        std::string text = kTinyAsf;
        text.replace(text.find("root a"), 6, "root a\n    a a");
        Result<AsfSkeleton> r = parse_asf(text, "h.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 19);
        CHECK(r.error().column == 7);
    }
    SECTION("no hierarchy") {
        std::string text = kTinyAsf;
        text.resize(text.find(":hierarchy"));
        Result<AsfSkeleton> r = parse_asf(text, "n.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message == "expected a ':hierarchy' section");
    }
    SECTION("text before any section") {
        Result<AsfSkeleton> r = parse_asf("hello\n", "t.asf");
        REQUIRE_FALSE(r.ok());
        CHECK(error_of(r) == "t.asf:1:1: error: expected a section keyword such as ':bonedata', found 'hello'");
    }
    SECTION("unknown sections and keywords are skipped with a warning") {
        std::string text = kTinyAsf;
        text = ":skin something.obj\n  more text\n" + text;
        text.replace(text.find("    dof rx rz"), 0, "    colour red\n");
        Result<AsfSkeleton> r = parse_asf(text, "w.asf");
        REQUIRE_OK(r);
        REQUIRE(r->warnings.size() == 2);
        CHECK(r->warnings[0] == "w.asf:1:1: warning: unknown section ':skin' skipped");
        CHECK(r->warnings[1].find("'colour'") != std::string::npos);
        CHECK(r->skeleton.channel_count() == 8);
    }
    SECTION("a bone outside the hierarchy is ignored with a warning") {
        std::string text = kTinyAsf;
        text.replace(text.find(":hierarchy"), 0, "  begin\n    name loose\n  end\n");
        Result<AsfSkeleton> r = parse_asf(text, "w.asf");
        REQUIRE_OK(r);
        CHECK(r->warnings.size() == 1);
        CHECK_FALSE(r->skeleton.find("loose").has_value());
    }
    SECTION("a missing file") {
        Result<AsfSkeleton> r = load_asf(data("asf/does-not-exist.asf"));
        CHECK_FALSE(r.ok());
    }
}

TEST_CASE("invalid AMC input is an error with line and column", "[amc][invalid]") {
    const std::string header = ":FULLY-SPECIFIED\n:DEGREES\n";
    SECTION("the tiny AMC itself loads") {
        Result<Motion> r = tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\n2\nroot 1 2 3 4 5 6\na 7 8\n");
        REQUIRE_OK(r);
        CHECK(r->frame_count() == 2);
        CHECK(r->frames(1, 7) == 8.0);
    }
    SECTION("empty") { CHECK(error_of(tiny_amc("")) == "t.amc: error: expected AMC frames, the file is empty"); }
    SECTION("a header without frames") {
        Result<Motion> r = tiny_amc(header);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("expected at least one frame") == 0);
    }
    SECTION("binary junk") {
        const std::string junk = header + std::string("1\nroot \x00\x01", 9);
        Result<Motion> r = tiny_amc(junk);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 4);
        CHECK(r.error().column == 6);
    }
    SECTION("an unknown bone") {
        CHECK(
            error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\nlfemur 7 8 9\n")) ==
            "t.amc:5:1: error: expected a bone of the ASF skeleton, found 'lfemur' (does the AMC belong to this ASF?)");
    }
    SECTION("too few values") {
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7\n2\n")) ==
              "t.amc:5:4: error: expected 2 values for bone 'a', found 1");
    }
    SECTION("too many values") {
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8 9\n")) ==
              "t.amc:5:7: error: expected 2 values for bone 'a', found more: '9'");
    }
    SECTION("a garbage number") {
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8x\n")) ==
              "t.amc:5:5: error: expected a number for bone 'a', found '8x'");
    }
    SECTION("a missing bone") {
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\n2\nroot 1 2 3 4 5 6\n3\n")) ==
              "t.amc:8:1: error: expected a line for bone 'a' in frame 2");
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\n2\n")) ==
              "t.amc:5:1: error: expected a line for bone 'a' in frame 1");
    }
    SECTION("the last frame cut short by the end of the file: the frames before it") {
        const std::string one = "1\nroot 1 2 3 4 5 6\na 7 8\n";
        for (const auto& [cut, how] : std::vector<std::pair<std::string, std::string>>{
                 {"2\nroot 1 2 3 4 5 6\na 7", "bone 'a' has 1 of 2 values"},
                 {"2\nroot 1 2 3 4 5 6\na 7 -", "bone 'a' ends in '-'"},
                 {"2\nroot 1 2 3 4 5 6\n", "1 of 2 bones"},
                 {"2\nro", "its last line is 'ro'"},
                 {"2\n", "0 of 2 bones"},
                 {"5", "0 of 2 bones"}}) {
            INFO(cut);
            Result<Motion> r = tiny_amc(header + one + cut);
            REQUIRE_OK(r);
            CHECK(r->frame_count() == 1);
            const std::string number = cut[0] == '5' ? "5" : "2";
            CHECK(r->warnings == std::vector<std::string>{"t.amc:6: warning: the last frame (" + number +
                                                          ") is cut short (" + how + "); kept 1 frames"});
        }
        // A number cut short is a cut; garbage is not.
        CHECK(error_of(tiny_amc(header + one + "2\nroot 1 2 3 4 5 6\na 7 8x")) ==
              "t.amc:8:5: error: expected a number for bone 'a', found '8x'");
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7")) ==
              "t.amc:3:1: error: expected at least one complete frame, the only frame is cut short (bone 'a' has 1 "
              "of 2 values)");
    }
    SECTION("a bone twice in a frame") {
        CHECK(error_of(tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\na 7 8\n")) ==
              "t.amc:6:1: error: expected each bone once per frame, found 'a' twice in frame 1");
    }
    SECTION("values before the first frame number") {
        CHECK(error_of(tiny_amc(header + "root 1 2 3 4 5 6\n")) ==
              "t.amc:3:1: error: expected a frame number, found 'root'");
    }
    SECTION("frame numbers out of sequence are a warning; frames stay in file order") {
        Result<Motion> r = tiny_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\n3\nroot 1 2 3 4 5 6\na 9 8\n");
        REQUIRE_OK(r);
        CHECK(r->frame_count() == 2);
        CHECK(r->frames(1, 6) == 9.0);
        REQUIRE(r->warnings.size() == 1);
        CHECK(r->warnings[0] ==
              "t.amc:6:1: warning: frame numbers are out of sequence at 1 place(s) (first: expected 2, found 3); "
              "frames are "
              "kept in file order");
    }
    SECTION("an AMC of another skeleton") {
        Result<Motion> r = load_amc(mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), data("asf/tiny.asf"));
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == 6);
        CHECK(r.error().message.find("'root'") == std::string::npos);  // the root line fits
        Result<Motion> back = load_amc(data("asf/tiny.amc"), mocap("cmu-amc/mocapPlayer/07-walk.asf"));
        REQUIRE_FALSE(back.ok());
        CHECK(back.error().message.find("'thigh'") != std::string::npos);
    }
    SECTION("a bad frame rate") {
        Result<AsfSkeleton> asf = parse_asf(kTinyAsf, "tiny.asf");
        REQUIRE_OK(asf);
        CHECK_FALSE(parse_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\n", "t.amc", *asf, 0.0).ok());
        CHECK_FALSE(parse_amc(header + "1\nroot 1 2 3 4 5 6\na 7 8\n", "t.amc", *asf, std::nan("")).ok());
    }
}

TEST_CASE("every prefix of an ASF and an AMC is a value or an error, never a crash", "[asf][amc][invalid]") {
    std::string asf_text;
    REQUIRE(read_text_file(data("asf/tiny.asf"), asf_text).ok());
    // The file ends in "  end\n": every prefix shorter than that lacks something.
    for (size_t n = 0; n + 1 < asf_text.size(); ++n) {
        Result<AsfSkeleton> r = parse_asf(std::string_view(asf_text).substr(0, n), "p.asf");
        INFO("prefix " << n << ": " << error_of(r));
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.rfind("expected", 0) == 0);
    }
    CHECK(parse_asf(std::string_view(asf_text).substr(0, asf_text.size() - 1), "p.asf").ok());
    Result<AsfSkeleton> skeleton = load_asf(mocap("cmu-amc/mocapPlayer/07-walk.asf"));
    REQUIRE_OK(skeleton);
    std::string amc_text;
    REQUIRE(read_text_file(mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), amc_text).ok());
    amc_text.resize(3000);  // frames 1 to 3 and part of 4
    // Once frame 1 is whole (frame 2 begins), every prefix loads: a cut frame is left out.
    const size_t frame_2 = amc_text.find("\n2\n") + 1;
    for (size_t n = 0; n < amc_text.size(); ++n) {
        Result<Motion> r = parse_amc(std::string_view(amc_text).substr(0, n), "p.amc", *skeleton);
        INFO("prefix " << n << ": " << error_of(r));
        if (n >= frame_2) REQUIRE_OK(r);
        if (r.ok()) {
            CHECK(r->validate().ok());
            CHECK(r->frame_count() >= 1);
            CHECK(r->frame_count() <= 3);
        } else {
            CHECK(r.error().message.rfind("expected", 0) == 0);
        }
    }
}

// Every cut inside the last two frames of 07_05 (517 frames of 29 bone lines): a frame
// the cut leaves incomplete is left out with a warning at its number line; a frame whose
// last line holds all its values is kept (an AMC holds no frame count: a cut inside the
// last number cannot be told from a file without a final line break).
TEST_CASE("07_05's AMC cut at every byte of its last two frames", "[amc][cut]") {
    Result<AsfSkeleton> skeleton = load_asf(mocap("cmu-amc/mocapPlayer/07-walk.asf"));
    REQUIRE_OK(skeleton);
    std::string text;
    REQUIRE(read_text_file(mocap("cmu-amc/mocapPlayer/07_05-walk.amc"), text).ok());
    Result<Motion> whole = parse_amc(text, "cut.amc", *skeleton);
    REQUIRE_OK(whole);
    REQUIRE(whole->frame_count() == 517);
    const std::vector<std::string> base = whole->warnings;
    const size_t frame_517 = text.rfind("\n517\n") + 1;
    const size_t frame_516 = text.rfind("\n516\n") + 1;
    const auto line_of = [&](size_t at) { return int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1; };
    // Where a frame's last value starts: after the last space of its last line.
    const auto last_value_of = [&](size_t frame_end) { return text.rfind(' ', frame_end - 1) + 1; };
    const size_t last_value_516 = last_value_of(frame_517 - 1);
    const size_t last_value_517 = last_value_of(text.size() - 1);
    for (size_t cut = frame_516; cut <= text.size(); ++cut) {
        INFO("cut at byte " << cut << " of " << text.size());
        Result<Motion> r = parse_amc(std::string_view(text).substr(0, cut), "cut.amc", *skeleton);
        REQUIRE_OK(r);
        const bool in_517 = cut > frame_517;
        const size_t last_value = in_517 ? last_value_517 : last_value_516;
        const size_t frame_end = in_517 ? text.size() : frame_517;
        // A frame is whole once its last value has begun (and is not a lone '-'), or at the
        // start of the next frame.
        const std::string value_part = text.substr(last_value, std::min(cut, frame_end) - std::min(cut, last_value));
        const bool whole_frame =
            cut == frame_516 || cut == frame_517 || (cut > last_value && value_part != "-" && value_part != "-\n");
        const int complete = (in_517 ? 516 : 515) + (whole_frame && cut != frame_516 ? 1 : 0);
        CHECK(r->frame_count() == complete);
        if (whole_frame) {
            CHECK(r->warnings == base);
            continue;
        }
        REQUIRE(r->warnings.size() == base.size() + 1);
        const std::string& warning = r->warnings.back();
        const std::string line = std::to_string(line_of(in_517 ? frame_517 : frame_516));
        CHECK_THAT(warning, Catch::StartsWith("cut.amc:" + line + ": warning: the last frame (") &&
                                Catch::Contains(") is cut short (") &&
                                Catch::EndsWith("); kept " + std::to_string(complete) + " frames"));
    }
}

TEST_CASE("load_motion finds an AMC's skeleton beside it: the only .asf, or its subject's", "[amc][load]") {
    // mocapPlayer holds the skeletons of subjects 07, 09 and 131 side by side.
    for (const char* take : {"07_05-walk.amc", "09_06-run.amc", "131_04-dance.amc"}) {
        INFO(take);
        const std::string amc = mocap(std::string("cmu-amc/mocapPlayer/") + take);
        Result<Motion> found = load_motion(amc);
        REQUIRE_OK(found);
        const AmcClip& clip =
            *std::find_if(std::begin(kClips), std::end(kClips), [&](const AmcClip& c) { return mocap(c.amc) == amc; });
        Result<Motion> named = load_amc(amc, mocap(clip.asf));
        REQUIRE_OK(named);
        CHECK(found->frame_count() == clip.frames);
        CHECK(found->frames == named->frames);
        CHECK(found->skeleton.joint_count() == named->skeleton.joint_count());
    }
    // Subject 02 has no skeleton there: the error names the take's subject and the candidates.
    Result<Motion> orphan = load_motion(mocap("cmu-amc/mocapPlayer/02_01_walk.amc"));
    REQUIRE_FALSE(orphan.ok());
    CHECK_THAT(orphan.error().message,
               Catch::Contains("subject '02'") && Catch::Contains("07-walk.asf, 09-run.asf, 131-dance.asf"));
    // The roboschool folder's one .asf (12.asf) serves its 02_01 whatever its name.
    CHECK(load_motion(mocap("cmu-amc/mocap-roboschool-demo/02_01.amc")).ok());
}
