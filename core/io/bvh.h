#pragma once
// BVH import and export (DESIGN.md "Formats"). Tolerant of what real files do: any
// rotation order per joint, 3 or 6 channels on any joint, End Site, CR/LF/CRLF/mixed line
// ends, tabs, blank lines, no final newline, names with spaces, '.' or ':', a Frames:
// count that disagrees with the rows (the rows win, with a warning), several ROOTs.
//
// Import mapping: Joint.channels is the CHANNELS list in file order; rotation_order is the
// rotation channels in file order ("Zrotation Xrotation Yrotation" = Rz*Rx*Ry), completed
// with the missing axes appended; position channels replace the OFFSET components (fk.h).
// An End Site becomes a leaf Joint "<parent>_end" ("_end2", ... for a parent's further end
// sites) with is_end_site set. Angles are unwrapped; unit and up axis are detected.
//
// Export writes identity-axis joints only: BVH has no pre-rotation, so a joint with a
// non-identity `axis` (ASF imports) must be baked into plain Euler channels first.
// write_bvh ignores `axis`; save_bvh refuses such a motion (see check_bvh_writable).
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/motion.h"

namespace motex {

// `file` names the input in error messages and warnings. Errors carry line and column.
// Never allocates by the Frames: count; the data rows decide the frame count.
Result<Motion> parse_bvh(std::string_view text, const std::string& file);
Result<Motion> load_bvh(const std::string& path);

// BVH text of `motion` in its own unit and axes, keeping each joint's channel order
// (rotation channels are written in rotation_order's sequence), LF line ends, tab indents,
// frame values with 6 decimals, offsets exactly. Joints are written depth first from each
// root, and the data columns follow that order. End site names are not stored by BVH.
// `motion` must pass validate() (a programmer error otherwise); check check_bvh_writable first.
std::string write_bvh(const Motion& motion);
Status save_bvh(const Motion& motion, const std::string& path);  // atomic; refuses what check_bvh_writable names

// Ok when write_bvh can represent `motion` faithfully; otherwise an error (no file) saying why
// not: a joint with a non-identity axis, a name BVH cannot hold, more than 6 or repeated channels, ...
Status check_bvh_writable(const Motion& motion);

}  // namespace motex
