#pragma once
// Frame lists as users type them on the command line: "0,10,20", ranges "100-120",
// stepped ranges "0-500:50", in any mix. Used by `motex-cli fk --frames`.
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace motex {

// Parses `text` into frame indices in the order given (duplicates kept). Every index
// must be in [0, frame_count); an error names the offending item and column.
Result<std::vector<int>> parse_frame_list(std::string_view text, int frame_count);

}  // namespace motex
