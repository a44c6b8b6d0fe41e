// The offset decay of transitions (core/synth/inertialize.h): continuous where it starts,
// zero where it ends, never beyond its start, and a decay interrupted by a new switch stays
// continuous.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/synth/inertialize.h"

using namespace motex;

TEST_CASE("an offset decay starts from its state and is zero from the end of its window on", "[synth][inertialize]") {
    const OffsetDecay decay(OffsetStart{2.5, -0.05}, 30);
    CHECK(decay.end() == 30.0);
    CHECK(decay.value(0) == Approx(2.5));
    CHECK(decay.velocity(0) == Approx(-0.05));
    // Value, velocity and acceleration reach zero at the end, so nothing jumps there either.
    CHECK(decay.value(30.0 - 1e-7) == Approx(0.0).margin(1e-9));
    CHECK(decay.velocity(30.0 - 1e-7) == Approx(0.0).margin(1e-7));
    CHECK(decay.acceleration(30.0 - 1e-7) == Approx(0.0).margin(1e-6));
    for (double k : {30.0, 31.0, 1000.0}) CHECK(decay.value(k) == 0.0);
    // In between it falls from the start to zero without overshooting: a quarter of the way
    // in it holds most of the gap, three quarters in little of it.
    double lowest = 2.5;
    for (double k = 0; k < 30; k += 0.5) lowest = std::min(lowest, decay.value(k));
    CHECK(lowest >= 0.0);
    CHECK(decay.value(7.5) > 1.25);
    CHECK(decay.value(22.5) < 0.5);
}

TEST_CASE("an offset decay never grows beyond its start", "[synth][inertialize]") {
    // Heading away from zero: the velocity is dropped (Bollo), the offset only falls.
    const OffsetDecay away(OffsetStart{1.0, 0.5}, 30);
    CHECK(away.velocity(0) == 0.0);
    // Heading to zero fast: the window shortens to 5 x0 / |v0| frames, no overshoot.
    const OffsetDecay fast(OffsetStart{1.0, -1.0}, 30);
    CHECK(fast.velocity(0) == Approx(-1.0));
    CHECK(fast.end() == Approx(5.0));
    for (double k = 0; k < 40; k += 0.25) {
        INFO("frame " << k);
        CHECK(std::abs(away.value(k)) <= 1.0 + 1e-12);
        CHECK(fast.value(k) >= -1e-12);
        CHECK(fast.value(k) <= 1.0 + 1e-12);
    }
}

TEST_CASE("an offset decay of no frames or no gap is zero", "[synth][inertialize]") {
    CHECK(OffsetDecay(OffsetStart{1.0, -1.0}, 0).value(0) == 0.0);
    CHECK(OffsetDecay(OffsetStart{0.0, 0.0}, 30).value(0) == 0.0);
    CHECK(OffsetDecay().value(0) == 0.0);
}

TEST_CASE("continue_gap extrapolates the gap's past to the switch frame", "[synth][inertialize]") {
    // A gap along a parabola g(k) = 1 + 0.5 k + 0.25 k^2, known at k = -1, -2, -3.
    const auto g = [](double k) { return 1.0 + 0.5 * k + 0.25 * k * k; };
    const OffsetStart three = continue_gap({g(-1), g(-2), g(-3)}, 3);
    CHECK(three.value == Approx(1.0));
    CHECK(three.velocity == Approx(0.5));
    const OffsetStart two = continue_gap({3.0, 2.0, 99.0}, 2);  // a line: 4 next, slope 1
    CHECK(two.value == Approx(4.0));
    CHECK(two.velocity == Approx(1.0));
    const OffsetStart one = continue_gap({3.0, 99.0, 99.0}, 1);
    CHECK(one.value == 3.0);
    CHECK(one.velocity == 0.0);
    CHECK(continue_gap({3.0, 2.0, 1.0}, 0).value == 0.0);
}

TEST_CASE("a signal switching sources twice during a decay stays continuous", "[synth][inertialize]") {
    // Three sources of one channel, each a smooth curve with its own level and slope; the
    // written signal switches from a to b at frame 40 and to c at frame 50, while b's offset
    // still decays (window 30 frames). Written = source + offset, each switch's offset
    // continuing the written past, as the per-sample search does.
    const auto a = [](double t) { return 10.0 + 0.2 * t; };
    const auto b = [](double t) { return -5.0 + 0.3 * t + 3.0 * std::sin(0.05 * t); };
    const auto c = [](double t) { return 30.0 - 0.1 * t; };
    const int window = 30;
    std::vector<double> written;
    OffsetDecay offset;
    int start = 0;
    for (int t = 0; t < 120; ++t) {
        const auto source = [&](double s) { return t < 40 ? a(s) : t < 50 ? b(s) : c(s); };
        if (t == 40 || t == 50) {
            std::array<double, 3> gap{};
            for (int i = 0; i < 3; ++i) gap[i] = written[t - 1 - i] - source(t - 1 - i);
            offset = OffsetDecay(continue_gap(gap, 3), window);
            start = t;
        }
        written.push_back(source(t) + offset.value(t - start));
    }
    // Without the offsets the signal jumps by 10 to 20 at the switches; with them every step
    // stays within the sources' slopes and the decay's (about 1 per frame). The step changes
    // by at most 0.4 (at frame 51, where the second switch's velocity heads away from zero
    // and is dropped), elsewhere by less than 0.2.
    const auto d1 = [&](int t) { return written[t] - written[t - 1]; };
    const auto d2 = [&](int t) { return d1(t) - d1(t - 1); };
    for (int t = 38; t < 85; ++t) {
        INFO("frame " << t << ": step " << d1(t) << ", change of step " << d2(t));
        CHECK(std::abs(d1(t)) < 1.0);
        CHECK(std::abs(d2(t)) < (t == 51 ? 0.4 : 0.2));
    }
    // After the last window the signal is c exactly.
    for (int t = 50 + window; t < 120; ++t) CHECK(written[t] == c(t));
}
