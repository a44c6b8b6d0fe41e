// The single-example suite (core/analysis/diversity.h) on constructed cases whose answers are
// known: the input itself, a constant pose, a shuffle of whole strides of a real walk, two
// identical outputs, and the 120 -> 30 fps subsampling.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/analysis/contacts.h"
#include "core/analysis/diversity.h"
#include "core/analysis/feet.h"
#include "core/analysis/strides.h"
#include "core/fk.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;

namespace {

Motion load(const std::string& relative) {
    Result<Motion> m = load_motion(test::mocap(relative), {});
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

// The 2008 cgspeed conversions start with a synthetic T-pose frame (mocap README, Traps).
Motion cmu_07_05() {
    Motion m = load("cmu-bvh/motion-viewer/07_05.bvh");
    m.frames = FrameImage(m.frames.bottomRows(m.frames.rows() - 1));
    return m;
}

Motion with_rows(const Motion& m, const FrameImage& rows) {
    Motion out = m;
    out.frames = rows;
    return out;
}

Motion constant_pose(const Motion& m, int frame, int frames) {
    FrameImage rows(frames, m.frames.cols());
    for (int t = 0; t < frames; ++t) rows.row(t) = m.frames.row(frame);
    return with_rows(m, rows);
}

std::vector<Stride> strides_of(const Motion& m) {
    const Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    return strides_from_boundaries(stride_boundaries(detect_contacts(m, forward_kinematics(m), *feet)));
}

// The whole strides in reverse order, twice: every stride copied verbatim, none next to
// the stride it follows in the input.
Motion shuffled_strides(const Motion& m, const std::vector<Stride>& strides) {
    std::vector<int> order;
    for (int pass = 0; pass < 2; ++pass)
        for (int k = int(strides.size()) - 1; k >= 0; --k) order.push_back(k);
    int frames = 0;
    for (const int k : order) frames += strides[size_t(k)].length();
    FrameImage rows(frames, m.frames.cols());
    int at = 0;
    for (const int k : order) {
        const Stride& s = strides[size_t(k)];
        rows.middleRows(at, s.length()) = m.frames.middleRows(s.first, s.length());
        at += s.length();
    }
    return with_rows(m, rows);
}

SingleExampleMetrics measure(const Motion& input, const std::vector<const Motion*>& outputs) {
    const Result<SingleExampleMetrics> r = measure_single_example({&input}, outputs);
    if (!r) FAIL(r.error().to_string());
    return r.value();
}

// Mean feature distance between frames `offset` apart at the clip's own rate.
double mean_offset_cost(const Motion& m, int offset) {
    const Eigen::MatrixXd f = single_example_features(m, 1, 0.54);
    double sum = 0.0;
    for (Eigen::Index t = 0; t + offset < f.rows(); ++t) sum += (f.row(t) - f.row(t + offset)).norm();
    return sum / double(f.rows() - offset);
}

}  // namespace

TEST_CASE("120 fps is evaluated every 4th frame, 30 fps every frame, with the joint set reported") {
    CHECK(evaluation_step(120.0, 30.0) == 4);
    CHECK(evaluation_step(30.0, 30.0) == 1);
    CHECK(evaluation_step(60.0, 30.0) == 2);
    CHECK(evaluation_step(24.0, 30.0) == 1);
    CHECK(evaluation_step(120.0, 60.0) == 2);

    const Motion walk = cmu_07_05();  // 517 frames at 120 fps
    const SingleExampleMetrics m = measure(walk, {&walk});
    CHECK(m.fps == Approx(30.0));
    CHECK(m.input_frames == std::vector<int>{130});  // frames 0, 4, ..., 516
    CHECK(m.output_frames == std::vector<int>{130});
    CHECK(m.joints.size() == 31);  // CMU BVH: every joint but the end sites
    CHECK(m.joints.front() == "Hips");
    CHECK(m.contact_joints.size() == 4);  // ankle and toe of each foot
    CHECK(m.features == 31 * 6 + 4);

    const Eigen::MatrixXd every_4th = single_example_features(walk, 4, 0.54);
    const Eigen::MatrixXd all = single_example_features(walk, 1, 0.54);
    REQUIRE(every_4th.rows() == 130);
    // The rotations of evaluated frame r are those of clip frame 4 r.
    CHECK((every_4th.row(10).head(186) - all.row(40).head(186)).norm() == Approx(0.0).margin(1e-12));

    SingleExampleParams at_120;
    at_120.fps = 120.0;
    const Result<SingleExampleMetrics> full = measure_single_example({&walk}, {&walk}, at_120);
    REQUIRE(full.ok());
    CHECK(full->input_frames == std::vector<int>{517});
    CHECK(full->fps == Approx(120.0));
}

TEST_CASE("6D features are the first two rows of the local rotation matrix, root position dropped") {
    const Motion walk = cmu_07_05();
    const Eigen::MatrixXd f = single_example_features(walk, 1, 0.54);
    for (const int t : {0, 100, 400}) {
        const Quat q = local_transform(walk.skeleton.joints[0], frame_span(walk.frames, t)).rotation;
        const glm::dmat3 r = glm::mat3_cast(q);
        CHECK(f(t, 0) == Approx(r[0][0]).margin(1e-12));
        CHECK(f(t, 1) == Approx(r[1][0]).margin(1e-12));
        CHECK(f(t, 2) == Approx(r[2][0]).margin(1e-12));
        CHECK(f(t, 3) == Approx(r[0][1]).margin(1e-12));
        CHECK(f(t, 5) == Approx(r[2][1]).margin(1e-12));
    }
    // Moving the whole walk changes nothing: the root position is not a feature.
    Motion moved = walk;
    for (int c = 0; c < 3; ++c) moved.frames.col(c).array() += 1000.0;
    CHECK((single_example_features(moved, 1, 0.54) - f).norm() == Approx(0.0).margin(1e-12));
    // Contacts: the first frame never, a walk some of the time.
    CHECK(f.block(0, 186, 1, 4).sum() == 0.0);
    const double contact_share = f.rightCols(4).mean();
    CHECK(contact_share > 0.2);
    CHECK(contact_share < 0.9);
}

TEST_CASE("The input itself as its output: coverage 1, global and local diversity 0") {
    for (const char* file :
         {"cmu-bvh/motion-viewer/07_05.bvh", "bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"}) {
        INFO(file);
        const Motion walk = load(file);
        const SingleExampleMetrics m = measure(walk, {&walk});
        CHECK(m.coverage == 1.0);
        CHECK(m.global_diversity == Approx(0.0).margin(1e-9));
        CHECK(m.local_diversity == Approx(0.0).margin(1e-9));
        CHECK_FALSE(m.inter_diversity.has_value());
    }
}

// Mean feature distance between two frames drawn at random from the evaluated frames: chance.
double chance_cost(const Motion& m) {
    const Eigen::MatrixXd f = single_example_features(m, evaluation_step(m.fps, 30.0), 0.54);
    double sum = 0.0;
    for (Eigen::Index a = 0; a < f.rows(); ++a)
        for (Eigen::Index b = 0; b < f.rows(); ++b) sum += (f.row(a) - f.row(b)).norm();
    return sum / double(f.rows() * f.rows());
}

TEST_CASE("A constant pose covers nothing of a walk at a threshold below chance") {
    const Motion walk = cmu_07_05();
    const Motion still = constant_pose(walk, 200, 1040);
    SingleExampleParams strict;
    strict.coverage_threshold = 1.0;
    const Result<SingleExampleMetrics> m = measure_single_example({&walk}, {&still}, strict);
    REQUIRE(m.ok());
    CHECK(m->coverage == 0.0);
    // A still pose is as far from the walk as chance: two random frames of 07_05 differ by
    // 1.82 (most of it the 0/1 contact channels), a constant pose's best segments by 1.66.
    const double chance = chance_cost(walk);
    CHECK(chance == Approx(1.82).margin(0.01));
    CHECK(m->global_diversity > 0.85 * chance);
    CHECK(m->local_diversity > 0.75 * chance);
    // The papers' threshold 2.0 lies above chance on this slow 31-joint walk: a still pose
    // "covers" every window (Mixamo's dances, which it was set on, move far more).
    const SingleExampleMetrics papers = measure(walk, {&still});
    CHECK(papers.coverage > 0.5);
}

TEST_CASE("A shuffle of whole strides of CMU 07_05 covers it at a small global diversity") {
    const Motion walk = cmu_07_05();
    const std::vector<Stride> strides = strides_of(walk);
    REQUIRE(strides.size() >= 2);
    const Motion shuffle = shuffled_strides(walk, strides);
    const SingleExampleMetrics m = measure(walk, {&shuffle});
    INFO("coverage " << m.coverage << " global " << m.global_diversity << " local " << m.local_diversity);
    // Only the input's windows across a stride boundary the shuffle breaks, and those of its
    // partial strides at both ends, have no verbatim copy; a walk's next stride is close.
    CHECK(m.coverage > 0.9);
    // Copied strides start at clip frames that are not multiples of 4, so the evaluated
    // frames of a copy lie 1 to 3 clip frames off the input's evaluated frames: the split at
    // the copies costs at most about that offset per frame, plus the contact channels that
    // flip at a junction (at most sqrt(4) per junction frame).
    const int junctions = int(2 * strides.size()) - 1;
    const double bound = mean_offset_cost(walk, 2) + 2.0 * junctions / m.output_frames[0];
    CHECK(m.global_diversity > 0.0);
    CHECK(m.global_diversity < bound);
}

TEST_CASE("Inter diversity: 0 for two identical outputs, the mean frame distance otherwise") {
    const Motion walk = cmu_07_05();
    const SingleExampleMetrics same = measure(walk, {&walk, &walk});
    REQUIRE(same.inter_diversity.has_value());
    CHECK(*same.inter_diversity == 0.0);
    CHECK(same.per_output.size() == 2);

    const Motion still = constant_pose(walk, 200, 517);
    const SingleExampleMetrics two = measure(walk, {&walk, &still});
    REQUIRE(two.inter_diversity.has_value());
    const Eigen::MatrixXd a = single_example_features(walk, 4, 0.54);
    const Eigen::MatrixXd b = single_example_features(still, 4, 0.54);
    CHECK(*two.inter_diversity == Approx((a - b).norm() / double(a.rows())));
    CHECK(two.coverage == Approx((1.0 + two.per_output[1].coverage) / 2.0));
}

TEST_CASE("Errors say which motion does not fit") {
    const Motion walk = cmu_07_05();
    const Motion bandai = load("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh");
    const Result<SingleExampleMetrics> other = measure_single_example({&walk}, {&walk, &bandai});
    REQUIRE_FALSE(other.ok());
    CHECK(other.error().message.find("output 2") != std::string::npos);

    const Motion short_clip = constant_pose(walk, 0, 100);  // 25 frames at 30 fps
    const Result<SingleExampleMetrics> too_short = measure_single_example({&short_clip}, {&walk});
    REQUIRE_FALSE(too_short.ok());
    CHECK(too_short.error().message.find("input 1") != std::string::npos);
    CHECK(measure_single_example({}, {&walk}).ok() == false);
}

namespace {

// GANimator's nn_dp as its kernel computes it (group costs by running sums, then the
// O(L^2 x L_input) minimum over segment starts and input offsets), per output frame.
double reference_global_diversity(const Eigen::MatrixXd& out, const Eigen::MatrixXd& in, int tmin) {
    const Eigen::Index L = out.rows(), n = in.rows();
    Eigen::MatrixXd cost(L, n);
    for (Eigen::Index t = 0; t < L; ++t) cost.row(t) = (in.rowwise() - out.row(t)).rowwise().norm().transpose();
    std::vector<double> g(size_t(L) + 1, std::numeric_limits<double>::infinity());
    g[0] = 0.0;
    for (Eigen::Index i = tmin; i <= L; ++i)
        for (Eigen::Index l = 0; l <= i - tmin; ++l)
            for (Eigen::Index k = 0; k + (i - l) <= n; ++k) {
                double segment = 0.0;
                for (Eigen::Index s = 0; s < i - l; ++s) segment += cost(l + s, k + s);
                g[size_t(i)] = std::min(g[size_t(i)], g[size_t(l)] + segment);
            }
    return g[size_t(L)] / double(L);
}

}  // namespace

TEST_CASE("Global diversity equals the reference code's dynamic programme") {
    const Motion walk = cmu_07_05();
    const Motion shuffle = shuffled_strides(walk, strides_of(walk));
    const Motion still = constant_pose(walk, 300, 300);
    const Eigen::MatrixXd in = single_example_features(walk, 4, 0.54);
    for (const Motion* out : {&shuffle, &still}) {
        const SingleExampleMetrics m = measure(walk, {out});
        const double reference = reference_global_diversity(single_example_features(*out, 4, 0.54), in, 30);
        CHECK(m.global_diversity == Approx(reference).epsilon(1e-9));
    }
}
