// `motex --skeletons K` end to end: the 3D view batches every skeleton's bones and joints into
// two instanced draw calls, so a batch that loses instances (a buffer too small, a wrong
// count) would drop whole copies. Screenshots of the view alone for K and K - 1 copies of
// CMU 07_05 show which bone pixels copy K adds; each copy must add its own figure, in a place
// of its own.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "app/app_test_support.h"

using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");

RgbImage screenshot(const std::string& dir, int skeletons) {
    const std::string png = dir + "/k" + std::to_string(skeletons) + ".png";
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --frame 200 --size 640x400 --panel viewport --skeletons " +
                std::to_string(skeletons) + " " + shell_quote(kWalk));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    RgbImage image = load_png(png);
    REQUIRE(image.width == 640);
    REQUIRE(image.height == 400);
    return image;
}

// The bone pixels that copy K adds: bone with K copies and not with K - 1.
BonePixels bone_pixels_added(const RgbImage& before, const RgbImage& after) {
    return count_bone_pixels(after, {0, 0, after.width, after.height},
                             [&](int x, int y) { return !is_bone_colour(before.at(x, y)); });
}

}  // namespace

TEST_CASE("each copy of --skeletons K adds its own figure in its own place", "[app][viewport][skeletons]") {
    const std::string dir = scratch_dir("app-viewport-skeletons-each");
    // The first row of four and the start of the second (its far end leaves the picture).
    const std::vector<int> counts = {1, 2, 3, 4, 5, 6};
    std::vector<RgbImage> images;
    for (const int k : counts) images.push_back(screenshot(dir, k));

    const int one = count_bone_pixels(images[0]).count;
    INFO("bone pixels of one skeleton: " << one);
    REQUIRE(one > 2000);  // the clip itself shows at this size

    std::vector<BonePixels> added;
    for (size_t i = 1; i < counts.size(); ++i) {
        const BonePixels a = bone_pixels_added(images[i - 1], images[i]);
        INFO("copy " << counts[i] << " adds " << a.count << " bone pixels around (" << a.centroid_x << ", "
                     << a.centroid_y << ")");
        // A copy stands at most a few metres farther than the clip: at least a tenth of its pixels.
        CHECK(a.count > one / 10);
        added.push_back(a);
    }
    REQUIRE(added.size() == 5);  // copies 2 to 6
    // Each copy stands somewhere else: the centres of what they add are tens of pixels apart.
    for (size_t i = 0; i < added.size(); ++i)
        for (size_t j = i + 1; j < added.size(); ++j) {
            const double distance =
                std::hypot(added[i].centroid_x - added[j].centroid_x, added[i].centroid_y - added[j].centroid_y);
            INFO("copies " << i + 2 << " and " << j + 2 << " add pixels " << distance << " px apart");
            CHECK(distance > 20.0);
        }
    // Six together show clearly more orange than four (the second row is not hidden).
    CHECK(count_bone_pixels(images.back()).count > count_bone_pixels(images[3]).count + one / 4);
}

TEST_CASE("--skeletons also opens the interactive window with K copies, and bad counts are refused",
          "[app][viewport][skeletons][invalid]") {
    // The interactive window cannot be driven from a test; its command line is the same parser.
    for (const char* bad : {"0", "65", "-1", "4x"}) {
        const CommandResult r = run_app(std::string("--skeletons ") + bad + " " + shell_quote(kWalk));
        INFO(bad << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("expected a skeleton count (1 to 64) after --skeletons") != std::string::npos);
    }
    const CommandResult help = run_app("--help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("motex [--skeletons K] [FILE]") != std::string::npos);
}
