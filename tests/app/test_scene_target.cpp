// The 3D view's own framebuffer (render/scene_target.h): the view renders at a scale of its
// size (--render-scale, or the dynamic scale while it moves) into a multisampled target that is
// resolved and stretched over the view's rectangle of the window. At half scale the figure must
// stand where it stands at full scale, in the window's view rectangle above the timeline.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/app_test_support.h"

using namespace motex::test;

namespace {

const std::string kWalk = mocap("cmu-bvh/motion-viewer/07_05.bvh");
constexpr int kWidth = 960, kHeight = 600;

RgbImage screenshot(const std::string& dir, const std::string& name, const std::string& flags) {
    const std::string png = dir + "/" + name + ".png";
    const CommandResult r =
        run_app("--screenshot " + shell_quote(png) + " --frame 200 --size " + std::to_string(kWidth) + "x" +
                std::to_string(kHeight) + " " + flags + " " + shell_quote(kWalk));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("error") == std::string::npos);
    RgbImage image = load_png(png);
    REQUIRE(image.width == kWidth);
    REQUIRE(image.height == kHeight);
    return image;
}

// Sum of the horizontal steps in red over `region`: a picture stretched from half size is softer.
double horizontal_detail(const RgbImage& image, const PixelRegion& region) {
    double sum = 0.0;
    for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0 + 1; x < region.x1; ++x) sum += std::abs(image.at(x, y)[0] - image.at(x - 1, y)[0]);
    return sum;
}

}  // namespace

TEST_CASE("at --render-scale 0.5 the skeleton stands where it stands at full scale", "[app][scene-target]") {
    const std::string dir = scratch_dir("app-scene-target-scale");
    const RgbImage full = screenshot(dir, "full", "");
    const RgbImage half = screenshot(dir, "half", "--render-scale 0.5");
    const PixelRegion view{0, 0, kWidth, kHeight - kTimelineHeight};

    const BonePixels a = count_bone_pixels(full, view), b = count_bone_pixels(half, view);
    INFO("full: " << a.count << " bone pixels around (" << a.centroid_x << ", " << a.centroid_y
                  << "); half: " << b.count << " around (" << b.centroid_x << ", " << b.centroid_y << ")");
    REQUIRE(a.count > 1500);
    // Not blank, and the same figure: about as many bone pixels, centred within a few pixels.
    CHECK(b.count > a.count * 7 / 10);
    CHECK(b.count < a.count * 13 / 10);
    CHECK(std::hypot(a.centroid_x - b.centroid_x, a.centroid_y - b.centroid_y) < 3.0);
    CHECK(std::abs(a.box.y0 - b.box.y0) <= 3);
    CHECK(std::abs(a.box.y1 - b.box.y1) <= 3);
    // The view is composited into its rectangle only: the timeline strip has no bone colour.
    CHECK(count_bone_pixels(half, {0, kHeight - kTimelineHeight, kWidth, kHeight}).count == 0);
    // It really was drawn at half size: stretched, its edges are softer than at full scale.
    const PixelRegion box{a.box.x0, a.box.y0, a.box.x1, a.box.y1};
    const double full_detail = horizontal_detail(full, box), half_detail = horizontal_detail(half, box);
    INFO("detail in the figure's box: full " << full_detail << ", half " << half_detail);
    CHECK(half_detail < 0.9 * full_detail);
}

TEST_CASE("the default screenshot is full scale, and a full fixed scale draws the same picture",
          "[app][scene-target]") {
    const std::string dir = scratch_dir("app-scene-target-full");
    const RgbImage by_default = screenshot(dir, "default", "");
    const RgbImage fixed = screenshot(dir, "fixed", "--render-scale 1");
    long long differing = 0;
    for (size_t i = 0; i < by_default.rgb.size(); ++i) differing += by_default.rgb[i] != fixed.rgb[i] ? 1 : 0;
    CHECK(differing == 0);
}

TEST_CASE("--msaa sets the 3D view's samples: one sample leaves hard edges", "[app][scene-target]") {
    const std::string dir = scratch_dir("app-scene-target-msaa");
    const RgbImage smooth = screenshot(dir, "msaa4", "--msaa 4");
    const RgbImage hard = screenshot(dir, "msaa1", "--msaa 1");
    const PixelRegion view{0, 0, kWidth, kHeight - kTimelineHeight};
    const BonePixels figure = count_bone_pixels(smooth, view);
    REQUIRE(figure.count > 1500);
    const PixelRegion box{figure.box.x0, figure.box.y0, figure.box.x1, figure.box.y1};
    const double smooth_detail = horizontal_detail(smooth, box), hard_detail = horizontal_detail(hard, box);
    INFO("detail in the figure's box: 4 samples " << smooth_detail << ", 1 sample " << hard_detail);
    CHECK(smooth_detail < hard_detail);
    CHECK(std::abs(count_bone_pixels(hard, view).count - figure.count) < figure.count / 5);
}

TEST_CASE("a benchmark prints the render scales it used", "[app][scene-target][benchmark]") {
    SECTION("a fixed scale") {
        const CommandResult r = run_app("--benchmark 3 --size 320x200 --render-scale 0.5 " + shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.find("render scale 0.5 x 3") != std::string::npos);
    }
    SECTION("the dynamic scale renders every frame (the view moves each frame)") {
        const CommandResult r = run_app("--benchmark 5 --size 320x200 " + shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        const size_t at = r.out.find("render scale ");
        REQUIRE(at != std::string::npos);
        // "render scale 1 x 5" or a split such as "0.875 x 2, 1 x 3": the counts add up to 5.
        int total = 0;
        for (size_t x = r.out.find(" x ", at); x != std::string::npos; x = r.out.find(" x ", x + 3))
            total += std::atoi(r.out.c_str() + x + 3);
        CHECK(total == 5);
    }
}

// "...; 7168 skeleton triangles in the last frame".
long skeleton_triangles(const std::string& benchmark_output) {
    const size_t at = benchmark_output.find(" skeleton triangles");
    if (at == std::string::npos) return -1;
    const size_t start = benchmark_output.rfind(' ', at - 1);
    return std::atol(benchmark_output.c_str() + start + 1);
}

TEST_CASE("a view rendered at a lower scale draws its skeletons with fewer triangles",
          "[app][scene-target][benchmark]") {
    long triangles[2] = {0, 0};
    const char* scales[2] = {"1", "0.25"};
    for (int i = 0; i < 2; ++i) {
        const CommandResult r = run_app(std::string("--benchmark 2 --size 1280x720 --render-scale ") + scales[i] + " " +
                                        shell_quote(kWalk));
        INFO(r.out << r.err);
        REQUIRE(r.exit_code == 0);
        triangles[i] = skeleton_triangles(r.out);
    }
    INFO("full scale " << triangles[0] << ", quarter scale " << triangles[1]);
    // 07_05 has 31 joints and 30 bones that show: even the coarsest level gives each a few
    // dozen triangles, and a quarter of the pixels lets most of them go one level coarser.
    CHECK(triangles[1] > 30 * 30);
    CHECK(triangles[1] < triangles[0] * 2 / 3);
}

TEST_CASE("a bad --render-scale is refused with a clear message", "[app][scene-target][invalid]") {
    for (const char* bad : {"0.2", "1.5", "0", "-1", "half", "0.5x"}) {
        const CommandResult r =
            run_app(std::string("--screenshot never.png --render-scale ") + bad + " " + shell_quote(kWalk));
        INFO(bad << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("expected a render scale (0.25 to 1) after --render-scale") != std::string::npos);
    }
    const CommandResult missing = run_app("--benchmark 3 --render-scale");
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("expected a render scale (0.25 to 1) after --render-scale") != std::string::npos);
}

TEST_CASE("--play-for plays the clip in the window, prints its frame times and saves nothing",
          "[app][scene-target][window]") {
    const std::string dir = scratch_dir("play_for");
    const std::string environment =
        "XDG_STATE_HOME=" + shell_quote(dir + "/state") + " XDG_CONFIG_HOME=" + shell_quote(dir + "/config") + " ";
    const CommandResult r = run_app("--play-for 1.5 --size 640x400 --skeletons 2 " + shell_quote(kWalk), environment);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const size_t at = r.out.find(" frames in the window, 640x400");
    REQUIRE(at != std::string::npos);
    // Playing: the view changes from frame to frame, so most frames rendered it (at whatever
    // scale; a frame that shows the same clip frame as the last reuses its picture).
    const int frames = std::atoi(r.out.c_str());
    CHECK(frames >= 5);
    int rendered = 0;
    for (size_t x = r.out.find(" x ", r.out.find("render scale ")); x != std::string::npos;
         x = r.out.find(" x ", x + 3))
        rendered += std::atoi(r.out.c_str() + x + 3);
    CHECK(rendered > frames / 2);
    CHECK(r.out.find("wall ") != std::string::npos);
    // A measurement is not a session: no settings, window layout or autosave written.
    CHECK_FALSE(std::filesystem::exists(dir + "/config"));
    CHECK_FALSE(std::filesystem::exists(dir + "/state/motex/autosave.motex.json"));

    const CommandResult mixed = run_app("--play-for 1 --benchmark 3 " + shell_quote(kWalk));
    CHECK(mixed.exit_code == 2);
    CHECK(mixed.err.find("expected --play-for without --screenshot, --benchmark and --script") != std::string::npos);
    const CommandResult bad = run_app("--play-for 0 " + shell_quote(kWalk));
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("expected seconds (above 0, up to 3600) after --play-for") != std::string::npos);
}
