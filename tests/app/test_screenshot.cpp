// The app's headless screenshot mode, end to end: motex renders one frame of its whole
// window (3D view + ImGui) into a PNG, and we check what is in the picture.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "app/app_test_support.h"

using namespace motex::test;

namespace {

double mean_luma(const RgbImage& image, const PixelRegion& region) {
    double sum = 0.0;
    for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0; x < region.x1; ++x) {
            const std::array<int, 3> p = image.at(x, y);
            sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        }
    return sum / (double(region.x1 - region.x0) * double(region.y1 - region.y0));
}

}  // namespace

TEST_CASE("a screenshot of CMU 07_05 shows the lit skeleton framed in the view", "[app][screenshot]") {
    const std::string dir = scratch_dir("app-screenshot-07_05");
    const std::string png = dir + "/walk.png";
    const CommandResult r = run_app("--screenshot " + shell_quote(png) + " --frame 200 --size 960x600 " +
                                    shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh")));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("GL error") == std::string::npos);
    CHECK(r.out.find("frame 200") != std::string::npos);

    const RgbImage image = load_png(png);
    REQUIRE_FALSE(image.rgb.empty());
    CHECK(image.width == 960);
    CHECK(image.height == 600);
    // No temporary file left beside it (written atomically).
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
    CHECK(files == 1);

    const int view_bottom = image.height - kTimelineHeight;
    // The figure: a good cluster of bone colour around the middle of the 3D view.
    const PixelRegion middle{image.width * 3 / 10, view_bottom / 8, image.width * 7 / 10, view_bottom * 7 / 8};
    const BonePixels figure = count_bone_pixels(image, middle);
    CHECK(figure.count > 1500);
    CHECK(figure.centroid_x == Approx(image.width / 2.0).margin(image.width * 0.08));
    CHECK(figure.centroid_y == Approx(view_bottom / 2.0).margin(view_bottom * 0.15));
    // Nothing of it in the corners of the view or in the timeline strip.
    CHECK(count_bone_pixels(image, {0, 0, image.width / 5, image.height / 5}).count == 0);
    CHECK(count_bone_pixels(image, {image.width * 4 / 5, view_bottom * 4 / 5, image.width, view_bottom}).count == 0);
    CHECK(count_bone_pixels(image, {0, view_bottom, image.width, image.height}).count == 0);

    // A dark-grey, not black, backdrop at the top left, and not a blank picture: the lit figure is
    // far brighter than the backdrop.
    const double backdrop = mean_luma(image, {0, 0, 60, 60});
    CHECK(backdrop > 25.0);
    CHECK(backdrop < 90.0);
    const std::array<int, 3> corner = image.at(5, 5);
    CHECK(std::abs(int(corner[0]) - int(corner[2])) < 16);  // neutral grey
    double brightest = 0.0;
    for (int y = middle.y0; y < middle.y1; y += 2)
        for (int x = middle.x0; x < middle.x1; x += 2) brightest = std::max(brightest, double(image.at(x, y)[0]));
    CHECK(brightest > backdrop + 120.0);
}

TEST_CASE("the timeline strip shows its status line whole, above the window's bottom padding", "[app][screenshot]") {
    const std::string dir = scratch_dir("app-screenshot-status");
    for (const char* size : {"960x600", "1280x720"}) {
        const std::string png = dir + "/status-" + size + ".png";
        const CommandResult r = run_app("--screenshot " + shell_quote(png) + " --frame 100 --size " + size + " " +
                                        shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh")));
        INFO(size << "\n" << r.out << r.err);
        REQUIRE(r.exit_code == 0);
        const RgbImage image = load_png(png);
        REQUIRE_FALSE(image.rgb.empty());
        // The status line ("07_05.bvh  517 frames ...") is light text on the strip's dark grey:
        // some in the band above the padding, none in the padding itself (a strip too short for
        // its rows cuts the line off at the window's edge).
        const auto light_pixels = [&](int y0, int y1) {
            int count = 0;
            for (int y = y0; y < y1; ++y)
                for (int x = 0; x < image.width / 2; ++x) count += image.at(x, y)[1] > 120 ? 1 : 0;
            return count;
        };
        CHECK(light_pixels(image.height - 26, image.height - 8) > 100);
        CHECK(light_pixels(image.height - 5, image.height) == 0);
    }
}

TEST_CASE("the camera follows the walker from the first frame to the last", "[app][screenshot]") {
    const std::string dir = scratch_dir("app-screenshot-follow");
    for (const char* frame : {"0", "516"}) {  // 517 frames: the app leaves out the T-pose frame
        const std::string png = dir + "/frame" + frame + ".png";
        const CommandResult r = run_app("--screenshot " + shell_quote(png) + " --size 640x480 --frame " + frame + " " +
                                        shell_quote(mocap("cmu-bvh/motion-viewer/07_05.bvh")));
        INFO("frame " << frame << ": " << r.out << r.err);
        REQUIRE(r.exit_code == 0);
        const RgbImage image = load_png(png);
        REQUIRE_FALSE(image.rgb.empty());
        const int view_bottom = image.height - kTimelineHeight;
        const BonePixels figure = count_bone_pixels(image, {0, 0, image.width, view_bottom});
        CHECK(figure.count > 500);
        CHECK(figure.centroid_x == Approx(image.width / 2.0).margin(image.width * 0.1));
    }
}

TEST_CASE("a hand-made figure stands upright at the requested size, Y-up or Z-up", "[app][screenshot]") {
    // The same 1.75 m figure, once Y-up and once with every offset and position turned Z-up.
    const std::string file = GENERATE(as<std::string>{}, "app/tiny_figure.bvh", "app/tiny_figure_zup.bvh");
    const std::string png = scratch_dir("app-screenshot-tiny") + "/tiny.png";
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --size 500x420 --frame 3 " + shell_quote(data(file)));
    INFO(file << ": " << r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const RgbImage image = load_png(png);
    REQUIRE_FALSE(image.rgb.empty());
    CHECK(image.width == 500);
    CHECK(image.height == 420);
    const int view_bottom = image.height - kTimelineHeight;
    const BonePixels figure = count_bone_pixels(image, {0, 0, image.width, view_bottom});
    CHECK(figure.count > 300);
    CHECK(figure.centroid_x == Approx(image.width / 2.0).margin(image.width * 0.1));
    // Standing, seen from the side, it is much taller than wide (lying on the ground it would not be),
    // and framed to fill a good part of the view's height.
    const int box_width = figure.box.x1 - figure.box.x0, box_height = figure.box.y1 - figure.box.y0;
    CHECK(box_height > 1.5 * box_width);
    CHECK(box_height > view_bottom / 3);
    CHECK(count_bone_pixels(image, {0, 0, image.width / 5, image.height / 5}).count == 0);
}

TEST_CASE("bad input exits with a message and writes no picture", "[app][screenshot][invalid]") {
    const std::string dir = scratch_dir("app-screenshot-invalid");
    const std::string png = dir + "/never.png";

    SECTION("a file that does not exist") {
        const std::string missing = dir + "/no-such-walk.bvh";
        const CommandResult r = run_app("--screenshot " + shell_quote(png) + " " + shell_quote(missing));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("no-such-walk.bvh") != std::string::npos);
        CHECK(r.err.find("error") != std::string::npos);
    }
    SECTION("a BVH with a word where a number belongs names the line and column") {
        const CommandResult r = run_app("--screenshot " + shell_quote(png) + " " + shell_quote(data("app/broken.bvh")));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("broken.bvh:14:") != std::string::npos);
        CHECK(r.err.find("expected") != std::string::npos);
    }
    SECTION("a frame past the end of the clip") {
        const CommandResult r =
            run_app("--screenshot " + shell_quote(png) + " --frame 4 " + shell_quote(data("app/tiny_figure.bvh")));
        CHECK(r.exit_code == 1);
        CHECK(r.err.find("expected --frame between 0 and 3") != std::string::npos);
    }
    SECTION("a malformed --size is a usage error") {
        const CommandResult r = run_app("--screenshot " + shell_quote(png) + " --size 640by480 " +
                                        shell_quote(data("app/tiny_figure.bvh")));
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("expected WxH") != std::string::npos);
        CHECK(r.err.find("usage: motex") != std::string::npos);
    }
    SECTION("an unknown flag is a usage error") {
        const CommandResult r = run_app("--screenshoot " + shell_quote(png));
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--screenshoot") != std::string::npos);
    }
    CHECK_FALSE(std::filesystem::exists(png));
}
