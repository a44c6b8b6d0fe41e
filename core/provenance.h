#pragma once
// Where each output sample came from (DESIGN.md "Data model"): what synthesis writes and
// analysis (novelty) and the plots (the provenance picture) read.
#include "core/eigen.h"

namespace motex {

// Clip index and frame of the input, per output frame and texture column (-1 where a value
// was made, not copied, e.g. blended or PCA strides).
struct Provenance {
    Eigen::MatrixXi clip;   // frames x columns
    Eigen::MatrixXi frame;  // frames x columns
    void resize(int frames, int columns) {
        clip.setConstant(frames, columns, -1);
        frame.setConstant(frames, columns, -1);
    }
    // Sizes without filling, for a method that writes every sample itself: a long output's
    // pages are then touched only as it grows, so a cancelled run has less to give back.
    void allocate(int frames, int columns) {
        clip.resize(frames, columns);
        frame.resize(frames, columns);
    }
};

}  // namespace motex
