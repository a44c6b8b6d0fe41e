#pragma once
// Opening and saving motions by file extension; what the CLI and the app call.
#include <string>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct LoadOptions {
    std::string asf;   // skeleton for an .amc; empty: the single .asf beside it
    double fps = 0.0;  // frame rate for AMC (default 120) and glTF sampling (default 30); 0 = default
};

Result<Motion> load_motion(const std::string& path, const LoadOptions& options = {});
// .bvh, .gltf or .glb
Status save_motion(const Motion& motion, const std::string& path);

}  // namespace motex
