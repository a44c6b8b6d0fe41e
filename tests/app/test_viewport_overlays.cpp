// The viewport's overlays end to end: a script opens CMU 07_05, turns the bone trails,
// foot-contact markers and stride marks on and off (set-view) and takes screenshots of the
// 3D view alone (--panel viewport), and we look for each overlay's colour in the picture
// (app/viewport_overlays.h overlay_colors) where it belongs, and for its absence when off.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "app/app_test_support.h"
#include "core/io/atomic_file.h"

using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

using Pixel = std::array<int, 3>;
using Classifier = std::function<bool(const Pixel&)>;

// The colours below are the overlays' sRGB colours blended over the dark ground or backdrop,
// from the faintest that shows to full strength. None of them accepts the bones' orange, the
// joints' cream, the preview's green, the grey grid or the muted red and blue axis lines.
bool is_bone(const Pixel& p) { return is_bone_colour(p); }  // app/app_test_support.h
bool is_trail(const Pixel& p) { return p[0] >= 90 && p[2] >= 80 && p[0] - p[1] >= 45 && p[2] - p[1] >= 40; }
bool is_left_foot(const Pixel& p) { return p[2] >= 100 && p[2] - p[0] >= 35 && p[2] - p[1] >= 50; }
bool is_right_foot(const Pixel& p) {
    return p[0] >= 120 && p[0] - p[1] >= 60 && p[0] - p[2] >= 45 && std::abs(p[1] - p[2]) <= 25;
}
bool is_stride_mark(const Pixel& p) { return p[1] >= 120 && p[1] - p[0] >= 40 && p[2] - p[0] >= 60; }

struct Found {
    int count = 0;
    double mean_x = 0.0, mean_y = 0.0;
    int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

Found find(const RgbImage& image, const Classifier& is) {
    Found f;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (is(image.at(x, y))) {
                ++f.count;
                f.mean_x += x;
                f.mean_y += y;
                f.min_x = std::min(f.min_x, x);
                f.max_x = std::max(f.max_x, x);
                f.min_y = std::min(f.min_y, y);
                f.max_y = std::max(f.max_y, y);
            }
    if (f.count > 0) {
        f.mean_x /= f.count;
        f.mean_y /= f.count;
    }
    return f;
}

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

CommandResult run_script(const std::string& dir, const std::string& lines) {
    const std::string script = dir + "/overlays.script";
    REQUIRE(motex::write_file_atomic(script, lines));
    return run_app(
        "--script " + shell_quote(script) + " --size 960x600 --panel viewport",
        "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " XDG_CONFIG_HOME=" + shell_quote(dir + "/config") + " ");
}

}  // namespace

// One script, one set of pictures, checked in turn (no SECTIONs: each would run the app again).
TEST_CASE("bone trails, foot contacts and stride marks show in the 3D view, each only when on", "[app][overlays]") {
    const std::string dir = scratch_dir("app-viewport-overlays");
    const auto shot = [&](const std::string& name) {
        return "screenshot " + quoted(dir + "/" + name + ".png") + " --frame 200\n";
    };
    const CommandResult r =
        run_script(dir, "open " + quoted(kWalk) +
                            "\n"
                            "set-view trails off\nset-view contacts off\nset-view stride-marks off\n" +
                            shot("none") + "set-view trails on\n" + shot("trails") +
                            "set-view trails off\nset-view contacts on\n" + shot("contacts") +
                            "set-view contacts off\nset-view stride-marks on\n" + shot("marks-before") +
                            "detect-marks\n" + shot("marks-after") + "set-view stride-marks off\n" + shot("marks-off"));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("GL error") == std::string::npos);

    const RgbImage none = load_png(dir + "/none.png");
    REQUIRE(none.width == 960);
    REQUIRE(none.height == 600);
    const Found figure = find(none, is_bone);
    REQUIRE(figure.count > 1500);
    // With every overlay off, none of their colours is anywhere.
    CHECK(find(none, is_trail).count == 0);
    CHECK(find(none, is_left_foot).count == 0);
    CHECK(find(none, is_right_foot).count == 0);
    CHECK(find(none, is_stride_mark).count == 0);

    {  // trails follow the feet and the hips, back and ahead of the walker
        const RgbImage image = load_png(dir + "/trails.png");
        const Found trail = find(image, is_trail);
        INFO("trail pixels " << trail.count << " x " << trail.min_x << ".." << trail.max_x << " y " << trail.min_y
                             << ".." << trail.max_y << "; figure x " << figure.min_x << ".." << figure.max_x << " y "
                             << figure.min_y << ".." << figure.max_y);
        CHECK(trail.count > 700);
        // Where the walker was a second ago and will be in half a second: well beyond the figure
        // on both sides along the walk.
        CHECK(trail.min_x < figure.min_x - 40);
        CHECK(trail.max_x > figure.max_x + 20);
        // The toe trails run along the ground, down at the feet, the hip trail at mid-height.
        CHECK(trail.max_y > figure.max_y - 25);
        CHECK(trail.min_y < figure.min_y + (figure.max_y - figure.min_y) * 0.6);
        CHECK(trail.min_y > figure.min_y);  // none above the figure: no trail on the head
        CHECK(find(image, is_left_foot).count == 0);
        CHECK(find(image, is_stride_mark).count == 0);
    }
    {  // footprints of both feet lie on the ground under and around the walker
        const RgbImage image = load_png(dir + "/contacts.png");
        const Found left = find(image, is_left_foot), right = find(image, is_right_foot);
        INFO("left " << left.count << " at y " << left.mean_y << ", right " << right.count << " at y " << right.mean_y
                     << ", figure y " << figure.min_y << ".." << figure.max_y);
        CHECK(left.count > 250);
        CHECK(right.count > 300);
        // On the ground: below the figure's middle, down where its feet are.
        for (const Found* f : {&left, &right}) {
            CHECK(f->mean_y > figure.min_y + 0.8 * (figure.max_y - figure.min_y));
            CHECK(f->min_y > figure.mean_y);
            // Prints of the whole walk, spread along it well past the figure.
            CHECK(f->max_x - f->min_x > 2 * (figure.max_x - figure.min_x));
        }
        CHECK(find(image, is_trail).count == 0);
    }
    {  // stride marks appear once there are marks, and go when turned off
        const RgbImage before = load_png(dir + "/marks-before.png"), after = load_png(dir + "/marks-after.png"),
                       off = load_png(dir + "/marks-off.png");
        CHECK(find(before, is_stride_mark).count == 0);
        const Found marks = find(after, is_stride_mark);
        INFO("stride mark pixels " << marks.count << " x " << marks.min_x << ".." << marks.max_x);
        // Three marks (frames 135, 322, 507), each a line across the path and a flag pole.
        CHECK(marks.count > 400);
        CHECK(marks.max_x - marks.min_x > figure.max_x - figure.min_x);
        CHECK(marks.mean_y > figure.mean_y);
        CHECK(find(off, is_stride_mark).count == 0);
    }
}

TEST_CASE("set-view names an overlay and on or off, else the script stops at that line", "[app][overlays][invalid]") {
    const std::string dir = scratch_dir("app-viewport-overlays-invalid");
    SECTION("an unknown overlay") {
        const CommandResult r = run_script(dir, "open " + quoted(kWalk) + "\nset-view shadows off\n");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("overlays.script:2:") != std::string::npos);
        CHECK(r.err.find("expected trails, contacts or stride-marks") != std::string::npos);
    }
    SECTION("neither on nor off") {
        const CommandResult r = run_script(dir, "set-view trails maybe\n");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("overlays.script:1:") != std::string::npos);
        CHECK(r.err.find("expected on or off") != std::string::npos);
    }
    SECTION("a missing argument") {
        const CommandResult r = run_script(dir, "set-view trails\n");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("set-view trails|contacts|stride-marks on|off") != std::string::npos);
    }
}

TEST_CASE("--skeletons draws the clip several times and is checked", "[app][overlays][benchmark]") {
    const std::string dir = scratch_dir("app-viewport-skeletons");
    SECTION("four copies show about four times the bone pixels of one") {
        int bone[2] = {0, 0};
        for (int i = 0; i < 2; ++i) {
            const std::string png = dir + "/k" + std::to_string(i) + ".png";
            const CommandResult r =
                run_app("--screenshot " + shell_quote(png) + " --frame 200 --size 960x600 --panel viewport " +
                        std::string(i == 0 ? "" : "--skeletons 4 ") + shell_quote(kWalk));
            INFO(r.out << r.err);
            REQUIRE(r.exit_code == 0);
            bone[i] = find(load_png(png), is_bone).count;
        }
        INFO("bone pixels: 1 skeleton " << bone[0] << ", 4 skeletons " << bone[1]);
        // The copies stand farther from the camera (smaller) and may overlap: well over twice.
        CHECK(bone[1] > 2 * bone[0]);
    }
    SECTION("a benchmark names the skeleton count") {
        const CommandResult r = run_app("--benchmark 3 --size 320x200 --skeletons 8 " + shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.find("8 skeletons") != std::string::npos);
    }
    SECTION("a bad count is a usage error") {
        for (const char* bad : {"0", "65", "many"}) {
            const CommandResult r = run_app(std::string("--benchmark 3 --skeletons ") + bad + " " + shell_quote(kWalk));
            INFO(bad << ": " << r.err);
            CHECK(r.exit_code == 2);
            CHECK(r.err.find("expected a skeleton count (1 to 64) after --skeletons") != std::string::npos);
        }
    }
}
