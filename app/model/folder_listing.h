#pragma once
// One folder's contents for the in-app file browser, read once when the folder changes (not
// every frame). No UI. Bounded: a folder with very many entries is cut off, never a hang.
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace motex::app {

constexpr size_t kMaxFolderEntries = 5000;

struct FolderEntry {
    std::string name;  // file or folder name, no path
    bool is_folder = false;
};

struct FolderListing {
    std::string folder;                // absolute, lexically normal
    std::vector<FolderEntry> entries;  // folders first, then files; each group by name, case-insensitive
    bool truncated = false;            // more than kMaxFolderEntries entries: the rest were left out
};

// Lists `folder`, keeping files only when `keep_file(name)`; hidden entries (".name") are
// skipped. Fails when the folder does not exist, is not a folder or cannot be read.
Result<FolderListing> list_folder(const std::string& folder, const std::function<bool(const std::string&)>& keep_file);

// The folder above `folder` (the root stays the root).
std::string parent_folder(const std::string& folder);

}  // namespace motex::app
