#pragma once
// Opening and saving motions by file extension; what the CLI and the app call.
#include <string>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct LoadOptions {
    std::string asf;   // skeleton for an .amc; empty: the single .asf beside it
    double fps = 0.0;  // frame rate for AMC (default 120) and glTF sampling (default 30); 0 = default
    // Drop a first frame that is a synthetic rest pose (has_synthetic_rest_frame) and say so
    // in motion.warnings: velocities, contacts and strides must not see that jump.
    bool drop_synthetic_rest_frame = false;
};

// The 2008 cgspeed BVH conversions of the CMU database (and files made from them) start with
// an added frame: root rotation exactly 0 and every rotation a whole number of degrees, then
// the real capture. True when frame 0 looks like that and frame 1 does not.
bool has_synthetic_rest_frame(const Motion& motion);

Result<Motion> load_motion(const std::string& path, const LoadOptions& options = {});
// .bvh, .gltf or .glb
Status save_motion(const Motion& motion, const std::string& path);

}  // namespace motex
