#pragma once
// What every synthesis method returns before the texture becomes a motion.
#include <string>
#include <vector>

#include "core/texture.h"

namespace motex {

struct MethodOutput {
    TextureMatrix values;            // frames x texture columns
    Provenance provenance;           // where each sample came from
    std::vector<int> seams;          // output frames where a transition lands (for seam metrics)
    std::vector<std::string> notes;  // what the method decided, for the report (e.g. "stride order 2,0,3")
};

}  // namespace motex
