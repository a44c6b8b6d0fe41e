// Strides: right-foot touchdowns against the independent autocorrelation cycle detector on
// every walk of shared/mocap, manual boundaries, statistics.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/analysis/strides.h"
#include "core/fk.h"
#include "core/gen/walk_generator.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;

namespace {

struct Walk {
    const char* path;
    const char* asf;
    double readme_period_s;      // the README's independently measured gait cycle, 0 if none
    bool synthetic_first_frame;  // the 2008 cgspeed conversion's added first frame (README "Traps")
};

// Every walk in shared/mocap that has a skeleton: 02_01 and 02_02 have no 02.asf, so 02_01
// is taken in its two BVH conversions and 02_02 (AMC only) is left out.
const Walk kWalks[] = {
    {"cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 1.07, false},
    {"cmu-amc/mocapPlayer/07_02-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 1.20, false},  // really 07_03
    {"cmu-amc/mocapPlayer/07_04-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 1.57, false},
    {"cmu-amc/mocapPlayer/07_06-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-amc/mocapPlayer/07_07-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-amc/mocapPlayer/07_08-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-amc/mocapPlayer/07_09-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-amc/mocapPlayer/07_10-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 0, false},
    {"cmu-bvh/delfem2/walk.bvh", "", 1.10, true},  // 02_01
    {"cmu-bvh/InverseKinematics/02_01.bvh", "", 1.10, false},
    {"cmu-bvh/motion-viewer/07_01.bvh", "", 1.07, true},
    {"cmu-bvh/motion-viewer/07_03.bvh", "", 1.20, true},
    {"cmu-bvh/motion-viewer/07_05.bvh", "", 1.57, true},
    {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", "", 1.30, true},
    {"bvh-dialects/bandai-namco/dataset-1_walk_normal_001.bvh", "", 1.10, false},
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", "", 1.10, false},
    {"bvh-dialects/games-105/walk_forward.bvh", "", 0.93, false},
};

Motion load(const Walk& walk) {
    LoadOptions options;
    if (*walk.asf) options.asf = test::mocap(walk.asf);
    Result<Motion> m = load_motion(test::mocap(walk.path), options);
    if (!m) FAIL(m.error().to_string());
    Motion motion = std::move(m).value();
    if (walk.synthetic_first_frame) {
        FrameImage rest = motion.frames.bottomRows(motion.frame_count() - 1);
        motion.frames = rest;
    }
    return motion;
}

struct TouchdownPeriod {
    double seconds = 0.0;
    int strides = 0;
    bool from_steps = false;  // fewer than two right touchdowns: twice the mean step
};

// The stride period from the contacts: the mean right-to-right touchdown interval. A clip
// with a single right touchdown (games-105's 1.1 cycles) has no whole stride; then a stride
// is taken as two steps, twice the mean interval between successive left/right touchdowns.
TouchdownPeriod touchdown_period(const Motion& m, const FootContacts& c) {
    TouchdownPeriod out;
    const std::vector<Stride> strides = strides_from_boundaries(stride_boundaries(c));
    out.strides = static_cast<int>(strides.size());
    if (!strides.empty()) {
        out.seconds = stride_statistics(m, strides).mean_seconds;
        return out;
    }
    std::vector<int> all = touchdowns(c.left);
    const std::vector<int> right = touchdowns(c.right);
    all.insert(all.end(), right.begin(), right.end());
    std::sort(all.begin(), all.end());
    if (all.size() < 2) return out;
    out.seconds = 2.0 * double(all.back() - all.front()) / double(all.size() - 1) / m.fps;
    out.from_steps = true;
    return out;
}

struct Row {
    std::string name;
    TouchdownPeriod touchdown;
    CyclePeriod cycle;
    double readme = 0.0;
};

Row measure(const std::string& name, const Motion& m, double readme) {
    Result<Feet> feet = find_feet(m.skeleton);
    if (!feet) FAIL(feet.error().to_string());
    const FootContacts c = detect_contacts(m, forward_kinematics(m), *feet);
    return {name, touchdown_period(m, c), detect_cycle_period(m), readme};
}

void print_row(const Row& r) {
    char readme[32] = "-";
    if (r.readme > 0) std::snprintf(readme, sizeof readme, "%.2f", r.readme);
    std::printf("%-58s %7.3f%s %3d  %7.3f %6.2f  %6s  %+6.1f%%\n", r.name.c_str(), r.touchdown.seconds,
                r.touchdown.from_steps ? "*" : " ", r.touchdown.strides, r.cycle.seconds, r.cycle.score, readme,
                100.0 * (r.touchdown.seconds - r.cycle.seconds) / r.cycle.seconds);
}

}  // namespace

TEST_CASE("touchdown strides and the autocorrelation period agree on every walk", "[strides]") {
    std::vector<Row> rows;
    for (const Walk& w : kWalks) rows.push_back(measure(w.path, load(w), w.readme_period_s));
    WalkParams params;
    params.strides = 8;
    const Motion generated = generate_walk(params);
    rows.push_back(measure("generated walk (8 strides, 1.1 s mean)", generated, params.stride_duration_s));
    const std::string asset = std::string(MOTEX_SOURCE_DIR) + "/assets/walk.bvh";
    if (std::filesystem::exists(asset)) {
        Result<Motion> m = load_motion(asset);
        REQUIRE(m.ok());
        rows.push_back(measure("assets/walk.bvh", *m, 0.0));
    }
    std::printf("\n%-58s %8s %3s  %7s %6s  %6s  %7s\n", "clip", "touch s", "n", "acf s", "score", "README", "td-acf");
    for (const Row& r : rows) print_row(r);
    std::printf("(* fewer than two right touchdowns: twice the mean step interval)\n\n");
    for (const Row& r : rows) {
        INFO(r.name);
        REQUIRE(r.cycle.found);
        REQUIRE(r.touchdown.seconds > 0.0);
        CHECK(std::abs(r.touchdown.seconds - r.cycle.seconds) < 0.10 * r.cycle.seconds);
        if (r.readme > 0.0) {
            CHECK(std::abs(r.cycle.seconds - r.readme) < 0.10 * r.readme);
            CHECK(std::abs(r.touchdown.seconds - r.readme) < 0.10 * r.readme);
        }
        CHECK(r.cycle.score > 0.5);
    }
}

TEST_CASE("the cycle detector takes the stride, not the step", "[strides]") {
    const Motion m = load(kWalks[16]);  // Bandai set 2: 8 strides of 1.10 s
    // Allowing lags down to a step: the step peak (mirrored legs) loses to the stride's.
    const CyclePeriod wide = detect_cycle_period(m, 0.3, 2.0);
    REQUIRE(wide.found);
    CHECK(wide.seconds == Approx(1.10).margin(0.05));
    // Lags up to 0.8 s only: the root and spine repeat after a step, but the legs and arms
    // are mirrored there and pull the mean down, so a step is not even a local peak.
    CHECK_FALSE(detect_cycle_period(m, 0.3, 0.8).found);
    // The generated walk knows its stride exactly.
    WalkParams params;
    params.strides = 10;
    params.stride_duration_s = 1.6;
    params.variation = 0.0;
    const CyclePeriod slow = detect_cycle_period(generate_walk(params), 0.3, 2.0);
    REQUIRE(slow.found);
    CHECK(slow.seconds == Approx(1.6).margin(0.02));
}

TEST_CASE("manual boundaries override automatic ones", "[strides]") {
    CHECK(strides_from_boundaries({}).empty());
    CHECK(strides_from_boundaries({12}).empty());
    const std::vector<Stride> s = strides_from_boundaries({75, 10, 40, 40});  // unsorted, repeated
    REQUIRE(s.size() == 2);
    CHECK(s[0].first == 10);
    CHECK(s[0].last == 39);
    CHECK(s[0].length() == 30);
    CHECK(s[1].first == 40);
    CHECK(s[1].last == 74);

    // The generated walk's planned touchdowns as manual marks: its statistics follow the plan.
    WalkParams params;
    params.strides = 6;
    const Motion walk = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    std::vector<int> marks;
    for (size_t i = 0; i + 1 < plan.stride_start_s.size(); ++i)
        marks.push_back(int(std::lround(plan.stride_start_s[i] * walk.fps)));
    const StrideStats stats = stride_statistics(walk, strides_from_boundaries(marks));
    double mean_duration = 0.0, mean_length = 0.0;
    for (int i = 0; i + 1 < params.strides; ++i) {  // the marks give strides - 1 whole strides
        mean_duration += plan.stride_duration_s[size_t(i)];
        mean_length += plan.stride_length_cm[size_t(i)] / 100.0;
    }
    mean_duration /= params.strides - 1;
    mean_length /= params.strides - 1;
    CHECK(stats.count == params.strides - 1);
    CHECK(stats.mean_seconds == Approx(mean_duration).margin(1.0 / walk.fps));
    CHECK(stats.mean_frames == Approx(stats.mean_seconds * walk.fps));
    CHECK(stats.std_frames > 0.5);  // the strides vary (variation 0.04 of ~130 frames)
    CHECK(stats.std_frames < 10.0);
    // The root travels what the feet do over a whole stride, to a few centimetres.
    CHECK(stats.mean_length_m == Approx(mean_length).margin(0.03));
    CHECK(stats.std_length_m < 0.1);
}

TEST_CASE("stride statistics of 07_05 in seconds and metres", "[strides]") {
    const Motion m = load(kWalks[3]);
    Result<Feet> feet = find_feet(m.skeleton);
    REQUIRE(feet.ok());
    const FootContacts c = detect_contacts(m, forward_kinematics(m), *feet);
    const StrideStats stats = stride_statistics(m, strides_from_boundaries(stride_boundaries(c)));
    CHECK(stats.count == 2);
    CHECK(stats.mean_seconds == Approx(1.55).margin(0.03));
    // A slow walk: about 1.5 m per stride (the README's 07_05 covers ~4.3 s at ~1 m/s).
    CHECK(stats.mean_length_m == Approx(1.5).margin(0.1));
}

TEST_CASE("strides: invalid input", "[strides]") {
    const Motion m = load(kWalks[0]);
    SECTION("strides outside the clip are ignored") {
        const StrideStats stats = stride_statistics(m, {{-5, 10}, {20, 10}, {300, 100000}, {10, 50}});
        CHECK(stats.count == 1);
        CHECK(stats.mean_frames == 41.0);
        CHECK(stats.std_frames == 0.0);
    }
    SECTION("no strides") { CHECK(stride_statistics(m, {}).count == 0); }
    SECTION("cycle detector on bad ranges and clips") {
        CHECK_FALSE(detect_cycle_period(m, 1.0, 0.5).found);
        CHECK_FALSE(detect_cycle_period(m, -1.0, 2.0).found);
        CHECK_FALSE(detect_cycle_period(m, std::nan(""), 2.0).found);
        CHECK_FALSE(detect_cycle_period(m, 10.0, 20.0).found);  // longer than the clip
        Motion empty = m;
        empty.frames.resize(0, m.channel_count());
        CHECK_FALSE(detect_cycle_period(empty).found);
        CHECK(stride_statistics(empty, {{0, 10}}).count == 0);
        Motion still = m;
        still.frames.setZero();  // constant: nothing repeats
        CHECK_FALSE(detect_cycle_period(still).found);
    }
}
