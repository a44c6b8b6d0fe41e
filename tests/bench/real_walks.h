#pragma once
// The real walks the figure programs measure on, and how they load them (from ../shared/mocap:
// MOTEX_MOCAP_DIR), the cgspeed conversions' synthetic rest frame left out as the engine
// commands do. A clip that does not load ends the program with its error.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "core/io/motion_file.h"

namespace motex::bench {

struct Clip {
    const char* name;  // as the tables print it
    const char* path;  // under MOTEX_MOCAP_DIR
    const char* asf;   // the skeleton of an .amc, or ""
};

inline std::string mocap(const std::string& relative) { return std::string(MOTEX_MOCAP_DIR) + "/" + relative; }

inline Motion load_walk(const Clip& clip) {
    LoadOptions load;
    load.drop_synthetic_rest_frame = true;
    if (*clip.asf) load.asf = mocap(clip.asf);
    Result<Motion> input = load_motion(mocap(clip.path), load);
    if (!input) {
        std::fprintf(stderr, "%s\n", input.error().to_string().c_str());
        std::exit(1);
    }
    return std::move(input).value();
}

}  // namespace motex::bench
