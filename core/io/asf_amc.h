#pragma once
// Acclaim ASF skeletons and AMC motions as the CMU database uses them.
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

struct AsfSkeleton {
    Skeleton skeleton;  // root plus one joint per bone, end sites at leaf bone tips
    LengthUnit unit;    // from ":units length"
    bool angles_in_degrees = true;
    double mass = 1.0;
    std::vector<std::string> warnings;
};

Result<AsfSkeleton> parse_asf(std::string_view text, const std::string& file);
Result<AsfSkeleton> load_asf(const std::string& path);

// AMC frames for `skeleton`. The frame rate is not in the file; `fps` says it.
Result<Motion> parse_amc(std::string_view text, const std::string& file, const AsfSkeleton& skeleton,
                         double fps = 120.0);
Result<Motion> load_amc(const std::string& amc_path, const std::string& asf_path, double fps = 120.0);

}  // namespace motex
