// core/plot/curves.h and core/plot/provenance.h: the pictures behind the app's Curves export
// and provenance view, checked pixel by pixel.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "core/io/motion_file.h"
#include "core/plot/curves.h"
#include "core/plot/provenance.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;

namespace {

Rgb8 pixel(const Picture& p, int x, int y) {
    const std::uint8_t* q = p.rgba.data() + (std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * 4;
    return {q[0], q[1], q[2]};
}

int count_color(const Picture& p, const Rgb8& c) {
    int n = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) n += pixel(p, x, y) == c;
    return n;
}

}  // namespace

TEST_CASE("curves_picture rejects nothing but clamps sizes and skips bad values", "[plot][curves]") {
    const CurvesStyle style;
    SECTION("no series: the background and the zero line of the default range, at the clamped size") {
        const Picture tiny = curves_picture({}, 0, -5);
        CHECK(tiny.width == 1);
        CHECK(tiny.height == 1);
        const Picture p = curves_picture({}, 5, 3);
        CHECK(pixel(p, 0, 0) == style.background);
        CHECK(pixel(p, 4, 1) == style.axis);
        CHECK(pixel(p, 2, 2) == style.background);
        const Picture big = curves_picture({}, 100000, 3);
        CHECK(big.width == 8192);
        CHECK(big.rgba.size() == std::size_t(8192) * 3 * 4);
    }
    SECTION("non-finite values leave gaps, never lines to nowhere") {
        const Rgb8 red{255, 0, 0};
        const Picture p = curves_picture({{{0.0, NAN, INFINITY, 3.0}, red}}, 4, 4);
        // Only the two finite samples are drawn, as single pixels (no neighbour to join).
        CHECK(count_color(p, red) == 2);
        CHECK(pixel(p, 0, 3) == red);  // 0 is the range's bottom
        CHECK(pixel(p, 3, 0) == red);  // 3 its top
    }
    SECTION("a constant series sits in the middle of a range padded by 1") {
        const ValueRange r = curves_range({{{2.0, 2.0, 2.0}, {1, 2, 3}}});
        CHECK(r.lo == 1.0);
        CHECK(r.hi == 3.0);
        const Picture p = curves_picture({{{2.0, 2.0, 2.0}, {1, 2, 3}}}, 3, 5);
        for (int x = 0; x < 3; ++x) CHECK(pixel(p, x, 2) == Rgb8{1, 2, 3});
    }
}

TEST_CASE("curves_picture maps frames to x and values to y on a shared range", "[plot][curves]") {
    // A ramp 0..9 over 10 frames and its mirror, into 10 x 11 pixels: value v at row 10 - 10v/9.
    std::vector<double> up, down;
    for (int t = 0; t < 10; ++t) {
        up.push_back(t);
        down.push_back(9 - t);
    }
    const Rgb8 orange{232, 140, 52}, green{41, 184, 97};
    const CurvesStyle style;
    const Picture p = curves_picture({{up, orange}, {down, green}}, 10, 11, 4, style);
    REQUIRE(p.width == 10);
    REQUIRE(p.height == 11);
    for (int t = 0; t < 10; ++t) {
        const int y_up = int(std::lround((9.0 - t) / 9.0 * 10.0));
        const int y_down = 10 - y_up;
        INFO("frame " << t);
        // The later series wins where they cross; the cursor column is drawn first, under both.
        CHECK(pixel(p, t, y_down) == green);
        if (y_up != y_down) CHECK(pixel(p, t, y_up) == orange);
    }
    // The cursor at frame 4 fills its column except where the curves pass.
    int cursor = 0;
    for (int y = 0; y < 11; ++y) cursor += pixel(p, 4, y) == style.cursor;
    CHECK(cursor >= 8);
    // Zero is the range's bottom edge, not inside it: no axis line.
    CHECK(count_color(p, style.axis) == 0);
    // A range across zero draws the axis at its row.
    const Picture q = curves_picture({{{-1.0, 1.0}, orange}}, 20, 21, -1, style);
    CHECK(pixel(q, 0, 10) == style.axis);
    CHECK(pixel(q, 19, 10) == style.axis);
}

TEST_CASE("provenance colours: hue by source frame, shade by clip, grey for made samples", "[plot][provenance]") {
    const Rgb8 made = provenance_color(-1, 5, 100);
    CHECK(made == provenance_color(0, -1, 100));
    CHECK(made[0] == made[1]);  // grey
    // Frames a third of the clip apart are on different sides of the wheel.
    const Rgb8 a = provenance_color(0, 0, 300), b = provenance_color(0, 100, 300), c = provenance_color(0, 200, 300);
    CHECK(a != b);
    CHECK(b != c);
    CHECK(a[0] > a[2]);  // hue 0 is red
    // A further clip is a darker shade of the same hue.
    const Rgb8 a1 = provenance_color(1, 0, 300);
    CHECK(int(a1[0]) < int(a[0]));
    // A zero-length input does not divide by zero.
    CHECK(provenance_color(0, 3, 0) == provenance_color(0, 3, 1));
}

TEST_CASE("provenance_picture of a patch synthesis of CMU 07_05 shows its patches", "[plot][provenance][real]") {
    Result<Motion> motion = load_motion(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(motion.ok());
    SynthesisSettings settings;
    settings.method = Method::Patch;
    settings.frames = 600;
    Result<SynthesisResult> result = synthesize({*motion}, settings);
    REQUIRE(result.ok());
    const Provenance& prov = result->output.provenance;
    REQUIRE(prov.clip.rows() == 600);

    const Picture p = provenance_picture(prov, motion->frame_count(), 2, 1);
    REQUIRE(p.width == int(prov.clip.cols()) * 2);
    REQUIRE(p.height == 600);
    // Every pixel is its sample's colour.
    for (int r = 0; r < 600; r += 37)
        for (int col = 0; col < int(prov.clip.cols()); col += 5)
            CHECK(pixel(p, col * 2 + 1, r) ==
                  provenance_color(prov.clip(r, col), prov.frame(r, col), motion->frame_count()));
    // A column of the hip: copied runs change colour at every jump, so there are several
    // distinct colours down it, as many as the patches (jumps of the source frame).
    const int column = int(prov.clip.cols()) / 2;
    std::set<Rgb8> colours;
    // A jump: a copied sample that does not continue the last copied one (blended rows between
    // two patches are made, -1, and skipped).
    int jumps = 0, last_row = -1, last_frame = -1;
    for (int r = 0; r < 600; ++r) {
        colours.insert(pixel(p, column * 2, r));
        const int source = prov.frame(r, column);
        if (source < 0) continue;
        if (last_row >= 0 && source != last_frame + (r - last_row)) ++jumps;
        last_row = r;
        last_frame = source;
    }
    CHECK(jumps >= 2);
    CHECK(colours.size() >= 20);
}

TEST_CASE("provenance_picture of mismatched or empty provenance", "[plot][provenance]") {
    Provenance empty;
    const Picture none = provenance_picture(empty, 10);
    CHECK(none.width == 0);
    CHECK(none.height == 0);
    CHECK(none.rgba.empty());
    Provenance odd;
    odd.clip.setConstant(4, 3, 0);
    odd.frame.setConstant(2, 5, 1);
    const Picture p = provenance_picture(odd, 10, 0, -2);  // cells clamp to 1 pixel
    CHECK(p.width == 3);
    CHECK(p.height == 2);
}
