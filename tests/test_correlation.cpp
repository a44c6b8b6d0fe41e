// Pearson correlation between channels (paper Sec. 4) and the foot-slide detector (Sec. 6).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/analysis/contacts.h"
#include "core/analysis/correlation.h"
#include "core/io/motion_file.h"
#include "core/root_motion.h"
#include "support.h"

using namespace motex;

namespace {

Motion load_07_05() {
    Result<Motion> m = load_motion(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    if (!m) FAIL(m.error().to_string());
    Motion motion = std::move(m).value();
    FrameImage rest = motion.frames.bottomRows(motion.frame_count() - 1);  // the cgspeed T-pose frame
    motion.frames = rest;
    return motion;
}

// The textbook formula, one pair at a time, with sums rather than matrix products.
double naive_pearson(const Eigen::MatrixXd& v, int a, int b) {
    const int n = static_cast<int>(v.rows());
    double sa = 0, sb = 0;
    for (int t = 0; t < n; ++t) {
        sa += v(t, a);
        sb += v(t, b);
    }
    const double ma = sa / n, mb = sb / n;
    double sab = 0, saa = 0, sbb = 0;
    for (int t = 0; t < n; ++t) {
        sab += (v(t, a) - ma) * (v(t, b) - mb);
        saa += (v(t, a) - ma) * (v(t, a) - ma);
        sbb += (v(t, b) - mb) * (v(t, b) - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

int column(const Motion& m, const char* joint, ChannelType channel) {
    return m.column_of(*m.skeleton.find(joint), channel);
}

double mean_over(const std::vector<double>& values, const std::vector<bool>& where) {
    double sum = 0;
    int n = 0;
    for (size_t t = 0; t < values.size(); ++t)
        if (where[t]) {
            sum += values[t];
            ++n;
        }
    return n > 0 ? sum / n : NAN;
}

}  // namespace

TEST_CASE("pearson correlation of a real clip", "[correlation]") {
    const Motion m = load_07_05();
    const Eigen::MatrixXd v = m.frames;
    const Eigen::MatrixXd rho = pearson_correlation(v);
    REQUIRE(rho.rows() == m.channel_count());
    REQUIRE(rho.cols() == m.channel_count());
    CHECK((rho - rho.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK(rho.diagonal() == Eigen::VectorXd::Ones(m.channel_count()));
    CHECK(rho.allFinite());
    CHECK(rho.cwiseAbs().maxCoeff() <= 1.0);

    const int left_hip = column(m, "LeftUpLeg", ChannelType::Xrotation);
    const int right_hip = column(m, "RightUpLeg", ChannelType::Xrotation);
    const int left_knee = column(m, "LeftLeg", ChannelType::Xrotation);
    const int root_x = column(m, "Hips", ChannelType::Xposition);
    const int head_y = column(m, "Head", ChannelType::Yrotation);
    for (auto [a, b] : {std::pair{left_hip, right_hip}, {left_hip, left_knee}, {root_x, head_y}, {left_knee, root_x}}) {
        INFO(m.column_name(a) << " vs " << m.column_name(b));
        CHECK(rho(a, b) == Approx(naive_pearson(v, a, b)).margin(1e-10));
    }
    // Walking swings the thighs in opposition: measured -0.92 on 07_05 (legs half a stride apart).
    CHECK(rho(left_hip, right_hip) < -0.85);

    const std::vector<CorrelationPair> top = top_correlations(rho, 10);
    REQUIRE(top.size() == 10);
    for (size_t i = 0; i < top.size(); ++i) {
        CHECK(top[i].a < top[i].b);
        CHECK(top[i].rho == rho(top[i].a, top[i].b));
        if (i > 0) CHECK(std::abs(top[i].rho) <= std::abs(top[i - 1].rho));
    }
    // No pair outside the top ten is stronger than the tenth.
    double outside = 0.0;
    for (int a = 0; a < rho.rows(); ++a)
        for (int b = a + 1; b < rho.cols(); ++b) {
            bool listed = false;
            for (const CorrelationPair& p : top) listed = listed || (p.a == a && p.b == b);
            if (!listed) outside = std::max(outside, std::abs(rho(a, b)));
        }
    CHECK(outside <= std::abs(top.back().rho));
}

TEST_CASE("constant columns correlate 0, never NaN", "[correlation]") {
    Eigen::MatrixXd v(6, 4);
    v.col(0) << 1, 2, 3, 4, 5, 6;
    v.col(1).setConstant(5.0);
    v.col(2) << 6, 5, 4, 3, 2, 1;
    v.col(3).setConstant(1e8 + 0.1);  // its mean is not exactly representable: rounding noise only
    const Eigen::MatrixXd rho = pearson_correlation(v);
    CHECK(rho.allFinite());
    CHECK(rho(0, 2) == Approx(-1.0));
    for (int c = 0; c < 4; ++c) {
        CHECK(rho(c, c) == 1.0);
        if (c != 1) CHECK(rho(1, c) == 0.0);
        if (c != 3) CHECK(rho(3, c) == 0.0);
    }
    SECTION("one frame: everything is constant") {
        const Eigen::MatrixXd one = pearson_correlation(v.topRows(1));
        CHECK(one == Eigen::MatrixXd::Identity(4, 4));
    }
    SECTION("no frames, no columns") {
        CHECK(pearson_correlation(Eigen::MatrixXd(0, 3)) == Eigen::MatrixXd::Identity(3, 3));
        CHECK(pearson_correlation(Eigen::MatrixXd(5, 0)).size() == 0);
    }
}

TEST_CASE("top correlations: counts and bad input", "[correlation]") {
    Eigen::MatrixXd rho(3, 3);
    rho << 1, 0.2, -0.9, 0.2, 1, 0.5, -0.9, 0.5, 1;
    const std::vector<CorrelationPair> all = top_correlations(rho, 100);  // more than there are
    REQUIRE(all.size() == 3);
    CHECK((all[0].a == 0 && all[0].b == 2 && all[0].rho == -0.9));
    CHECK((all[1].a == 1 && all[1].b == 2));
    CHECK((all[2].a == 0 && all[2].b == 1));
    CHECK(top_correlations(rho, 0).empty());
    CHECK(top_correlations(rho, -4).empty());
    CHECK(top_correlations(Eigen::MatrixXd(2, 3), 5).empty());
}

TEST_CASE("foot-slide correlation: low in stance, high when the planted foot slides", "[correlation]") {
    const Motion m = load_07_05();
    Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    const PoseTrack poses = forward_kinematics(m);
    const FootContacts contacts = detect_contacts(m, poses, *feet);
    const FootSlideSignal real = foot_slide_correlation(m, poses, *feet, 15);
    REQUIRE(real.left.size() == size_t(m.frame_count()));
    // A planted foot does not follow the root (measured -0.10 left).
    CHECK(mean_over(real.left, contacts.left) < 0.2);
    CHECK(mean_over(real.right, contacts.right) < 0.2);

    // The same clip with the left foot dragged along by the root while it is in contact.
    PoseTrack sliding = poses;
    const int root = root_motion_joint(m);
    Vec3 root_at_touchdown(0.0), ankle_at(0.0), toe_at(0.0);
    for (int t = 0; t < m.frame_count(); ++t) {
        if (!contacts.left[size_t(t)]) continue;
        if (t == 0 || !contacts.left[size_t(t - 1)]) {
            root_at_touchdown = poses.at(t, root).position;
            ankle_at = poses.at(t, feet->left.ankle).position;
            toe_at = poses.at(t, feet->left.toe).position;
        }
        Vec3 drift = poses.at(t, root).position - root_at_touchdown;
        drift.y = 0.0;
        sliding.frame(t)[size_t(feet->left.ankle)].position = ankle_at + drift;
        sliding.frame(t)[size_t(feet->left.toe)].position = toe_at + drift;
    }
    const FootSlideSignal slid = foot_slide_correlation(m, sliding, *feet, 15);
    CHECK(mean_over(slid.left, contacts.left) > 0.7);  // measured 0.88
    CHECK(slid.right == real.right);                   // the other foot is untouched
}

TEST_CASE("foot-slide correlation: invalid input", "[correlation]") {
    const Motion m = load_07_05();
    const PoseTrack poses = forward_kinematics(m);
    Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    SECTION("a window below three frames is three") {
        CHECK(foot_slide_correlation(m, poses, *feet, -5).left == foot_slide_correlation(m, poses, *feet, 3).left);
    }
    SECTION("feet outside the skeleton give zeros") {
        Feet wrong;
        wrong.left.ankle = 1000;
        const FootSlideSignal s = foot_slide_correlation(m, poses, wrong);
        CHECK(s.left == std::vector<double>(size_t(m.frame_count()), 0.0));
        CHECK(s.right == std::vector<double>(size_t(m.frame_count()), 0.0));
    }
    SECTION("no frames") {
        Motion empty = m;
        empty.frames.resize(0, m.channel_count());
        const FootSlideSignal s = foot_slide_correlation(empty, PoseTrack(), *feet);
        CHECK(s.left.empty());
        CHECK(s.right.empty());
    }
    SECTION("a huge window is the whole clip, finite") {
        const FootSlideSignal s = foot_slide_correlation(m, poses, *feet, 1 << 30);
        for (double x : s.left) REQUIRE(std::isfinite(x));
    }
}
