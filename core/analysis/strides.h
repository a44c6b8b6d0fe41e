#pragma once
// Strides: the lattice of a walk (paper Sec. 3.3, 5). A stride runs from one right-foot
// touchdown to the frame before the next.
#include <vector>

#include "core/analysis/contacts.h"
#include "core/error.h"
#include "core/motion.h"
#include "core/texture.h"

namespace motex {

struct Stride {
    int first = 0;  // first frame (a right touchdown)
    int last = 0;   // last frame, inclusive (the frame before the next right touchdown)
    int length() const { return last - first + 1; }
};

// Strides between consecutive boundaries (frames of right touchdowns, ascending). The part
// before the first and after the last boundary is not a whole stride and is left out.
std::vector<Stride> strides_from_boundaries(const std::vector<int>& boundaries);

// Boundaries from the right foot's contacts (its touchdowns).
std::vector<int> stride_boundaries(const FootContacts& contacts);

struct CyclePeriod {
    double frames = 0.0;  // the stride period, in frames (sub-frame by parabolic peak fit)
    double seconds = 0.0;
    double score = 0.0;  // normalized autocorrelation at that lag, in [-1, 1]
    bool found = false;
};

// The stride period from the frame image alone: the lag (between min_s and max_s seconds)
// maximizing the mean normalized autocorrelation of the (non-constant, root-delta texture)
// channels. Independent of the foot data, so it checks the contact-based strides.
CyclePeriod detect_cycle_period(const Motion& motion, double min_s = 0.6, double max_s = 2.0);

struct StrideStats {
    int count = 0;
    double mean_frames = 0.0, std_frames = 0.0;
    double mean_seconds = 0.0;
    double mean_length_m = 0.0, std_length_m = 0.0;  // root travel over each stride, metres
};
StrideStats stride_statistics(const Motion& motion, const std::vector<Stride>& strides);

// The strides of each clip: from boundaries[k] (right-foot touchdown frames, ascending,
// inside the clip) when `boundaries` is not empty, else detected from the right foot's
// contacts. Fails when boundaries are given for a different number of clips, are out of
// order or out of range, or a clip's feet cannot be found.
Result<std::vector<std::vector<Stride>>> clip_strides(const std::vector<Motion>& clips,
                                                      const std::vector<std::vector<int>>& boundaries);

// A stride with the clip it is in.
struct PlacedStride {
    int clip = 0;
    Stride stride;
};

// The strides of all clips in one list, clip 0's first (what a tile stride order indexes).
// Fails when `strides` is not one list per input, a stride lies outside its clip, or there
// is none at all.
Result<std::vector<PlacedStride>> strides_in_clip_order(const std::vector<Texture>& inputs,
                                                        const std::vector<std::vector<Stride>>& strides);

}  // namespace motex
