#include "core/analysis/feet.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/fk.h"
#include "core/io/text_scanner.h"
#include "core/motion.h"

namespace motex {

namespace {

enum class Side { Left, Right };

// Lower case, without a namespace ("mixamorig:LeftFoot") and without separators, so that
// "Foot_L", "foot.l" and "FootL" all read "footl".
std::string normalized_name(const std::string& name) {
    const size_t colon = name.rfind(':');
    const std::string bare = colon == std::string::npos ? name : name.substr(colon + 1);
    std::string out;
    for (char c : bare) {
        if (c == '_' || c == '.' || c == ' ' || c == '-') continue;
        out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    return out;
}

// What is left of `name` once a side marker of `side` is taken off its front or back
// ("lfoot" -> "foot", "leftfoot" -> "foot", "footl" -> "foot", "bip01lfoot" -> "foot");
// every reading, because "l" + "owerback" must not hide "lowerback".
std::vector<std::string> without_side_marker(const std::string& name, Side side) {
    const std::array<std::string, 2> markers =
        side == Side::Left ? std::array<std::string, 2>{"left", "l"} : std::array<std::string, 2>{"right", "r"};
    std::vector<std::string> out;
    for (const std::string& m : markers) {
        if (name.size() <= m.size()) continue;
        if (name.compare(0, m.size(), m) == 0) out.push_back(name.substr(m.size()));
        if (name.compare(name.size() - m.size(), m.size(), m) == 0)
            out.push_back(name.substr(0, name.size() - m.size()));
        // 3ds Max biped ("Bip01 L Foot") and other prefixed rigs: "<prefix><marker><part>".
        for (const char* prefix : {"bip01", "bip001", "biped", "character", "mixamorig"}) {
            const std::string p = std::string(prefix) + m;
            if (name.size() > p.size() && name.compare(0, p.size(), p) == 0) out.push_back(name.substr(p.size()));
        }
    }
    return out;
}

// The first joint (in the preference order of `parts`, then joint order) whose name is a
// side marker of `side` plus one of `parts`; -1 if none. `within` limits the search to
// the descendants of a joint (-1: the whole skeleton).
int find_part(const Skeleton& skeleton, Side side, const std::vector<std::string>& parts, int within = -1) {
    std::vector<bool> inside(skeleton.joints.size(), within < 0);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const int p = skeleton.joints[j].parent;
        if (within >= 0 && p >= 0 && (p == within || inside[p])) inside[j] = true;
    }
    for (const std::string& part : parts) {
        for (int j = 0; j < skeleton.joint_count(); ++j) {
            if (!inside[j] || skeleton.joints[j].is_end_site) continue;
            for (const std::string& rest : without_side_marker(normalized_name(skeleton.joints[j].name), side))
                if (rest == part) return j;
        }
    }
    return -1;
}

const std::vector<std::string> kAnkleParts = {"ankle", "foot"};
// "foot" last: under an "ankle" joint, a "foot" joint is the ball of the foot.
const std::vector<std::string> kToeParts = {"toebase", "toes", "toe", "toejoint", "toe0", "ball", "foot"};

// The toe below `ankle`: a toe-named descendant, else the end of its first chain (an end
// site counts: BVH "End Site" and ASF bone tips are where the foot ends); -1 if none.
int toe_below(const Skeleton& skeleton, Side side, int ankle) {
    const int named = find_part(skeleton, side, kToeParts, ankle);
    if (named >= 0) return named;
    const std::vector<int> children = skeleton.children(ankle);
    if (children.empty()) return -1;
    // The ball of the foot is one joint down; deeper joints (toe tips) are not the contact.
    return children.front();
}

// Ankle's parent is the knee, its parent the hip (-1 where the chain is shorter).
FootJoints complete_leg(const Skeleton& skeleton, int ankle, int toe) {
    FootJoints foot;
    foot.ankle = ankle;
    foot.toe = toe;
    foot.knee = skeleton.joints[ankle].parent;
    foot.hip = foot.knee >= 0 ? skeleton.joints[foot.knee].parent : -1;
    return foot;
}

Result<FootJoints> foot_by_override(const Skeleton& skeleton, Side side, const std::string& ankle_name,
                                    const std::string& toe_name) {
    const char* what = side == Side::Left ? "left" : "right";
    const std::optional<int> ankle = skeleton.find(ankle_name);
    if (!ankle)
        return make_error("", "expected a joint named " + quote_token(ankle_name) + " for the " + what + " ankle");
    int toe = -1;
    if (!toe_name.empty()) {
        const std::optional<int> t = skeleton.find(toe_name);
        if (!t) return make_error("", "expected a joint named " + quote_token(toe_name) + " for the " + what + " toe");
        toe = *t;
    } else {
        toe = toe_below(skeleton, side, *ankle);
    }
    return complete_leg(skeleton, *ankle, toe);
}

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

// No names to go by: the two lowest leaves at rest are the feet, the one on +X the left
// (BVH and CMU characters face +Z with their left on +X). A leaf under a mostly
// horizontal last bone is a toe tip: its parent is the toe and the toe's parent the ankle.
Result<Feet> feet_from_shape(const Skeleton& skeleton) {
    const std::vector<Vec3> rest = rest_positions(skeleton);
    const Vec3 up = up_vector(detect_up_axis(skeleton));
    std::vector<int> leaves;
    for (int j = 0; j < skeleton.joint_count(); ++j)
        if (skeleton.children(j).empty() && skeleton.joints[j].parent >= 0) leaves.push_back(j);
    if (leaves.size() < 2)
        return make_error("", "expected two legs ending in feet; the skeleton has fewer than two leaf joints");
    std::sort(leaves.begin(), leaves.end(),
              [&](int a, int b) { return glm::dot(rest[a], up) < glm::dot(rest[b], up); });
    auto mostly_horizontal = [&](int from, int to) {
        const Vec3 bone = rest[to] - rest[from];
        const double vertical = std::abs(glm::dot(bone, up));
        return glm::length(bone - glm::dot(bone, up) * up) > vertical;
    };
    auto foot_of = [&](int leaf) {
        const bool has_tip = skeleton.joints[leaf].is_end_site;
        const int last = has_tip ? skeleton.joints[leaf].parent : leaf;
        const int above = skeleton.joints[last].parent;
        if (above >= 0 && mostly_horizontal(above, last)) return complete_leg(skeleton, above, last);
        return complete_leg(skeleton, last, has_tip ? leaf : -1);
    };
    FootJoints a = foot_of(leaves[0]);
    FootJoints b = foot_of(leaves[1]);
    if (a.ankle == b.ankle) return make_error("", "expected two separate legs; the two lowest leaves share one ankle");
    if (rest[a.ankle].x < rest[b.ankle].x) std::swap(a, b);
    return Feet{a, b};
}

std::string missing_feet_message(bool left, bool right) {
    std::string which = left && right ? "a left and a right" : left ? "a left" : "a right";
    return "expected " + which +
           " foot joint (names such as LeftFoot, lfoot, Foot_L, LeftAnkle, lAnkle) or two leg chains";
}

}  // namespace

Result<Feet> find_feet(const Skeleton& skeleton, const FootNames& overrides) {
    if (skeleton.joint_count() == 0) return make_error("", "expected a skeleton with joints; it is empty");
    Feet feet;
    const bool left_override = !overrides.left_ankle.empty();
    const bool right_override = !overrides.right_ankle.empty();
    if ((!overrides.left_toe.empty() && !left_override) || (!overrides.right_toe.empty() && !right_override))
        return make_error("", "expected an ankle name with the toe name (a toe alone does not place the foot)");
    if (left_override) {
        Result<FootJoints> f = foot_by_override(skeleton, Side::Left, overrides.left_ankle, overrides.left_toe);
        if (!f) return f.error();
        feet.left = *f;
    }
    if (right_override) {
        Result<FootJoints> f = foot_by_override(skeleton, Side::Right, overrides.right_ankle, overrides.right_toe);
        if (!f) return f.error();
        feet.right = *f;
    }
    for (Side side : {Side::Left, Side::Right}) {
        FootJoints& foot = side == Side::Left ? feet.left : feet.right;
        if (foot.ankle >= 0) continue;
        const int ankle = find_part(skeleton, side, kAnkleParts);
        if (ankle >= 0) foot = complete_leg(skeleton, ankle, toe_below(skeleton, side, ankle));
    }
    if (feet.left.ankle < 0 && feet.right.ankle < 0) {
        Result<Feet> shaped = feet_from_shape(skeleton);
        if (!shaped) return make_error("", missing_feet_message(true, true) + " (" + shaped.error().message + ")");
        return shaped;
    }
    if (feet.left.ankle < 0 || feet.right.ankle < 0)
        return make_error("", missing_feet_message(feet.left.ankle < 0, feet.right.ankle < 0));
    if (feet.left.ankle == feet.right.ankle)
        return make_error("", "expected different joints for the left and right ankle, both are " +
                                  quote_token(skeleton.joints[feet.left.ankle].name));
    return feet;
}

}  // namespace motex
