#include "core/plot/provenance.h"

#include <algorithm>
#include <cmath>

namespace motex {

namespace {

constexpr Rgb8 kMadeSample{64, 64, 68};

Rgb8 hsv_color(double hue, double saturation, double value) {
    const double h = (hue - std::floor(hue)) * 6.0;
    const int sector = std::min(5, int(h));
    const double f = h - sector;
    const double p = value * (1.0 - saturation), q = value * (1.0 - saturation * f),
                 t = value * (1.0 - saturation * (1.0 - f));
    double r = value, g = t, b = p;
    switch (sector) {
        case 1:
            r = q, g = value, b = p;
            break;
        case 2:
            r = p, g = value, b = t;
            break;
        case 3:
            r = p, g = q, b = value;
            break;
        case 4:
            r = t, g = p, b = value;
            break;
        case 5:
            r = value, g = p, b = q;
            break;
        default:
            break;
    }
    const auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
    return {byte(r), byte(g), byte(b)};
}

}  // namespace

Rgb8 provenance_color(int clip, int frame, int input_frames) {
    if (clip < 0 || frame < 0) return kMadeSample;
    const double hue = double(frame) / double(std::max(1, input_frames));
    const double value = 0.95 - 0.22 * double(clip % 3);
    return hsv_color(hue, 0.8, value);
}

Picture provenance_picture(const Provenance& provenance, int input_frames, int cell_width, int cell_height) {
    cell_width = std::max(1, cell_width);
    cell_height = std::max(1, cell_height);
    const Eigen::Index rows = std::min(provenance.clip.rows(), provenance.frame.rows());
    const Eigen::Index columns = std::min(provenance.clip.cols(), provenance.frame.cols());
    Picture picture;
    picture.width = int(columns) * cell_width;
    picture.height = int(rows) * cell_height;
    picture.rgba.assign(static_cast<std::size_t>(picture.width) * static_cast<std::size_t>(picture.height) * 4, 255);
    for (int y = 0; y < picture.height; ++y) {
        std::uint8_t* p = picture.rgba.data() + static_cast<std::size_t>(y) * picture.width * 4;
        for (int x = 0; x < picture.width; ++x, p += 4) {
            const Rgb8 c = provenance_color(provenance.clip(y / cell_height, x / cell_width),
                                            provenance.frame(y / cell_height, x / cell_width), input_frames);
            p[0] = c[0];
            p[1] = c[1];
            p[2] = c[2];
        }
    }
    return picture;
}

}  // namespace motex
