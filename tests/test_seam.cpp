// The per-joint DP seam (core/synth/seam.h): exact against brute force on small trees, the
// neighbour gap, the cross-fade weights, and a real overlap of CMU 07_05.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "core/io/motion_file.h"
#include "core/synth/seam.h"
#include "core/texture.h"
#include "support.h"

using namespace motex;

namespace {

// A skeleton of `parents.size()` joints, one rotation channel each (or none where has = false).
Skeleton tree_skeleton(const std::vector<int>& parents, const std::vector<bool>& has_channel) {
    Skeleton s;
    for (size_t j = 0; j < parents.size(); ++j) {
        Joint joint;
        joint.name = "j" + std::to_string(j);
        joint.parent = parents[j];
        if (has_channel[j]) joint.channels = {ChannelType::Xrotation};
        s.joints.push_back(joint);
    }
    s.assign_columns();
    return s;
}

std::vector<TextureColumn> one_column_per_joint(const Skeleton& s) {
    std::vector<TextureColumn> columns;
    for (int j = 0; j < s.joint_count(); ++j)
        if (!s.joints[j].channels.empty()) columns.push_back({j, -1, s.joints[j].first_column, true});
    return columns;
}

double seam_cost(const std::vector<std::vector<int>>& groups, const std::vector<int>& cuts, const TextureMatrix& a,
                 const TextureMatrix& b) {
    double sum = 0.0;
    for (size_t j = 0; j < groups.size(); ++j)
        for (int c : groups[j]) sum += std::pow(a(cuts[j], c) - b(cuts[j], c), 2);
    return sum;
}

// The best feasible cost by enumerating every assignment of cuts.
double brute_force_best(const Skeleton& s, const std::vector<std::vector<int>>& groups, const TextureMatrix& a,
                        const TextureMatrix& b, int gap) {
    const int n = static_cast<int>(a.rows());
    std::vector<int> cuts(s.joint_count(), 0);
    double best = std::numeric_limits<double>::infinity();
    std::function<void(int)> visit = [&](int j) {
        if (j == s.joint_count()) {
            best = std::min(best, seam_cost(groups, cuts, a, b));
            return;
        }
        for (int t = 0; t < n; ++t) {
            const int p = s.joints[j].parent;
            if (p >= 0 && std::abs(t - cuts[p]) > gap) continue;
            cuts[j] = t;
            visit(j + 1);
        }
    };
    visit(0);
    return best;
}

}  // namespace

TEST_CASE("find_seam rejects mismatched or empty windows", "[seam]") {
    const Skeleton s = tree_skeleton({-1, 0}, {true, true});
    const auto groups = joint_column_groups(s, one_column_per_joint(s));
    TextureMatrix a = TextureMatrix::Zero(5, 2), b = TextureMatrix::Zero(4, 2);
    CHECK(find_seam(s, groups, a, b, {}).empty());
    CHECK(find_seam(s, groups, TextureMatrix(0, 2), TextureMatrix(0, 2), {}).empty());
    CHECK(find_seam(s, {{0}}, a, a, {}).empty());  // groups for the wrong joint count
}

TEST_CASE("find_seam is the exact optimum over the kinematic tree", "[seam]") {
    // A branching tree with a columnless joint in the middle (like ASF's hipjoints).
    const Skeleton s = tree_skeleton({-1, 0, 1, 2, 1, 0}, {true, true, false, true, true, true});
    const auto groups = joint_column_groups(s, one_column_per_joint(s));
    REQUIRE(groups.size() == 6);
    CHECK(groups[2].empty());
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const int n = 7;
        TextureMatrix a(n, 5), b(n, 5);
        for (int i = 0; i < a.size(); ++i) {
            a.data()[i] = noise(rng);
            b.data()[i] = noise(rng);
        }
        for (int gap : {0, 1, 2}) {
            SeamParams params;
            params.max_neighbor_gap = gap;
            const std::vector<int> cuts = find_seam(s, groups, a, b, params);
            REQUIRE(cuts.size() == 6);
            for (int j = 1; j < 6; ++j) CHECK(std::abs(cuts[j] - cuts[s.joints[j].parent]) <= gap);
            CHECK(seam_cost(groups, cuts, a, b) == Approx(brute_force_best(s, groups, a, b, gap)).epsilon(1e-12));
        }
    }
}

TEST_CASE("find_seam keeps neighbouring cuts close even when each joint wants another frame", "[seam]") {
    // Chain 0-1-2: joint 0 matches only at row 1, joint 2 only at row 8.
    const Skeleton s = tree_skeleton({-1, 0, 1}, {true, true, true});
    const auto groups = joint_column_groups(s, one_column_per_joint(s));
    TextureMatrix a = TextureMatrix::Constant(10, 3, 1.0), b = TextureMatrix::Zero(10, 3);
    a(1, 0) = 0.0;
    a(8, 2) = 0.0;
    a.col(1).setZero();  // joint 1 matches everywhere
    SeamParams params;
    params.max_neighbor_gap = 3;
    const std::vector<int> cuts = find_seam(s, groups, a, b, params);
    // Unconstrained: 1, any, 8 (gap 7). With gap 3 one of the two ends must give in: cost 1.
    CHECK(seam_cost(groups, cuts, a, b) == Approx(1.0));
    CHECK(std::abs(cuts[1] - cuts[0]) <= 3);
    CHECK(std::abs(cuts[2] - cuts[1]) <= 3);
    params.max_neighbor_gap = 4;  // now both fit: 1, 4 or 5, 8
    const std::vector<int> loose = find_seam(s, groups, a, b, params);
    CHECK(loose[0] == 1);
    CHECK(loose[2] == 8);
    CHECK(seam_cost(groups, loose, a, b) == Approx(0.0));
    // A smoothness cost per frame of gap pulls the cuts together when it outweighs the error.
    params.smoothness = 0.6;
    const std::vector<int> smooth = find_seam(s, groups, a, b, params);
    CHECK(smooth[0] == smooth[1]);
    CHECK(smooth[1] == smooth[2]);
}

TEST_CASE("seam_weight is a hard cut or a fade centred on the cut inside the overlap", "[seam]") {
    for (int t = 0; t < 20; ++t) CHECK(seam_weight(t, 10, 20, 0) == (t >= 10 ? 1.0 : 0.0));
    // blend 4 at cut 10: fade rows 8..11 at 1/5 .. 4/5.
    CHECK(seam_weight(7, 10, 20, 4) == 0.0);
    CHECK(seam_weight(8, 10, 20, 4) == Approx(0.2));
    CHECK(seam_weight(11, 10, 20, 4) == Approx(0.8));
    CHECK(seam_weight(12, 10, 20, 4) == 1.0);
    // Near the ends the fade is shifted inside: the rows before and after the overlap stay pure.
    CHECK(seam_weight(0, 0, 20, 4) == Approx(0.2));
    CHECK(seam_weight(19, 19, 20, 4) == Approx(0.8));
    CHECK(seam_weight(3, 1, 4, 10) == Approx(0.8));  // fade longer than the overlap: clipped to it
}

TEST_CASE("apply_seam switches each joint's columns at its own cut", "[seam]") {
    const Skeleton s = tree_skeleton({-1, 0}, {true, true});
    const auto groups = joint_column_groups(s, one_column_per_joint(s));
    const TextureMatrix a = TextureMatrix::Zero(8, 2), b = TextureMatrix::Ones(8, 2);
    TextureMatrix out(8, 2);
    SeamParams params;
    params.blend = 0;
    apply_seam(groups, {2, 5}, a, b, params, out);
    for (int t = 0; t < 8; ++t) {
        CHECK(out(t, 0) == (t >= 2 ? 1.0 : 0.0));
        CHECK(out(t, 1) == (t >= 5 ? 1.0 : 0.0));
    }
    // In place over a, blended: monotone from 0 to 1.
    TextureMatrix joined = a;
    params.blend = 2;
    apply_seam(groups, {4, 4}, joined, b, params, joined);
    CHECK(joined(2, 0) == 0.0);
    CHECK(joined(3, 0) == Approx(1.0 / 3.0));
    CHECK(joined(4, 0) == Approx(2.0 / 3.0));
    CHECK(joined(5, 0) == 1.0);
}

TEST_CASE("find_seam on a real overlap of 07_05 beats every straight cut", "[seam][real]") {
    Result<Motion> motion = load_motion(test::mocap("cmu-amc/mocapPlayer/07_05-walk.amc"),
                                        {test::mocap("cmu-amc/mocapPlayer/07-walk.asf")});
    REQUIRE(motion.ok());
    const Texture texture = make_texture(*motion);
    const auto groups = joint_column_groups(motion->skeleton, texture.columns);
    REQUIRE(static_cast<int>(groups.size()) == motion->skeleton.joint_count());
    // Every column in exactly one group; the root group holds the 7 root deltas.
    std::vector<int> seen(texture.columns.size(), 0);
    for (const auto& g : groups)
        for (int c : g) ++seen[c];
    for (int count : seen) CHECK(count == 1);
    CHECK(groups[texture.root_joint].size() == kRootDeltaColumns);

    // About a stride apart (07_05 strides are about 185 frames) the poses are alike but not equal.
    const int n = 20;
    const TextureMatrix a = texture.values.middleRows(200, n), b = texture.values.middleRows(385, n);
    SeamParams params;
    const std::vector<int> cuts = find_seam(motion->skeleton, groups, a, b, params);
    REQUIRE(cuts.size() == groups.size());
    const double seam = seam_cost(groups, cuts, a, b);
    double best_straight = std::numeric_limits<double>::infinity();
    for (int t = 0; t < n; ++t)
        best_straight = std::min(best_straight, seam_cost(groups, std::vector<int>(cuts.size(), t), a, b));
    CHECK(seam <= best_straight);
    CHECK(seam > 0.0);
    for (int j = 0; j < motion->skeleton.joint_count(); ++j) {
        const int p = motion->skeleton.joints[j].parent;
        if (p >= 0) CHECK(std::abs(cuts[j] - cuts[p]) <= params.max_neighbor_gap);
    }
}
