// The dynamic-resolution controller of the moving 3D view (render/resolution_controller.h),
// driven with made-up frame times: it must go down while frames run over budget (the scale,
// then the samples), come back up when the finer level fits, and not flicker between two.
#include <catch2/catch.hpp>
#include <limits>
#include <set>

#include "render/resolution_controller.h"

using motex::render::RenderQuality;
using motex::render::ResolutionController;

namespace {

// A frame whose time is `fixed_ms` plus `pixel_ms` at full quality, scaled with the pixel cost.
double frame_ms(const ResolutionController& c, double fixed_ms, double pixel_ms) {
    return fixed_ms +
           pixel_ms * ResolutionController::relative_cost(c.quality()) / ResolutionController::relative_cost({});
}

}  // namespace

TEST_CASE("the render scale starts at full, falls while frames are slow and stops at its floor",
          "[scene-target][resolution]") {
    ResolutionController c(16.7);
    CHECK(c.scale() == 1.0f);
    for (int i = 0; i < 3; ++i) c.add_frame(40.0);
    CHECK(c.scale() == 1.0f);  // a few frames at a scale before it is judged
    for (int i = 0; i < 200; ++i) c.add_frame(40.0);
    CHECK(c.quality() == ResolutionController::kLevels.front());
    CHECK(c.scale() == 0.5f);
    CHECK_FALSE(c.quality().multisampled);  // the samples go last
}

TEST_CASE("the levels get finer and costlier, and full quality is the last", "[scene-target][resolution]") {
    const auto& levels = ResolutionController::kLevels;
    for (size_t i = 1; i < levels.size(); ++i) {
        CHECK(ResolutionController::relative_cost(levels[i]) > ResolutionController::relative_cost(levels[i - 1]));
        CHECK(levels[i].scale >= levels[i - 1].scale);
    }
    CHECK(levels.back().full());
    CHECK(ResolutionController(16.7).quality().full());
}

TEST_CASE("a slow view jumps to the level that fits instead of stepping through each", "[scene-target][resolution]") {
    ResolutionController c(16.7);
    // 4 ms that do not shrink + 40 ms of pixels at full quality: 44 ms. Half scale with its
    // samples costs 14 ms and fits; 0.625 would cost 19.6 and does not.
    int frames = 0;
    while (c.quality().full() && frames < 100) {
        c.add_frame(frame_ms(c, 4.0, 40.0));
        ++frames;
    }
    CHECK(frames == 4);  // judged once, after its settle frames
    CHECK(c.quality() == RenderQuality{0.5f, true});
    for (int i = 0; i < 200; ++i) c.add_frame(frame_ms(c, 4.0, 40.0));
    CHECK(c.quality() == RenderQuality{0.5f, true});  // neither coarser than needed nor flickering up
}

TEST_CASE("fast frames keep full scale; one slow frame does not step", "[scene-target][resolution]") {
    ResolutionController c(16.7);
    for (int i = 0; i < 100; ++i) c.add_frame(8.0);
    CHECK(c.scale() == 1.0f);
    c.add_frame(60.0);  // a hiccup: the average rises to about 23.6 ms, but only after the settle frames
    for (int i = 0; i < 100; ++i) c.add_frame(8.0);
    CHECK(c.scale() == 1.0f);
}

TEST_CASE("the scale settles where the frame fits and stays there", "[scene-target][resolution]") {
    ResolutionController c(16.7);
    // 6 ms that do not scale (ImGui, the composite) + 20 ms of pixels at full scale: 1.0 gives 26 ms,
    // 0.75 gives 17.25 (over by less than 10%), 0.625 gives 13.8.
    std::set<float> late;
    for (int i = 0; i < 400; ++i) {
        c.add_frame(frame_ms(c, 6.0, 20.0));
        if (i >= 200) late.insert(c.scale());
    }
    REQUIRE(late.size() == 1);  // no flicker once settled
    const float settled = *late.begin();
    CHECK(settled < 1.0f);
    CHECK(frame_ms(c, 6.0, 20.0) <= 1.1 * 16.7);
    // The next scale up would not fit with its margin.
    CHECK(settled >= 0.625f);
}

TEST_CASE("the scale comes back up when the load goes away", "[scene-target][resolution]") {
    ResolutionController c(16.7);
    for (int i = 0; i < 100; ++i) c.add_frame(50.0);
    REQUIRE(c.quality() == ResolutionController::kLevels.front());
    for (int i = 0; i < 100; ++i) c.add_frame(frame_ms(c, 2.0, 8.0));
    CHECK(c.quality().full());
}

TEST_CASE("nonsense frame times are ignored", "[scene-target][resolution][invalid]") {
    ResolutionController c(16.7);
    for (int i = 0; i < 50; ++i) {
        c.add_frame(-5.0);
        c.add_frame(std::numeric_limits<double>::quiet_NaN());
        c.add_frame(std::numeric_limits<double>::infinity());
    }
    CHECK(c.scale() == 1.0f);
    CHECK(c.average_ms() == 0.0);
}
