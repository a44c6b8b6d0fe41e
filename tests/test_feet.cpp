// Finding the feet: every skeleton of the real files, the name conventions, overrides and
// the shape fallback.
#include <catch2/catch.hpp>

#include "core/analysis/feet.h"
#include "core/io/asf_amc.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;

namespace {

struct Expected {
    const char* path;
    const char* left_ankle;
    const char* left_toe;
    const char* right_ankle;
    const char* right_toe;
    const char* left_knee;
    const char* left_hip;
};

// Every BVH and ASF in shared/mocap. End sites are "<parent>_end" (ASF bone tips and BVH
// End Sites); louise's legs end at the ankle, so its toe is the ankle's end site.
const Expected kSkeletons[] = {
    {"bvh-dialects/assimp/Boxing_Toes.bvh", "LeftAnkle", "LeftToes", "RightAnkle", "RightToes", "LeftKnee", "LeftHip"},
    {"bvh-dialects/bandai-namco/dataset-1_run_normal_001.bvh", "Foot_L", "Toes_L", "Foot_R", "Toes_R", "LowerLeg_L",
     "UpperLeg_L"},
    {"bvh-dialects/bandai-namco/dataset-1_walk_normal_001.bvh", "Foot_L", "Toes_L", "Foot_R", "Toes_R", "LowerLeg_L",
     "UpperLeg_L"},
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", "Foot_L", "Toes_L", "Foot_R", "Toes_R", "LowerLeg_L",
     "UpperLeg_L"},
    {"bvh-dialects/bvh-matlab/louise.bvh", "LeftAnkle", "LeftAnkle_end", "RightAnkle", "RightAnkle_end", "LeftKnee",
     "LeftHip"},
    {"bvh-dialects/games-105/walk_forward.bvh", "lAnkle", "lToeJoint", "rAnkle", "rToeJoint", "lKnee", "lHip"},
    {"bvh-dialects/pybvh/bvh_test2.bvh", "LeftAnkle", "LeftToe", "RightAnkle", "RightToe", "LeftKnee", "LeftHip"},
    {"cmu-bvh/InverseKinematics/02_01.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg",
     "LeftUpLeg"},
    {"cmu-bvh/assimp/01_01.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/bvh11/131_01.bvh", "LeftAnkle", "LeftToe", "RightAnkle", "RightToe", "LeftKnee", "LeftHip"},
    {"cmu-bvh/bvh11/131_02.bvh", "LeftAnkle", "LeftToe", "RightAnkle", "RightToe", "LeftKnee", "LeftHip"},
    {"cmu-bvh/delfem2/walk.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/02_03.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/07_01.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/07_03.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/07_05.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/09_06.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/motion-viewer/09_12.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg", "LeftUpLeg"},
    {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase", "LeftLeg",
     "LeftUpLeg"},
    {"cmu-amc/mocap-roboschool-demo/12.asf", "lfoot", "ltoes", "rfoot", "rtoes", "ltibia", "lfemur"},
    {"cmu-amc/mocapPlayer/07-walk.asf", "lfoot", "ltoes", "rfoot", "rtoes", "ltibia", "lfemur"},
    {"cmu-amc/mocapPlayer/09-run.asf", "lfoot", "ltoes", "rfoot", "rtoes", "ltibia", "lfemur"},
    {"cmu-amc/mocapPlayer/131-dance.asf", "lfoot", "ltoes", "rfoot", "rtoes", "ltibia", "lfemur"},
};

Skeleton load_skeleton(const std::string& relative) {
    const std::string path = test::mocap(relative);
    if (relative.size() > 4 && relative.substr(relative.size() - 4) == ".asf") {
        Result<AsfSkeleton> asf = load_asf(path);
        if (!asf) FAIL(asf.error().to_string());
        return asf->skeleton;
    }
    Result<Motion> m = load_motion(path);
    if (!m) FAIL(m.error().to_string());
    return m->skeleton;
}

std::string name_of(const Skeleton& s, int joint) { return joint >= 0 ? s.joints[size_t(joint)].name : "(none)"; }

// A two-legged skeleton with the given joint names; legs at x = +-10 (left on +X), feet
// pointing +Z. `names` = root, then per leg (left first): hip, knee, ankle, toe.
Skeleton two_legs(const std::vector<std::string>& names) {
    Skeleton s;
    auto add = [&](const std::string& name, int parent, Vec3 offset, bool end = false) {
        Joint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.is_end_site = end;
        if (!end) j.channels = {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
        s.joints.push_back(j);
        return s.joint_count() - 1;
    };
    const int root = add(names[0], -1, Vec3(0.0, 90.0, 0.0));
    for (int leg = 0; leg < 2; ++leg) {
        const double x = leg == 0 ? 10.0 : -10.0;
        const int hip = add(names[size_t(1 + 4 * leg)], root, Vec3(x, -5.0, 0.0));
        const int knee = add(names[size_t(2 + 4 * leg)], hip, Vec3(0.0, -40.0, 0.0));
        const int ankle = add(names[size_t(3 + 4 * leg)], knee, Vec3(0.0, -40.0, 0.0));
        const int toe = add(names[size_t(4 + 4 * leg)], ankle, Vec3(0.0, -4.0, 12.0));
        add(names[size_t(4 + 4 * leg)] + "_end", toe, Vec3(0.0, 0.0, 5.0), true);
    }
    // A spine and head above, so the legs' leaves are not the only ones.
    const int spine = add("spine_0", root, Vec3(0.0, 20.0, 0.0));
    add("spine_0_end", spine, Vec3(0.0, 60.0, 0.0), true);
    s.assign_columns();
    return s;
}

}  // namespace

TEST_CASE("feet are found by name in every skeleton of shared/mocap", "[feet]") {
    for (const Expected& e : kSkeletons) {
        INFO(e.path);
        const Skeleton s = load_skeleton(e.path);
        Result<Feet> feet = find_feet(s);
        REQUIRE(feet.ok());
        CHECK(name_of(s, feet->left.ankle) == e.left_ankle);
        CHECK(name_of(s, feet->left.toe) == e.left_toe);
        CHECK(name_of(s, feet->right.ankle) == e.right_ankle);
        CHECK(name_of(s, feet->right.toe) == e.right_toe);
        CHECK(name_of(s, feet->left.knee) == e.left_knee);
        CHECK(name_of(s, feet->left.hip) == e.left_hip);
        // The right leg mirrors the left: its knee is the right ankle's parent.
        CHECK(feet->right.knee == s.joints[size_t(feet->right.ankle)].parent);
        CHECK(feet->right.hip == s.joints[size_t(feet->right.knee)].parent);
    }
}

TEST_CASE("feet: name conventions of other rigs", "[feet]") {
    SECTION("Mixamo namespace") {
        const Skeleton s = two_legs({"mixamorig:Hips", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
                                     "mixamorig:LeftToeBase", "mixamorig:RightUpLeg", "mixamorig:RightLeg",
                                     "mixamorig:RightFoot", "mixamorig:RightToeBase"});
        Result<Feet> f = find_feet(s);
        REQUIRE(f.ok());
        CHECK(name_of(s, f->left.ankle) == "mixamorig:LeftFoot");
        CHECK(name_of(s, f->right.toe) == "mixamorig:RightToeBase");
    }
    SECTION("3ds Max biped") {
        const Skeleton s = two_legs({"Bip01 Pelvis", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0",
                                     "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0"});
        Result<Feet> f = find_feet(s);
        REQUIRE(f.ok());
        CHECK(name_of(s, f->left.ankle) == "Bip01 L Foot");
        CHECK(name_of(s, f->left.toe) == "Bip01 L Toe0");
        CHECK(name_of(s, f->right.ankle) == "Bip01 R Foot");
    }
    SECTION("Blender suffixes, ankle above a foot joint") {
        const Skeleton s =
            two_legs({"pelvis", "thigh.L", "shin.L", "ankle.L", "foot.L", "thigh.R", "shin.R", "ankle.R", "foot.R"});
        Result<Feet> f = find_feet(s);
        REQUIRE(f.ok());
        CHECK(name_of(s, f->left.ankle) == "ankle.L");
        CHECK(name_of(s, f->left.toe) == "foot.L");  // under an ankle, the "foot" is the ball
        CHECK(name_of(s, f->right.ankle) == "ankle.R");
        CHECK(name_of(s, f->right.hip) == "thigh.R");
    }
}

TEST_CASE("feet: overrides by name", "[feet]") {
    const Skeleton s = load_skeleton("cmu-bvh/motion-viewer/07_05.bvh");
    FootNames names;
    names.left_ankle = "LeftToeBase";  // e.g. a rig where the ball is the contact joint
    names.right_ankle = "RightToeBase";
    Result<Feet> f = find_feet(s, names);
    REQUIRE(f.ok());
    CHECK(name_of(s, f->left.ankle) == "LeftToeBase");
    CHECK(name_of(s, f->left.toe) == "LeftToeBase_end");  // the search below it ends at the end site
    CHECK(name_of(s, f->left.knee) == "LeftFoot");
    names.left_toe = "LeftFoot";
    f = find_feet(s, names);
    REQUIRE(f.ok());
    CHECK(name_of(s, f->left.toe) == "LeftFoot");
    // Only one side overridden: the other is searched.
    FootNames one;
    one.right_ankle = "RightLeg";
    f = find_feet(s, one);
    REQUIRE(f.ok());
    CHECK(name_of(s, f->right.ankle) == "RightLeg");
    CHECK(name_of(s, f->left.ankle) == "LeftFoot");
}

TEST_CASE("feet: shape fallback without names", "[feet]") {
    const Skeleton s = two_legs({"j0", "j1", "j2", "j3", "j4", "j5", "j6", "j7", "j8"});
    Result<Feet> f = find_feet(s);
    REQUIRE(f.ok());
    // The toe bone (j3 -> j4) is mostly horizontal, so j4 is the toe and j3 the ankle; the
    // leg on +X is the left one.
    CHECK(name_of(s, f->left.ankle) == "j3");
    CHECK(name_of(s, f->left.toe) == "j4");
    CHECK(name_of(s, f->left.hip) == "j1");
    CHECK(name_of(s, f->right.ankle) == "j7");
    CHECK(name_of(s, f->right.toe) == "j8");
}

TEST_CASE("feet: invalid input", "[feet]") {
    SECTION("empty skeleton") {
        Result<Feet> f = find_feet(Skeleton{});
        REQUIRE_FALSE(f.ok());
        CHECK_THAT(f.error().message, Catch::Contains("expected a skeleton with joints"));
    }
    SECTION("a lone root") {
        Skeleton s;
        s.joints.push_back(Joint{});
        s.joints.back().name = "root";
        Result<Feet> f = find_feet(s);
        REQUIRE_FALSE(f.ok());
        CHECK_THAT(f.error().message, Catch::Contains("expected a left and a right foot joint"));
    }
    SECTION("only a left foot by name") {
        const Skeleton s = two_legs({"hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "a", "b", "c", "d"});
        Result<Feet> f = find_feet(s);
        REQUIRE_FALSE(f.ok());
        CHECK_THAT(f.error().message, Catch::StartsWith("expected a right foot joint"));
    }
    const Skeleton cmu = load_skeleton("cmu-bvh/motion-viewer/07_05.bvh");
    SECTION("an override naming no joint") {
        FootNames names;
        names.left_ankle = "LeftPaw";
        Result<Feet> f = find_feet(cmu, names);
        REQUIRE_FALSE(f.ok());
        CHECK(f.error().message == "expected a joint named 'LeftPaw' for the left ankle");
        names.left_ankle = "LeftFoot";
        names.left_toe = "LeftClaw";
        f = find_feet(cmu, names);
        REQUIRE_FALSE(f.ok());
        CHECK(f.error().message == "expected a joint named 'LeftClaw' for the left toe");
    }
    SECTION("a toe override without its ankle") {
        FootNames names;
        names.right_toe = "RightToeBase";
        Result<Feet> f = find_feet(cmu, names);
        REQUIRE_FALSE(f.ok());
        CHECK_THAT(f.error().message, Catch::StartsWith("expected an ankle name with the toe name"));
    }
    SECTION("both ankles overridden to one joint") {
        FootNames names;
        names.left_ankle = names.right_ankle = "LeftFoot";
        Result<Feet> f = find_feet(cmu, names);
        REQUIRE_FALSE(f.ok());
        CHECK_THAT(f.error().message, Catch::Contains("expected different joints for the left and right ankle"));
    }
}
