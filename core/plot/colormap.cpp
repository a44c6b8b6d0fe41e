#include "core/plot/colormap.h"

#include <algorithm>
#include <cmath>

namespace motex {

namespace {

// Nine evenly spaced anchors of each map.
constexpr std::array<Rgb8, 9> kViridis = {{{68, 1, 84},
                                           {72, 40, 120},
                                           {62, 73, 137},
                                           {49, 104, 142},
                                           {38, 130, 142},
                                           {31, 158, 137},
                                           {53, 183, 121},
                                           {110, 206, 88},
                                           {253, 231, 37}}};
constexpr std::array<Rgb8, 9> kCoolWarm = {{{59, 76, 192},
                                            {98, 130, 234},
                                            {141, 176, 254},
                                            {184, 208, 249},
                                            {221, 221, 221},
                                            {245, 196, 173},
                                            {244, 154, 123},
                                            {222, 96, 77},
                                            {180, 4, 38}}};

Rgb8 interpolate(const std::array<Rgb8, 9>& anchors, double t) {
    if (std::isnan(t)) return {128, 128, 128};
    const double x = std::clamp(t, 0.0, 1.0) * static_cast<double>(anchors.size() - 1);
    const std::size_t i = std::min(anchors.size() - 2, static_cast<std::size_t>(x));
    const double f = x - static_cast<double>(i);
    Rgb8 out{};
    for (std::size_t c = 0; c < 3; ++c)
        out[c] = static_cast<std::uint8_t>(std::lround((1.0 - f) * anchors[i][c] + f * anchors[i + 1][c]));
    return out;
}

}  // namespace

Rgb8 sequential_color(double t) { return interpolate(kViridis, t); }

Rgb8 diverging_color(double v) { return interpolate(kCoolWarm, std::isnan(v) ? v : 0.5 * (v + 1.0)); }

}  // namespace motex
