#pragma once
// Channel curves over time as a picture (RGBA8, top row first): what the app's Curves window
// exports to PNG, drawn by core so a test can check it without a window.
#include <vector>

#include "core/plot/colormap.h"
#include "core/plot/pictures.h"

namespace motex {

struct CurveSeries {
    std::vector<double> values;  // one value per frame (non-finite values leave a gap)
    Rgb8 color{255, 255, 255};
};

struct CurvesStyle {
    Rgb8 background{30, 32, 36};
    Rgb8 axis{90, 94, 100};  // the zero line, when zero is inside the range
    Rgb8 cursor{235, 235, 235};
};

// The series drawn as polylines over a width x height picture (each clamped to 1..8192):
// frame 0 at the left edge, frame `frames - 1` at the right, where frames is the longest
// series; one vertical range shared by every series (their min and max, a constant range
// padded by 1), larger values up. `cursor` >= 0 draws a vertical line at that frame.
Picture curves_picture(const std::vector<CurveSeries>& series, int width, int height, int cursor = -1,
                       const CurvesStyle& style = {});

// The range curves_picture maps to the picture's height: {min, max} over every finite value
// (padded by 1 each way when all are equal, {-1, 1} when there is none).
struct ValueRange {
    double lo = -1.0, hi = 1.0;
};
ValueRange curves_range(const std::vector<CurveSeries>& series);

}  // namespace motex
