// motex-cli's picture and table commands end to end: `image`, `correlation`, `loop`, on real
// files, checked against the engine's own numbers.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/analysis/correlation.h"
#include "core/io/motion_file.h"
#include "core/plot/colormap.h"
#include "core/texture.h"
#include "support.h"

using namespace motex;
using namespace motex::test;

namespace {

// As the engine commands read files: without a synthetic rest-pose first frame.
Motion load_or_fail(const std::string& path) {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    Result<Motion> m = load_motion(path, options);
    if (!m) FAIL(m.error().to_string());
    return std::move(*m);
}

std::vector<std::vector<std::string>> read_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string>& row = rows.emplace_back();
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    }
    return rows;
}

bool same_color(const std::array<int, 3>& a, const Rgb8& b) {
    return std::abs(a[0] - b[0]) <= 1 && std::abs(a[1] - b[1]) <= 1 && std::abs(a[2] - b[2]) <= 1;
}

}  // namespace

TEST_CASE("image writes the frame image: a row per frame, a column block per channel, viridis per channel") {
    const std::string file = mocap("cmu-bvh/motion-viewer/07_05.bvh");
    const Motion m = load_or_fail(file);
    const std::string png = scratch_dir("cli-image") + "/07_05.png";
    const CommandResult r = run_cli("image " + shell_quote(file) + " --png " + shell_quote(png) + " --column-pixels 3");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const RgbImage image = load_png(png);
    REQUIRE(image.width == 3 * m.channel_count());
    REQUIRE(image.height == m.frame_count());
    // The left hip's Z rotation swings: its lowest frame is dark purple, its highest yellow.
    const int column = m.column_of(*m.skeleton.find("LeftUpLeg"), ChannelType::Zrotation);
    REQUIRE(column >= 0);
    Eigen::Index lo = 0, hi = 0;
    m.frames.col(column).minCoeff(&lo);
    m.frames.col(column).maxCoeff(&hi);
    CHECK(same_color(image.at(3 * column + 1, int(lo)), sequential_color(0.0)));
    CHECK(same_color(image.at(3 * column + 1, int(hi)), sequential_color(1.0)));
    const double lo_value = m.frames(lo, column), range = m.frames(hi, column) - lo_value;
    for (int t : {0, 100, 333, m.frame_count() - 1})
        CHECK(same_color(image.at(3 * column, t), sequential_color((m.frames(t, column) - lo_value) / range)));
}

TEST_CASE("correlation writes the engine's rho as CSV and as a diverging heatmap") {
    const std::string file = mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh");
    const Motion m = load_or_fail(file);
    const Texture texture = make_texture(m);
    const Eigen::MatrixXd rho = pearson_correlation(texture.values);
    const std::string dir = scratch_dir("cli-correlation");
    const CommandResult r = run_cli("correlation " + shell_quote(file) + " --csv " + shell_quote(dir + "/rho.csv") +
                                    " --png " + shell_quote(dir + "/rho.png") + " --cell-pixels 2 --top 3");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto rows = read_csv(read_file(dir + "/rho.csv"));
    REQUIRE(rows.size() == size_t(rho.rows()) + 1);
    REQUIRE(rows[0].size() == size_t(rho.cols()) + 1);
    CHECK(rows[0][1] == texture_column_name(m.skeleton, texture.columns[0]));
    const std::vector<CorrelationPair> top = top_correlations(rho, 3);
    for (const CorrelationPair& p : top) {
        CHECK(std::stod(rows[size_t(p.a) + 1][size_t(p.b) + 1]) == Approx(p.rho).margin(1e-6));
        // The printed top pair names both channels.
        CHECK(r.out.find(texture_column_name(m.skeleton, texture.columns[size_t(p.a)])) != std::string::npos);
    }
    const RgbImage image = load_png(dir + "/rho.png");
    REQUIRE(image.width == 2 * rho.cols());
    REQUIRE(image.height == 2 * rho.rows());
    for (const CorrelationPair& p : top) CHECK(same_color(image.at(2 * p.b, 2 * p.a), diverging_color(p.rho)));
    CHECK(same_color(image.at(1, 1), diverging_color(1.0)));  // the diagonal
}

TEST_CASE("loop writes a loop of whole strides that re-imports") {
    const std::string file = mocap("cmu-bvh/motion-viewer/07_05.bvh");
    const std::string out = scratch_dir("cli-loop") + "/loop.bvh";
    const CommandResult r = run_cli("loop " + shell_quote(file) + " --strides 2 -o " + shell_quote(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const Motion loop = load_or_fail(out);
    const Motion clip = load_or_fail(file);
    // Two strides of 07_05: its gait cycle is 1.57 s (shared/mocap/README.md), 188 frames.
    CHECK(loop.frame_count() == Approx(2 * 188).epsilon(0.1));
    CHECK(loop.channel_count() == clip.channel_count());
    CHECK(r.out.find(std::to_string(loop.frame_count()) + " frames") != std::string::npos);
}

TEST_CASE("engine commands leave out the synthetic rest frame of the cgspeed conversions") {
    const std::string file = mocap("cmu-bvh/motion-viewer/07_05.bvh");
    Result<Motion> raw = load_motion(file);
    REQUIRE(raw.ok());
    CHECK(has_synthetic_rest_frame(*raw));
    CHECK(load_or_fail(file).frame_count() == raw->frame_count() - 1);
    // Files without one keep every frame: the IK re-export of 02_01, Bandai, an AMC, the default clip.
    for (const std::string& other : {mocap("cmu-bvh/InverseKinematics/02_01.bvh"),
                                     mocap("bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh"),
                                     std::string(MOTEX_SOURCE_DIR) + "/assets/walk.bvh"}) {
        Result<Motion> m = load_motion(other);
        REQUIRE(m.ok());
        CHECK_FALSE(has_synthetic_rest_frame(*m));
    }
    const std::string dir = scratch_dir("cli-rest-frame");
    const CommandResult dropped = run_cli("image " + shell_quote(file) + " --png " + shell_quote(dir + "/a.png"));
    const CommandResult kept =
        run_cli("image " + shell_quote(file) + " --keep-rest-frame --png " + shell_quote(dir + "/b.png"));
    REQUIRE(dropped.exit_code == 0);
    REQUIRE(kept.exit_code == 0);
    CHECK(load_png(dir + "/a.png").height == raw->frame_count() - 1);
    CHECK(load_png(dir + "/b.png").height == raw->frame_count());
}

TEST_CASE("bad arguments and files give a clear error and the right exit code") {
    const std::string file = mocap("cmu-bvh/motion-viewer/07_05.bvh");
    SECTION("a missing file is bad input and is named") {
        const CommandResult r = run_cli("image /nonexistent/walk.bvh --png /tmp/x.png");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("/nonexistent/walk.bvh") != std::string::npos);
    }
    SECTION("an unwritable output is bad input and is named") {
        const CommandResult r = run_cli("image " + shell_quote(file) + " --png /nonexistent/dir/x.png");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("/nonexistent/dir/x.png") != std::string::npos);
    }
    SECTION("a loop longer than the clip is refused") {
        const CommandResult r = run_cli("loop " + shell_quote(file) + " --strides 40 -o /tmp/never.bvh");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("07_05.bvh") != std::string::npos);
    }
    SECTION("a missing required option is bad usage") {
        CHECK(run_cli("image " + shell_quote(file)).exit_code == 2);
        CHECK(run_cli("correlation").exit_code == 2);
    }
}
