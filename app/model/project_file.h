#pragma once
// The project file (DESIGN.md "Formats"): JSON holding the clips (paths relative to the
// project file when they can be), their stride marks and trims, the in-place flag and the
// synthesis method and parameters. Written atomically. Layout (version 1):
//   {"format": "motex-project", "version": 1, "current": 0, "in_place": false,
//    "clips": [{"path": "../walks/07_05.bvh", "marks": [12, 130], "trim": [0, -1]}],
//    "synthesis": {"method": "patch", "frames": 1200, ...}}
// An autosave is the same file with "autosave_of": the project it was made from ("" if none).
#include <string>
#include <string_view>

#include "app/model/document_state.h"
#include "core/error.h"

namespace motex::app {

constexpr int kProjectVersion = 1;

struct ProjectFile {
    DocumentState state;      // clip paths absolute (resolved against the file's folder)
    std::string autosave_of;  // autosaves only: the project path, absolute, or ""
};

// The file's text: pretty JSON, keys sorted, ending in a newline; the same state always gives
// the same bytes. `path` is where it will be written (clip paths are made relative to it).
std::string project_json(const DocumentState& state, const std::string& path, const std::string& autosave_of = "");

// Parses and validates the text of `path`. Errors name the file, and the line and column for
// malformed JSON; a wrong field says what was expected ("expected clips[0].marks ...").
// Marks are checked for order here; against the clip's length only once it is loaded.
Result<ProjectFile> parse_project(std::string_view text, const std::string& path);

Status save_project(const DocumentState& state, const std::string& path, const std::string& autosave_of = "");
Result<ProjectFile> load_project(const std::string& path);

}  // namespace motex::app
