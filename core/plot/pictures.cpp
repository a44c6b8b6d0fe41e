#include "core/plot/pictures.h"

#include <algorithm>
#include <cmath>

#include "core/plot/colormap.h"

namespace motex {

namespace {

void fill_cell(Picture& picture, int row, int column, int cell_width, int cell_height, const Rgb8& color) {
    for (int y = row * cell_height; y < (row + 1) * cell_height; ++y) {
        std::uint8_t* p = picture.rgba.data() + (static_cast<std::size_t>(y) * picture.width + column * cell_width) * 4;
        for (int x = 0; x < cell_width; ++x, p += 4) {
            p[0] = color[0];
            p[1] = color[1];
            p[2] = color[2];
            p[3] = 255;
        }
    }
}

Picture blank_picture(Eigen::Index rows, Eigen::Index columns, int cell_width, int cell_height) {
    Picture picture;
    picture.width = static_cast<int>(columns) * std::max(1, cell_width);
    picture.height = static_cast<int>(rows) * std::max(1, cell_height);
    picture.rgba.assign(static_cast<std::size_t>(picture.width) * static_cast<std::size_t>(picture.height) * 4, 0);
    return picture;
}

}  // namespace

Picture frame_image_picture(const Eigen::Ref<const Eigen::MatrixXd>& values, int cell_width, int cell_height) {
    cell_width = std::max(1, cell_width);
    cell_height = std::max(1, cell_height);
    Picture picture = blank_picture(values.rows(), values.cols(), cell_width, cell_height);
    if (values.rows() == 0) return picture;
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
        const double lo = values.col(c).minCoeff(), hi = values.col(c).maxCoeff();
        const double range = hi - lo;
        for (Eigen::Index r = 0; r < values.rows(); ++r) {
            const double t = range > 0.0 && std::isfinite(range) ? (values(r, c) - lo) / range : 0.5;
            fill_cell(picture, static_cast<int>(r), static_cast<int>(c), cell_width, cell_height, sequential_color(t));
        }
    }
    return picture;
}

Picture correlation_picture(const Eigen::Ref<const Eigen::MatrixXd>& rho, bool absolute, int cell) {
    cell = std::max(1, cell);
    Picture picture = blank_picture(rho.rows(), rho.cols(), cell, cell);
    for (Eigen::Index r = 0; r < rho.rows(); ++r)
        for (Eigen::Index c = 0; c < rho.cols(); ++c) {
            const double v = rho(r, c);
            const Rgb8 color = absolute ? sequential_color(std::abs(v)) : diverging_color(v);
            fill_cell(picture, static_cast<int>(r), static_cast<int>(c), cell, cell, color);
        }
    return picture;
}

}  // namespace motex
