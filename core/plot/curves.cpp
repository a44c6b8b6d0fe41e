#include "core/plot/curves.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace motex {

namespace {

constexpr int kMaxSide = 8192;

void put_pixel(Picture& picture, int x, int y, const Rgb8& color) {
    if (x < 0 || y < 0 || x >= picture.width || y >= picture.height) return;
    std::uint8_t* p = picture.rgba.data() + (static_cast<std::size_t>(y) * picture.width + x) * 4;
    p[0] = color[0];
    p[1] = color[1];
    p[2] = color[2];
    p[3] = 255;
}

// Bresenham: every step touches one pixel, so a steep segment stays connected.
void draw_line(Picture& picture, int x0, int y0, int x1, int y1, const Rgb8& color) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
        put_pixel(picture, x0, y0, color);
        if (x0 == x1 && y0 == y1) return;
        const int twice = 2 * error;
        if (twice >= dy) {
            error += dy;
            x0 += sx;
        }
        if (twice <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

}  // namespace

ValueRange curves_range(const std::vector<CurveSeries>& series) {
    double lo = INFINITY, hi = -INFINITY;
    for (const CurveSeries& s : series)
        for (const double v : s.values)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!(lo <= hi)) return {};
    if (lo == hi) return {lo - 1.0, hi + 1.0};
    return {lo, hi};
}

Picture curves_picture(const std::vector<CurveSeries>& series, int width, int height, int cursor,
                       const CurvesStyle& style) {
    Picture picture;
    picture.width = std::clamp(width, 1, kMaxSide);
    picture.height = std::clamp(height, 1, kMaxSide);
    picture.rgba.resize(static_cast<std::size_t>(picture.width) * static_cast<std::size_t>(picture.height) * 4);
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x) put_pixel(picture, x, y, style.background);

    std::size_t frames = 0;
    for (const CurveSeries& s : series) frames = std::max(frames, s.values.size());
    const ValueRange range = curves_range(series);
    const double x_scale = frames > 1 ? double(picture.width - 1) / double(frames - 1) : 0.0;
    const auto to_y = [&](double v) {
        return int(std::lround((range.hi - v) / (range.hi - range.lo) * double(picture.height - 1)));
    };
    if (range.lo < 0.0 && range.hi > 0.0) draw_line(picture, 0, to_y(0.0), picture.width - 1, to_y(0.0), style.axis);
    if (cursor >= 0 && frames > 0) {
        const int x = int(std::lround(double(std::min<std::size_t>(std::size_t(cursor), frames - 1)) * x_scale));
        draw_line(picture, x, 0, x, picture.height - 1, style.cursor);
    }
    for (const CurveSeries& s : series) {
        bool has_last = false;
        int last_x = 0, last_y = 0;
        for (std::size_t t = 0; t < s.values.size(); ++t) {
            if (!std::isfinite(s.values[t])) {
                has_last = false;
                continue;
            }
            const int x = int(std::lround(double(t) * x_scale)), y = to_y(s.values[t]);
            if (has_last)
                draw_line(picture, last_x, last_y, x, y, s.color);
            else
                put_pixel(picture, x, y, s.color);
            last_x = x;
            last_y = y;
            has_last = true;
        }
    }
    return picture;
}

}  // namespace motex
