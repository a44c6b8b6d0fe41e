#pragma once
// Every file motex writes goes through here: written to a temporary file in the same
// folder, flushed to disk, then renamed over the target, so a crash or kill leaves either
// the old complete file or the new complete one, never a torn mix.
#include <string>
#include <string_view>

#include "core/error.h"

namespace motex {

Status write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace motex
