#pragma once
// The plots of a motion as pictures (RGBA8, top row first): what `motex-cli image` and
// `correlation --png` write and what the app uploads as textures.
#include <cstdint>
#include <vector>

#include "core/eigen.h"

namespace motex {

struct Picture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width x height x 4
};

// The frame image (paper Fig. 1): one row of cells per frame (frame 0 on top), one column of
// cells per channel, each channel normalized to its own range and coloured sequentially (a
// constant channel sits at the map's middle). Cells are cell_width x cell_height pixels.
Picture frame_image_picture(const Eigen::Ref<const Eigen::MatrixXd>& values, int cell_width = 1, int cell_height = 1);

// A correlation matrix (square, entries in [-1, 1]) as a diverging heatmap, or |rho| on the
// sequential map when `absolute`. Cell (a, b) is row a, column b, `cell` pixels square.
Picture correlation_picture(const Eigen::Ref<const Eigen::MatrixXd>& rho, bool absolute, int cell = 1);

}  // namespace motex
