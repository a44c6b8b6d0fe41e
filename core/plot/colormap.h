#pragma once
// Perceptual colour maps for plots: the frame image (sequential) and correlation (diverging).
// Both are piecewise-linear through published anchor colours, which keeps lightness
// monotonic (sequential) or symmetric about a light neutral centre (diverging).
#include <array>
#include <cstdint>

namespace motex {

using Rgb8 = std::array<std::uint8_t, 3>;

// Viridis (matplotlib's default): t in [0, 1], clamped; NaN gives mid-grey.
Rgb8 sequential_color(double t);

// Moreland's cool-warm: v in [-1, 1] from blue through light grey (0) to red, clamped.
Rgb8 diverging_color(double v);

}  // namespace motex
