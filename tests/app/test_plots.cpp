// The app's plots end to end: `motex --screenshot --panel NAME` draws one panel alone, and we
// find the engine's numbers in its pixels (heatmap cells against rho through the diverging
// map, frame image columns against core's picture), check the provenance view and the metrics
// after a scripted synthesis, and the PNG exports.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "app/app_test_support.h"
#include "core/analysis/correlation.h"
#include "core/io/atomic_file.h"
#include "core/io/motion_file.h"
#include "core/plot/colormap.h"
#include "core/plot/pictures.h"
#include "core/texture.h"

using namespace motex;
using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

// The walk as the app shows it: without the cgspeed conversion's synthetic rest frame.
LoadOptions as_the_app_opens() {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;
    return options;
}

struct PlotGeometry {
    double x = 0, y = 0, width = 0, height = 0;
    int columns = 0, rows = 0;
};

// Reads "NAME plot X,Y WxH, C columns x R rows" from the app's output.
PlotGeometry parse_geometry(const std::string& out, const std::string& panel) {
    PlotGeometry g;
    const size_t at = out.find(panel + " plot ");
    if (at == std::string::npos) return g;
    if (std::sscanf(out.c_str() + at + panel.size() + 6, "%lf,%lf %lfx%lf, %d columns x %d rows", &g.x, &g.y, &g.width,
                    &g.height, &g.columns, &g.rows) != 6)
        return {};
    return g;
}

bool close_to(const std::array<int, 3>& p, const Rgb8& c, int tolerance) {
    for (int i = 0; i < 3; ++i)
        if (std::abs(p[size_t(i)] - int(c[size_t(i)])) > tolerance) return false;
    return true;
}

Rgb8 picture_pixel(const Picture& p, int x, int y) {
    const std::uint8_t* q = p.rgba.data() + (size_t(y) * size_t(p.width) + size_t(x)) * 4;
    return {q[0], q[1], q[2]};
}

// The centre pixel of cell (column, row) of a plot.
std::array<int, 3> cell_pixel(const RgbImage& image, const PlotGeometry& g, int column, int row) {
    const int x = int(g.x + (column + 0.5) * g.width / g.columns);
    const int y = int(g.y + (row + 0.5) * g.height / g.rows);
    return image.at(x, y);
}

bool saturated(const std::array<int, 3>& p) { return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60; }

int count_pixels(const RgbImage& image, int x0, int y0, int x1, int y1, bool (*keep)(const std::array<int, 3>&)) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) n += keep(image.at(x, y)) ? 1 : 0;
    return n;
}

bool light_text(const std::array<int, 3>& p) { return p[0] > 150 && p[1] > 150 && p[2] > 150; }

Texture walk_texture() {
    Result<Motion> motion = load_motion(kWalk, as_the_app_opens());
    REQUIRE(motion.ok());
    return make_texture(*motion);
}

CommandResult run_script(const std::string& dir, const std::string& lines, const std::string& flags) {
    const std::string script = dir + "/plots.script";
    REQUIRE(write_file_atomic(script, lines));
    return run_app("--script " + shell_quote(script) + " " + flags,
                   "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " ");
}

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

struct BeforeAndAfter {
    RgbImage before, after;
};

// Opens the walk, runs the `settings` lines, and screenshots the window (`flags`: panel, size)
// before and after a synthesis.
BeforeAndAfter screenshots_around_synthesis(const std::string& dir, const std::string& settings,
                                            const std::string& flags) {
    const CommandResult r =
        run_script(dir,
                   "open " + quoted(kWalk) + "\n" + settings + "screenshot " + quoted(dir + "/before.png") +
                       "\n"
                       "synthesize\n"
                       "screenshot " +
                       quoted(dir + "/after.png") + "\n",
                   flags);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    return {load_png(dir + "/before.png"), load_png(dir + "/after.png")};
}

}  // namespace

TEST_CASE("the correlation heatmap of CMU 07_05 shows the engine's rho in each cell", "[app][plots]") {
    const std::string dir = scratch_dir("app-plots-correlation");
    const std::string png = dir + "/correlation.png";
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --panel correlation --size 900x700 " + shell_quote(kWalk));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const Texture texture = walk_texture();
    const Eigen::MatrixXd rho = pearson_correlation(texture.values);
    const int n = int(rho.rows());
    const PlotGeometry g = parse_geometry(r.out, "correlation");
    REQUIRE(g.columns == n);
    REQUIRE(g.rows == n);
    CHECK(g.width == Approx(g.height));
    CHECK(g.width > 400.0);  // most of the 700-pixel-high window
    const RgbImage image = load_png(png);
    REQUIRE(image.width == 900);

    // The strongest pair, the most negative pair, one near zero, and the diagonal.
    const CorrelationPair strongest = top_correlations(rho, 1).front();
    CorrelationPair negative{0, 1, 2.0}, positive{0, 1, -2.0}, uncorrelated{0, 1, 2.0};
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
            if (rho(a, b) < negative.rho) negative = {a, b, rho(a, b)};
            if (rho(a, b) > positive.rho) positive = {a, b, rho(a, b)};
            if (std::abs(rho(a, b)) < std::abs(uncorrelated.rho)) uncorrelated = {a, b, rho(a, b)};
        }
    REQUIRE(negative.rho < -0.5);
    REQUIRE(std::abs(uncorrelated.rho) < 0.05);
    REQUIRE(positive.rho > 0.5);
    for (const CorrelationPair& p : {strongest, negative, positive, uncorrelated, CorrelationPair{3, 3, 1.0}}) {
        INFO(texture_column_name(load_motion(kWalk, as_the_app_opens())->skeleton, texture.columns[size_t(p.a)])
             << " / "
             << texture_column_name(load_motion(kWalk, as_the_app_opens())->skeleton, texture.columns[size_t(p.b)])
             << " rho " << p.rho);
        const Rgb8 expected = diverging_color(rho(p.a, p.b));
        const std::array<int, 3> shown = cell_pixel(image, g, p.b, p.a), mirrored = cell_pixel(image, g, p.a, p.b);
        INFO("shown " << shown[0] << "," << shown[1] << "," << shown[2] << " expected " << int(expected[0]) << ","
                      << int(expected[1]) << "," << int(expected[2]));
        CHECK(close_to(shown, expected, 3));
        CHECK(close_to(mirrored, expected, 3));
    }
    // Red and blue really differ: the map is not flat.
    CHECK_FALSE(close_to(cell_pixel(image, g, negative.b, negative.a), diverging_color(positive.rho), 40));
}

TEST_CASE("the frame image panel shows core's frame image, one column per channel, and the cursor", "[app][plots]") {
    const std::string dir = scratch_dir("app-plots-frame-image");
    const std::string png = dir + "/frame-image.png";
    const int cursor = 400;
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --panel frame-image --size 1000x700 --frame " +
                std::to_string(cursor) + " " + shell_quote(kWalk));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    Result<Motion> motion = load_motion(kWalk, as_the_app_opens());
    REQUIRE(motion.ok());
    const PlotGeometry g = parse_geometry(r.out, "frame-image");
    REQUIRE(g.columns == int(motion->frames.cols()));
    REQUIRE(g.rows == motion->frame_count());
    const RgbImage image = load_png(png);
    REQUIRE(image.width == 1000);
    const Picture expected = frame_image_picture(motion->frames);

    // Half-way down: each column centre shows its channel's colour at that frame (nearest
    // sampling picks a frame within a pixel row's span).
    const int y = int(g.y + g.height * 0.5);
    const int frame = int((y + 0.5 - g.y) / g.height * g.rows);
    int matching = 0, changes = 0, expected_changes = 0;
    std::array<int, 3> previous{-1, -1, -1};
    for (int c = 0; c < g.columns; ++c) {
        const std::array<int, 3> shown = image.at(int(g.x + (c + 0.5) * g.width / g.columns), y);
        bool found = false;
        for (int f = std::max(0, frame - 2); f <= std::min(g.rows - 1, frame + 2) && !found; ++f)
            found = close_to(shown, picture_pixel(expected, c, f), 2);
        matching += found ? 1 : 0;
        if (c > 0) {
            changes += shown != previous ? 1 : 0;
            expected_changes += picture_pixel(expected, c, frame) != picture_pixel(expected, c - 1, frame) ? 1 : 0;
        }
        previous = shown;
    }
    CHECK(matching >= g.columns * 95 / 100);
    CHECK(expected_changes > g.columns / 2);
    CHECK(std::abs(changes - expected_changes) <= 3);

    // The cursor line crosses every column at the current frame's row.
    const int cursor_y = int(g.y + (cursor + 0.5) * g.height / g.rows);
    int white = 0;
    for (int c = 0; c < g.columns; ++c) {
        bool found = false;  // the antialiased line covers one or two pixel rows fully
        for (int y_line = cursor_y - 1; y_line <= cursor_y + 2 && !found; ++y_line) {
            const std::array<int, 3> p = image.at(int(g.x + (c + 0.5) * g.width / g.columns), y_line);
            found = p[0] > 220 && p[1] > 220 && p[2] > 220;
        }
        white += found ? 1 : 0;
    }
    // Away from the cursor, the same test finds (almost) no white line: it is the cursor.
    int white_elsewhere = 0;
    for (int c = 0; c < g.columns; ++c) {
        const std::array<int, 3> p = image.at(int(g.x + (c + 0.5) * g.width / g.columns), y);
        white_elsewhere += (p[0] > 220 && p[1] > 220 && p[2] > 220) ? 1 : 0;
    }
    CHECK(white_elsewhere < g.columns / 10);
    CHECK(white >= g.columns * 9 / 10);
}

TEST_CASE("the provenance view colours a patch synthesis by where each sample came from", "[app][plots]") {
    const auto [before, after] = screenshots_around_synthesis(
        scratch_dir("app-plots-provenance"), "set method patch\nset frames 600\n", "--panel provenance --size 800x600");
    REQUIRE(after.width == 800);
    REQUIRE(before.width == 800);
    // Before: a line of grey text. After: colour over most of the window.
    CHECK(count_pixels(before, 0, 0, 800, 600, saturated) < 100);
    CHECK(count_pixels(after, 0, 0, 800, 600, saturated) > 800 * 600 / 3);
    // Down a column in the middle the colour changes at the patches: many distinct colours.
    std::set<std::array<int, 3>> colours;
    for (int y = 60; y < 590; ++y) colours.insert(after.at(400, y));
    CHECK(colours.size() >= 15);
}

TEST_CASE("the metrics panel shows the input's and, after a synthesis, the output's metrics", "[app][plots]") {
    const auto [before, after] = screenshots_around_synthesis(scratch_dir("app-plots-metrics"), "set frames 600\n",
                                                              "--panel metrics --size 900x500");
    REQUIRE(after.width == 900);
    // Three equal table columns: the metric names, the input, the output.
    const int input_before = count_pixels(before, 300, 20, 600, 330, light_text);
    const int output_before = count_pixels(before, 600, 20, 900, 330, light_text);
    const int output_after = count_pixels(after, 600, 20, 900, 330, light_text);
    CHECK(input_before > 400);                // the input's numbers are there from the start
    CHECK(output_after > 3 * output_before);  // the output's arrive with the synthesis
    CHECK(output_after > 400);
}

TEST_CASE("the PCA panel shows the explained variance and one slider per component", "[app][plots]") {
    const std::string dir = scratch_dir("app-plots-pca");
    const CommandResult r = run_script(dir,
                                       "open " + quoted(kWalk) +
                                           "\n"
                                           "set method pca\n"
                                           "screenshot " +
                                           quoted(dir + "/pca.png") + "\n",
                                       "--panel pca --size 800x600");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const RgbImage image = load_png(dir + "/pca.png");
    REQUIRE(image.width == 800);
    // ImGui's histogram yellow-orange (0.90, 0.70, 0.00) for the bars, and the bound marks.
    const int bars = count_pixels(image, 0, 0, 800, 600, [](const std::array<int, 3>& p) {
        return std::abs(p[0] - 230) < 12 && std::abs(p[1] - 179) < 12 && p[2] < 30;
    });
    const int bounds = count_pixels(image, 0, 0, 800, 600, [](const std::array<int, 3>& p) {
        return p[0] > 245 && std::abs(p[1] - 200) < 12 && std::abs(p[2] - 60) < 15;
    });
    CHECK(bars > 200);
    CHECK(bounds > 20);
}

TEST_CASE("Export PNG writes each plot at its stated size", "[app][plots]") {
    const std::string dir = scratch_dir("app-plots-export");
    const Texture texture = walk_texture();
    const int n = texture.column_count();

    SECTION("correlation: 8 pixels per cell, the engine's colours") {
        const std::string plot = dir + "/rho.png";
        const CommandResult r = run_app("--screenshot " + shell_quote(dir + "/s.png") +
                                        " --panel correlation --size 640x480 --export-plot " + shell_quote(plot) + " " +
                                        shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        const std::string size = std::to_string(8 * n) + "x" + std::to_string(8 * n);
        CHECK(r.out.find("exported " + plot + " (" + size + ")") != std::string::npos);
        const RgbImage image = load_png(plot);
        REQUIRE(image.width == 8 * n);
        REQUIRE(image.height == 8 * n);
        const Eigen::MatrixXd rho = pearson_correlation(texture.values);
        for (int a = 0; a < n; a += 7)
            for (int b = 0; b < n; b += 5)
                CHECK(close_to(image.at(8 * b + 4, 8 * a + 4), diverging_color(rho(a, b)), 0));
    }
    SECTION("frame image: 8 x 1 pixels per cell") {
        const std::string plot = dir + "/frames.png";
        const CommandResult r = run_app("--screenshot " + shell_quote(dir + "/s.png") +
                                        " --panel frame-image --size 640x480 --export-plot " + shell_quote(plot) + " " +
                                        shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        Result<Motion> motion = load_motion(kWalk, as_the_app_opens());
        const RgbImage image = load_png(plot);
        CHECK(image.width == 8 * int(motion->frames.cols()));
        CHECK(image.height == motion->frame_count());
    }
    SECTION("curves: 1200 x 400 with the clip's orange curves") {
        const std::string plot = dir + "/curves.png";
        const CommandResult r =
            run_app("--screenshot " + shell_quote(dir + "/s.png") + " --panel curves --size 640x480 --export-plot " +
                    shell_quote(plot) + " " + shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.find("(1200x400)") != std::string::npos);
        const RgbImage image = load_png(plot);
        REQUIRE(image.width == 1200);
        REQUIRE(image.height == 400);
        CHECK(count_pixels(image, 0, 0, 1200, 400,
                           [](const std::array<int, 3>& p) { return p[0] > 150 && p[0] > p[2] + 80; }) > 1000);
    }
    SECTION("bad requests fail with a message and write nothing") {
        const std::string plot = dir + "/none.png";
        CommandResult r = run_app("--screenshot " + shell_quote(dir + "/s.png") + " --panel metrics --export-plot " +
                                  shell_quote(plot) + " " + shell_quote(kWalk));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("expected a panel with a plot") != std::string::npos);
        r = run_app("--screenshot " + shell_quote(dir + "/s.png") + " --panel provenance --export-plot " +
                    shell_quote(plot) + " " + shell_quote(kWalk));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("synthesize first") != std::string::npos);
        r = run_app("--screenshot " + shell_quote(dir + "/s.png") + " --panel correlation --export-plot " +
                    shell_quote(dir + "/missing/folder/x.png") + " " + shell_quote(kWalk));
        CHECK(r.exit_code == 1);
        CHECK(read_file(plot).empty());
        r = run_app("--screenshot " + shell_quote(dir + "/s.png") + " --panel heatmap " + shell_quote(kWalk));
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("expected a panel name (frame-image, provenance") != std::string::npos);
        r = run_app("--screenshot " + shell_quote(dir + "/s.png") + " --export-plot " + shell_quote(plot) + " " +
                    shell_quote(kWalk));
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("expected --export-plot with --screenshot and --panel") != std::string::npos);
    }
}

TEST_CASE("--plots docks the plots window at the right and the 3D view keeps the figure left of it", "[app][plots]") {
    const std::string dir = scratch_dir("app-plots-docked");
    const std::string png = dir + "/docked.png";
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --plots --size 1280x720 --frame 200 " + shell_quote(kWalk));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const RgbImage image = load_png(png);
    REQUIRE(image.width == 1280);
    // The frame image tab (viridis, saturated) fills the right part above the timeline ...
    const int right = count_pixels(image, 800, 150, 1280, 560, saturated);
    CHECK(right > (480 * 410) / 2);
    // ... and the orange figure stands in the narrowed 3D view on the left.
    double sum_x = 0.0;
    int bone = 0;
    for (int y = 0; y < 600; ++y)
        for (int x = 0; x < 1280; ++x) {
            const std::array<int, 3> p = image.at(x, y);
            if (p[0] >= 80 && p[0] - p[2] >= 60 && p[0] >= p[1] + 25 && p[1] >= p[2] + 20) {
                sum_x += x;
                ++bone;
            }
        }
    REQUIRE(bone > 500);
    CHECK(sum_x / bone < 1280 * 0.55);
}
