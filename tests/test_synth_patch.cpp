// patch synthesis (core/synth/patch.h), on the subject-07 CMU walks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/io/motion_file.h"
#include "core/synth/join.h"
#include "core/synth/patch.h"
#include "core/synth/settings.h"
#include "support.h"

using namespace motex;

namespace {

const char* const kSubject07[] = {"07_01", "07_02", "07_04", "07_05", "07_06", "07_07", "07_08", "07_09", "07_10"};

struct Walks {
    std::vector<Motion> motions;
    std::vector<Texture> textures;
};

const Walks& subject07() {
    static const Walks walks = [] {
        Walks w;
        for (const char* name : kSubject07) {
            Result<Motion> m = load_motion(test::mocap(std::string("cmu-amc/mocapPlayer/") + name + "-walk.amc"),
                                           {test::mocap("cmu-amc/mocapPlayer/07-walk.asf")});
            REQUIRE(m.ok());
            w.textures.push_back(make_texture(*m));
            w.motions.push_back(std::move(*m));
        }
        return w;
    }();
    return walks;
}

// The method alone, as the facade calls it (patch needs no strides).
Result<MethodOutput> run_patch(const Skeleton& skeleton, const std::vector<Texture>& textures,
                               const PatchParams& params) {
    const std::vector<std::vector<Stride>> no_strides;
    RunControl control;
    return synthesize_patch(MethodInput{skeleton, textures, no_strides}, params, control);
}

PatchParams patch_settings(std::uint64_t seed) {
    PatchParams s;
    s.frames = 1500;
    s.seed = seed;
    return s;
}

// Longest run of output rows copied verbatim: every column from one clip, frames consecutive.
int longest_verbatim_run(const Provenance& p) {
    int longest = 0, run = 0;
    for (Eigen::Index r = 0; r < p.clip.rows(); ++r) {
        const bool whole = (p.clip.row(r).array() == p.clip(r, 0)).all() &&
                           (p.frame.row(r).array() == p.frame(r, 0)).all() && p.clip(r, 0) >= 0;
        const bool continues =
            whole && r > 0 && run > 0 && p.clip(r, 0) == p.clip(r - 1, 0) && p.frame(r, 0) == p.frame(r - 1, 0) + 1;
        run = whole ? (continues ? run + 1 : 1) : 0;
        longest = std::max(longest, run);
    }
    return longest;
}

// Per column, the largest absolute frame-to-frame step over all inputs.
Eigen::RowVectorXd max_input_steps(const std::vector<Texture>& inputs) {
    Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(inputs.front().column_count());
    for (const Texture& t : inputs) {
        // Row 0 of the root deltas repeats row 1; start at 1 everywhere.
        const TextureMatrix steps =
            (t.values.bottomRows(t.frame_count() - 1) - t.values.topRows(t.frame_count() - 1)).cwiseAbs();
        out = out.cwiseMax(steps.bottomRows(steps.rows() - 1).colwise().maxCoeff());
    }
    return out;
}

// Weighted Euclidean frame-to-frame steps (texture_column_weights units).
std::vector<double> weighted_steps(const TextureMatrix& values, const Eigen::RowVectorXd& w) {
    std::vector<double> out;
    for (Eigen::Index r = 2; r < values.rows(); ++r)
        out.push_back(((values.row(r) - values.row(r - 1)).array() * w.array()).matrix().norm());
    return out;
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1))))];
}

}  // namespace

TEST_CASE("patch rejects bad settings and inputs", "[synth][patch]") {
    const Walks& w = subject07();
    const Skeleton& skeleton = w.motions.front().skeleton;
    const std::vector<Texture> one = {w.textures[3]};
    auto fails_with = [&](const PatchParams& s, const std::vector<Texture>& in, const std::string& text) {
        Result<MethodOutput> r = run_patch(skeleton, in, s);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    PatchParams s = patch_settings(1);
    fails_with(s, {}, "expected at least one input");
    s.frames = 0;
    fails_with(s, one, "expected frames");
    s = patch_settings(1);
    s.frames = kMaxSynthesisFrames + 1;
    fails_with(s, one, "expected frames");
    s = patch_settings(1);
    s.overlap = 0;
    fails_with(s, one, "expected overlap");
    s.overlap = 2147483647;
    fails_with(s, one, "expected overlap");
    s = patch_settings(1);
    s.patch_frames = 2147483647;
    fails_with(s, one, "expected patch_frames");
    s = patch_settings(1);
    s.patch_frames = 0;
    fails_with(s, one, "expected patch_frames");
    s = patch_settings(1);
    s.min_jump = -1;
    fails_with(s, one, "expected min_jump");
    s = patch_settings(1);
    s.epsilon = std::nan("");
    fails_with(s, one, "expected epsilon");
    // Too short for one block.
    s = patch_settings(1);
    s.patch_frames = 600;
    fails_with(s, one, "expected an input clip of at least 620 frames");
    // min_jump larger than the clip: nowhere to jump to.
    s = patch_settings(1);
    s.min_jump = 600;
    fails_with(s, one, "min_jump");
    // Mismatched columns, non-finite values.
    Texture cut = one.front();
    cut.values.conservativeResize(Eigen::NoChange, cut.values.cols() - 1);
    cut.columns.pop_back();
    fails_with(patch_settings(1), {one.front(), cut}, "texture columns");
    Texture bad = one.front();
    bad.values(10, 10) = std::nan("");
    fails_with(patch_settings(1), {bad}, "expected finite values");
}

TEST_CASE("the overlap search equals the direct sum of squared differences", "[synth][patch]") {
    const Walks& w = subject07();
    const Eigen::RowVectorXd weights = texture_column_weights(w.textures);
    REQUIRE(weights.size() == w.textures.front().column_count());
    REQUIRE(weights.allFinite());
    const int n = 20;
    OverlapSearch search(w.textures, weights, n);
    REQUIRE(search.clip_count() == 9);
    const TextureMatrix tail = w.textures[3].values.middleRows(100, n);
    const std::vector<Eigen::VectorXd>& d = search.search(tail);
    for (int k = 0; k < 9; ++k) {
        REQUIRE(d[k].size() == w.textures[k].frame_count() - n + 1);
        for (int s : {0, 37, static_cast<int>(d[k].size()) - 1}) {
            const double direct = ((w.textures[k].values.middleRows(s, n) - tail).array().rowwise() * weights.array())
                                      .matrix()
                                      .squaredNorm();
            CHECK(d[k][s] == Approx(direct).epsilon(1e-9).margin(1e-9));
        }
    }
    // The tail's own window is a perfect match; everything else is worse.
    CHECK(d[3][100] == Approx(0.0).margin(1e-8));
    Eigen::Index best = 0;
    d[3].minCoeff(&best);
    CHECK(best == 100);
}

TEST_CASE("patch grows a walk from all subject-07 walks", "[synth][patch][real]") {
    const Walks& w = subject07();
    const Skeleton& skeleton = w.motions.front().skeleton;
    const PatchParams settings = patch_settings(11);
    Result<MethodOutput> r = run_patch(skeleton, w.textures, settings);
    REQUIRE(r.ok());
    const MethodOutput& out = r.value();
    const int n = settings.overlap;

    SECTION("length, finiteness, determinism, seeds") {
        CHECK(out.values.rows() == settings.frames);
        CHECK(out.values.cols() == w.textures.front().column_count());
        CHECK(out.values.allFinite());
        Result<MethodOutput> again = run_patch(skeleton, w.textures, settings);
        REQUIRE(again.ok());
        CHECK(again->values == out.values);
        CHECK(again->provenance.frame == out.provenance.frame);
        Result<MethodOutput> other = run_patch(skeleton, w.textures, patch_settings(12));
        REQUIRE(other.ok());
        CHECK((other->values - out.values).cwiseAbs().maxCoeff() > 1.0);
        // (1500 - 140) / 120 -> 12 more pieces after the first block.
        CHECK(out.seams.size() == 12);
    }

    SECTION("never copies the input whole; uses several clips") {
        const int run = longest_verbatim_run(out.provenance);
        CHECK(run <= settings.patch_frames + n);
        CHECK(run >= settings.patch_frames - n);  // the middle of each piece is verbatim
        std::set<int> clips;
        for (Eigen::Index r2 = 0; r2 < out.provenance.clip.rows(); ++r2) clips.insert(out.provenance.clip(r2, 0));
        clips.erase(-1);
        CHECK(clips.size() >= 3);
    }

    SECTION("channels stay continuous across the seams") {
        // Joining two different frames adds at most their difference to one step; the DP picks
        // cuts where that is small and the 4-frame fade spreads it. Twice the largest step
        // anywhere in nine clips leaves room for that and still catches a real jump (a missed
        // cut jumps by a whole stride's swing, tens of times a 120 fps step).
        const Eigen::RowVectorXd limit = 2.0 * max_input_steps(w.textures);
        const TextureMatrix steps =
            (out.values.bottomRows(out.values.rows() - 1) - out.values.topRows(out.values.rows() - 1)).cwiseAbs();
        int over = 0;
        for (Eigen::Index c = 0; c < steps.cols(); ++c)
            if (w.textures.front().columns[c].is_angle && limit[c] > 0.0)
                over += (steps.col(c).array() > limit[c] + 1e-9).count();
        CHECK(over == 0);

        // Seam steps against the inputs' own frame-to-frame distribution (weighted units).
        const Eigen::RowVectorXd weights = texture_column_weights(w.textures);
        std::vector<double> input_steps;
        for (const Texture& t : w.textures) {
            const std::vector<double> s = weighted_steps(t.values, weights);
            input_steps.insert(input_steps.end(), s.begin(), s.end());
        }
        const std::vector<double> output_steps = weighted_steps(out.values, weights);
        std::vector<double> seam_steps;  // the largest step within each overlap
        for (size_t i = 0; i < out.seams.size(); ++i) {
            const int row = settings.overlap + settings.patch_frames + static_cast<int>(i) * settings.patch_frames - n;
            double worst = 0.0;
            for (int rr = std::max(row - 1, 2); rr < row + n + 1; ++rr) worst = std::max(worst, output_steps[rr - 2]);
            seam_steps.push_back(worst);
        }
        const double p50 = percentile(input_steps, 0.5), p99 = percentile(input_steps, 0.99),
                     pmax = percentile(input_steps, 1.0);
        const double seam_median = percentile(seam_steps, 0.5), seam_max = percentile(seam_steps, 1.0);
        std::printf(
            "patch seams: largest step per overlap median %.3f max %.3f; input steps median %.3f p99 %.3f max %.3f\n",
            seam_median, seam_max, p50, p99, pmax);
        CHECK(seam_median <= p99);
        CHECK(seam_max <= 2.0 * pmax);
    }

    SECTION("around a seam each joint switches source at its own cut, within the gap of its parent") {
        const auto groups = joint_column_groups(skeleton, w.textures.front().columns);
        const SeamParams defaults;
        int seams_with_spread = 0;
        for (size_t i = 0; i < out.seams.size(); ++i) {
            const int row = settings.overlap + settings.patch_frames + static_cast<int>(i) * settings.patch_frames - n;
            // A column's switch: the first overlap row no longer from the previous piece.
            std::vector<int> switch_row(groups.size(), -1);
            for (size_t j = 0; j < groups.size(); ++j) {
                for (int c : groups[j]) {
                    int first = n;
                    for (int t = 0; t < n; ++t) {
                        const bool from_a =
                            out.provenance.clip(row + t, c) == out.provenance.clip(row - 1, c) &&
                            out.provenance.frame(row + t, c) == out.provenance.frame(row - 1, c) + t + 1;
                        if (!from_a) {
                            first = t;
                            break;
                        }
                    }
                    if (switch_row[j] < 0) switch_row[j] = first;
                    CHECK(switch_row[j] == first);  // all columns of a joint switch together
                }
            }
            int lo = n, hi = -1;
            for (int j = 0; j < skeleton.joint_count(); ++j) {
                if (switch_row[j] < 0) continue;
                lo = std::min(lo, switch_row[j]);
                hi = std::max(hi, switch_row[j]);
                int p = skeleton.joints[j].parent, depth = 1;
                while (p >= 0 && switch_row[p] < 0) {
                    p = skeleton.joints[p].parent;
                    ++depth;
                }
                if (p >= 0) CHECK(std::abs(switch_row[j] - switch_row[p]) <= depth * defaults.max_neighbor_gap);
            }
            if (hi > lo) ++seams_with_spread;
            // After the overlap every sample comes from the new piece.
            CHECK(out.provenance.clip(row + n, 0) >= 0);
        }
        CHECK(seams_with_spread >= 1);  // the cut is per joint, not one row for all
    }
}

TEST_CASE("patch on one clip jumps at least min_jump frames", "[synth][patch][real]") {
    const Walks& w = subject07();
    PatchParams s = patch_settings(3);
    s.frames = 1000;
    s.min_jump = 90;
    s.epsilon = 0.0;
    Result<MethodOutput> r = run_patch(w.motions.front().skeleton, {w.textures[3]}, s);
    REQUIRE(r.ok());
    const Provenance& p = r->provenance;
    // Where a piece starts (the row after its overlap), its source frame is at least min_jump
    // from where the previous piece's continuation would have been.
    for (size_t i = 0; i < r->seams.size(); ++i) {
        const int row = s.overlap + s.patch_frames + static_cast<int>(i) * s.patch_frames;
        const int previous_end = p.frame(row - s.overlap - 1, 0);  // last row before the overlap, root column
        const int here = p.frame(row, 0);
        CHECK(std::abs(here - (previous_end + s.overlap + 1)) >= s.min_jump);
    }
    CHECK(longest_verbatim_run(p) <= s.patch_frames + s.overlap);
}
