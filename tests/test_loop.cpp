// Seamless stride loops (core/synth/loop.h) on CMU 07_05 and the Bandai walk.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "core/io/motion_file.h"
#include "core/synth/loop.h"
#include "core/texture.h"
#include "support.h"

using namespace motex;

namespace {

const Motion& walk_07_05() {
    static const Motion m = [] {
        Result<Motion> r = load_motion(test::mocap("cmu-amc/mocapPlayer/07_05-walk.amc"),
                                       {test::mocap("cmu-amc/mocapPlayer/07-walk.asf")});
        REQUIRE(r.ok());
        return std::move(*r);
    }();
    return m;
}

const Motion& bandai_walk() {
    static const Motion m = [] {
        Result<Motion> r = load_motion(test::mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"));
        REQUIRE(r.ok());
        return std::move(*r);
    }();
    return m;
}

// Weighted (texture_column_weights) distance between two rows of a texture.
double step(const TextureMatrix& v, Eigen::Index from, Eigen::Index to, const Eigen::RowVectorXd& w) {
    return ((v.row(to) - v.row(from)).array() * w.array()).matrix().norm();
}

std::vector<double> clip_steps(const Texture& t, const Eigen::RowVectorXd& w) {
    std::vector<double> out;
    for (int r = 2; r < t.frame_count(); ++r) out.push_back(step(t.values, r - 1, r, w));  // row 0 repeats row 1
    std::sort(out.begin(), out.end());
    return out;
}

double at_quantile(const std::vector<double>& sorted, double q) {
    return sorted[static_cast<size_t>(std::floor(q * static_cast<double>(sorted.size() - 1)))];
}

// Horizontal distance travelled by the root-motion joint between two frames (motion units).
double root_travel(const Motion& m, int from, int to) {
    const int joint = root_motion_joint(m);
    const int x = m.column_of(joint, ChannelType::Xposition);
    const int y = m.column_of(joint, ChannelType::Yposition);
    const int z = m.column_of(joint, ChannelType::Zposition);
    const int side = m.up_axis == UpAxis::Y ? z : y;
    return std::hypot(m.frames(to, x) - m.frames(from, x), m.frames(to, side) - m.frames(from, side));
}

void check_seamless(const Motion& clip, const LoopTexture& loop, const char* label) {
    const Texture texture = make_texture(clip);
    const Eigen::RowVectorXd w = texture_column_weights({texture});
    const std::vector<double> steps = clip_steps(texture, w);
    const TextureMatrix& v = loop.texture.values;
    const Eigen::Index last = v.rows() - 1;
    const double wrap = step(v, last, 0, w);
    double worst_inside = 0.0, worst_seam = 0.0;
    const int n = static_cast<int>(loop.cuts.empty() ? 0 : *std::max_element(loop.cuts.begin(), loop.cuts.end()) + 4);
    for (Eigen::Index r = 1; r <= last; ++r) {
        worst_inside = std::max(worst_inside, step(v, r - 1, r, w));
        if (r <= n) worst_seam = std::max(worst_seam, step(v, r - 1, r, w));
    }
    std::printf(
        "loop %s: frames %d..%d (%d), wrap step %.3f, largest step in the seam %.3f, anywhere %.3f; clip steps "
        "median %.3f p99 %.3f max %.3f\n",
        label, loop.start, loop.end - 1, static_cast<int>(v.rows()), wrap, worst_seam, worst_inside,
        at_quantile(steps, 0.5), at_quantile(steps, 0.99), at_quantile(steps, 1.0));
    CHECK(worst_seam <= at_quantile(steps, 0.99));
    CHECK(wrap <= at_quantile(steps, 0.99));
    CHECK(wrap >= 0.25 * at_quantile(steps, 0.5));  // not a duplicated frame
    CHECK(worst_inside <= 1.5 * at_quantile(steps, 1.0));
    CHECK(v.allFinite());
}

}  // namespace

TEST_CASE("make_loop rejects what cannot loop", "[loop]") {
    const Motion& m = walk_07_05();
    const Texture t = make_texture(m);
    auto fails_with = [&](int strides, double stride_frames, const LoopParams& p, const std::string& text) {
        Result<LoopTexture> r = make_loop_texture(m.skeleton, t, strides, stride_frames, p);
        REQUIRE_FALSE(r.ok());
        CHECK_THAT(r.error().message, Catch::Contains(text));
    };
    fails_with(0, 186.0, {}, "expected strides in [1, 517]");
    fails_with(2147483647, 186.0, {}, "expected strides in [1, 517]");
    LoopParams p;
    p.overlap = 0;
    fails_with(1, 186.0, p, "expected overlap in [1, 517]");
    p.overlap = 2147483647;
    fails_with(1, 186.0, p, "expected overlap in [1, 517]");
    fails_with(3, 186.0, {}, "expected a clip of at least");  // 3 strides of 07_05 do not fit
    fails_with(1, std::nan(""), {}, "expected a stride length");
    p = {};
    p.boundaries = {135, 322};
    fails_with(2, 0.0, p, "expected at least 3 boundaries");
    p.boundaries = {322, 135, 507};
    fails_with(1, 0.0, p, "expected ascending");
    p.boundaries = {135, 322, 900};
    fails_with(1, 0.0, p, "in [0, 517)");
    Result<Motion> too_many = make_loop(m, 6);
    REQUIRE_FALSE(too_many.ok());
    REQUIRE_FALSE(make_loop(m, 2147483647).ok());
}

TEST_CASE("a two-stride loop of 07_05 wraps without a jump or a duplicate", "[loop][real]") {
    const Motion& m = walk_07_05();
    LoopParams params;
    params.boundaries = {135, 322, 507};
    Result<LoopTexture> loop = make_loop_texture(m.skeleton, make_texture(m), 2, 0.0, params);
    REQUIRE(loop.ok());
    // Both ends within a tenth of a stride (19 frames) of the touchdowns; the end also leaves
    // room for the 20 overlap frames after it (517 - 20).
    CHECK(std::abs(loop->start - 135) <= 19);
    CHECK(loop->end <= 497);
    CHECK(loop->end >= 507 - 19);
    CHECK(loop->texture.values.rows() == loop->end - loop->start);
    check_seamless(m, *loop, "07_05 x2");

    // Provenance: rows after the overlap are the clip's frames in order; the last row is e-1
    // and the first row is frame e or s (or blended) per column.
    const Provenance& p = loop->provenance;
    const Eigen::Index last = p.frame.rows() - 1;
    CHECK((p.frame.row(last).array() == loop->end - 1).all());
    for (Eigen::Index c = 0; c < p.frame.cols(); ++c) {
        const int f = p.frame(0, c);
        CHECK((f == loop->end || f == loop->start || f == -1));
    }
    CHECK(static_cast<int>(loop->cuts.size()) == m.skeleton.joint_count());

    // As a motion: the root keeps walking, as far as the clip does over the same frames.
    Result<Motion> motion = make_loop(m, 2, params);
    REQUIRE(motion.ok());
    CHECK(motion->frame_count() == loop->end - loop->start);
    const double travelled = root_travel(*motion, 0, motion->frame_count() - 1);
    const double clip_travel = root_travel(m, loop->start, loop->end - 1);
    CHECK(travelled == Approx(clip_travel).epsilon(0.1));
    CHECK(travelled > 0.0);

    // Exported to BVH and read back: the same frame count (nothing appended), first != last.
    const std::string path = test::scratch_dir("loop") + "/loop_07_05.bvh";
    REQUIRE(save_motion(*motion, path).ok());
    Result<Motion> back = load_motion(path);
    REQUIRE(back.ok());
    CHECK(back->frame_count() == motion->frame_count());
    const Eigen::Index lastf = back->frames.rows() - 1;
    CHECK(
        (back->frames.row(0).tail(back->channel_count() - 6) - back->frames.row(lastf).tail(back->channel_count() - 6))
            .cwiseAbs()
            .maxCoeff() > 0.01);
}

TEST_CASE("loops found automatically on the Bandai walk", "[loop][real]") {
    const Motion& m = bandai_walk();
    // Contacts give touchdowns every 33 frames (30 fps); three strides make a 99-frame loop.
    Result<Motion> motion = make_loop(m, 3);
    REQUIRE(motion.ok());
    CHECK(std::abs(motion->frame_count() - 99) <= 2 * 3);
    // Same with only the cycle period (no boundaries): 3 x 33 frames +- 10%.
    Result<LoopTexture> by_period = make_loop_texture(m.skeleton, make_texture(m), 3, 33.0, {});
    REQUIRE(by_period.ok());
    const int length = by_period->end - by_period->start;
    CHECK(length >= 89);
    CHECK(length <= 109);
    check_seamless(m, *by_period, "bandai x3 by period");
    LoopParams params;
    params.boundaries = {32, 66, 99, 132, 165, 198, 231, 264};
    Result<LoopTexture> by_marks = make_loop_texture(m.skeleton, make_texture(m), 3, 0.0, params);
    REQUIRE(by_marks.ok());
    check_seamless(m, *by_marks, "bandai x3 by touchdowns");
    CHECK(by_marks->overlap_distance >= by_period->overlap_distance);  // the period search is the wider one
}
