#pragma once
// The one percentile of motex (contacts, metrics, the app's frame times): the value at index
// round(p (n - 1)) of the values sorted, so p = 0 is the least, 1 the greatest and 0.5 the
// median of an odd count. A value of the data, never an interpolation between two: a ground
// height or a frame time that was measured.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace motex {

// p in [0, 1] (clamped); 0 for no values. Reorders `values`: a scratch buffer the caller reuses.
inline double percentile_in_place(std::vector<double>& values, double p) {
    if (values.empty()) return 0.0;
    const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
    const auto k = std::min(values.size() - 1, static_cast<std::size_t>(position + 0.5));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

inline double percentile(std::vector<double> values, double p) { return percentile_in_place(values, p); }

}  // namespace motex
