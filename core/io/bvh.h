#pragma once
// BVH import and export (DESIGN.md "Formats"). Tolerant of what real files do: any
// rotation order per joint, 3 or 6 channels on any joint, End Site, CR/LF/CRLF/mixed line
// ends, tabs, blank lines, no final newline, names with spaces, '.' or ':', a Frames:
// count that disagrees with the rows (the rows win, with a warning), several ROOTs.
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

// `file` names the input in error messages and warnings.
Result<Motion> parse_bvh(std::string_view text, const std::string& file);
Result<Motion> load_bvh(const std::string& path);

// BVH text of `motion` in its own unit and axes, keeping each joint's channel order.
std::string write_bvh(const Motion& motion);
Status save_bvh(const Motion& motion, const std::string& path);  // atomic

}  // namespace motex
