#pragma once
// Which files the app opens, and drag and drop of several files at once. No UI: the app
// passes its own open function, so the rule is tested without a window.
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace motex::app {

// A motion the app opens (.bvh .amc .gltf .glb) or a project (.json); case-insensitive.
bool is_openable_path(const std::string& path);
// What the file browser lists: the openable files plus .asf skeletons (shown so an ASF/AMC
// pair is recognisable; opening the .asf itself says to open the .amc).
bool is_listed_motion_file(const std::string& path);

struct DropOutcome {
    std::string opened;                 // the file that opened, "" when none did
    std::vector<std::string> failures;  // "file: why" for each file that could not be opened
    std::vector<std::string> ignored;   // openable files left over once one had opened
};

// Drag and drop: tries `paths` in order and opens the first one `open` accepts (one document
// at a time). Files of other types and files that fail to open are reported in `failures`;
// an .asf dropped together with an .amc is the skeleton of that .amc and is not reported.
DropOutcome open_first_openable(const std::vector<std::string>& paths,
                                const std::function<Status(const std::string&)>& open);

// One text for the user: what opened, what failed and why, what was left out.
std::string describe_drop(const DropOutcome& outcome);

}  // namespace motex::app
