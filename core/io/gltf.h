#pragma once
// glTF 2.0 skin animations, through tinygltf (only gltf_read.cpp and gltf_write.cpp include it).
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct GltfImportOptions {
    double fps = 30.0;  // the animation is sampled at this rate
    int animation = 0;  // which animation
    int skin = 0;       // which skin's joints form the skeleton
};

Result<Motion> load_gltf(const std::string& path, const GltfImportOptions& options = {});
// The same from the file's bytes (glTF JSON text or GLB) already in memory: `path` names the
// input in errors, and its folder is where relative buffer URIs are looked up.
Result<Motion> parse_gltf(std::string_view bytes, const std::string& path, const GltfImportOptions& options = {});

// Writes .gltf (+ a .bin beside it) or .glb, chosen by the extension: one node per joint,
// a skin, a skinned bone mesh, one animation. Converted to metres and Y up. Atomic.
Status save_gltf(const Motion& motion, const std::string& path);

}  // namespace motex
