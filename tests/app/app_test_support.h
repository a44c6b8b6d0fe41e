#pragma once
// Running the app binary in the app tests, under a virtual X server when there is no display,
// and finding the skeleton in its pictures.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

#include "support.h"

namespace motex::test {

// The timeline strip at the bottom of the app's window: timeline_strip_height (app/layout.h)
// for the app's style, DejaVu Sans at 15 px, frame padding 4, item spacing 6, window padding 8.
// The 3D view is everything above it.
constexpr int kTimelineHeight = 125;

// `environment` is prefixed to the command line ("XDG_STATE_HOME=/x ").
// "xvfb-run ... " when there is no display to run the app on, else empty.
inline std::string virtual_display_prefix() {
    const char* display = std::getenv("DISPLAY");
    return (display == nullptr || *display == '\0') ? "xvfb-run -a -s " + shell_quote("-screen 0 1280x800x24") + " "
                                                    : "";
}

// The environment the app runs with in the sanitizer build (empty otherwise).
inline std::string app_sanitizer_environment() {
#ifdef MOTEX_SANITIZED
    // Mesa's llvmpipe leaves 112 bytes from an unloaded module at exit, which LeakSanitizer
    // cannot attribute or suppress by name; address and UB checks stay on for the app.
    return "ASAN_OPTIONS=detect_leaks=0 ";
#else
    return "";
#endif
}

inline CommandResult run_app(const std::string& arguments, const std::string& environment = "") {
    return run_command(app_sanitizer_environment() + environment + virtual_display_prefix() +
                       shell_quote(MOTEX_APP_PATH) + " " + arguments);
}

// The skeleton's bone orange under any of the renderer's lighting: clearly red over green
// over blue. Nothing else on screen (greys, the steel-blue UI, the red/blue axis lines) is.
inline bool is_bone_colour(const std::array<int, 3>& p) {
    const int r = p[0], g = p[1], b = p[2];
    return r >= 80 && r - b >= 60 && r >= g + 25 && g >= b + 20;
}

struct PixelRegion {
    int x0, y0, x1, y1;  // pixels, [x0, x1) x [y0, y1), top row 0
};

struct BonePixels {
    int count = 0;
    double centroid_x = 0.0;  // mean pixel position (0 when there are none)
    double centroid_y = 0.0;
    PixelRegion box{0, 0, 0, 0};  // bounding box
};

// The bone-coloured pixels of `image` inside `region` for which `also(x, y)` holds.
template <class Predicate>
BonePixels count_bone_pixels(const RgbImage& image, const PixelRegion& region, Predicate also) {
    BonePixels c;
    for (int y = region.y0; y < region.y1; ++y)
        for (int x = region.x0; x < region.x1; ++x)
            if (is_bone_colour(image.at(x, y)) && also(x, y)) {
                if (c.count == 0) c.box = {x, y, x + 1, y + 1};
                c.box = {std::min(c.box.x0, x), std::min(c.box.y0, y), std::max(c.box.x1, x + 1),
                         std::max(c.box.y1, y + 1)};
                ++c.count;
                c.centroid_x += x;
                c.centroid_y += y;
            }
    if (c.count > 0) {
        c.centroid_x /= c.count;
        c.centroid_y /= c.count;
    }
    return c;
}

inline BonePixels count_bone_pixels(const RgbImage& image, const PixelRegion& region) {
    return count_bone_pixels(image, region, [](int, int) { return true; });
}

inline BonePixels count_bone_pixels(const RgbImage& image) {
    return count_bone_pixels(image, {0, 0, image.width, image.height});
}

}  // namespace motex::test
