#include "app/model/folder_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/model/document_state.h"

namespace motex::app {

namespace fs = std::filesystem;

namespace {

bool name_less(const FolderEntry& a, const FolderEntry& b) {
    if (a.is_folder != b.is_folder) return a.is_folder;
    const auto lower = [](unsigned char c) { return std::tolower(c); };
    return std::lexicographical_compare(a.name.begin(), a.name.end(), b.name.begin(), b.name.end(),
                                        [&](char x, char y) { return lower(x) < lower(y); });
}

}  // namespace

Result<FolderListing> list_folder(const std::string& folder, const std::function<bool(const std::string&)>& keep_file) {
    FolderListing listing;
    listing.folder = normalized_path(folder.empty() ? "." : folder);
    // lexically_normal keeps a trailing separator ("/walks/"); drop it so names join cleanly.
    while (listing.folder.size() > 1 && listing.folder.back() == fs::path::preferred_separator)
        listing.folder.pop_back();
    std::error_code ec;
    if (!fs::is_directory(listing.folder, ec)) return make_error(listing.folder, "expected a folder");
    fs::directory_iterator it(listing.folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) return make_error(listing.folder, "expected a folder that can be read: " + ec.message());
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) return make_error(listing.folder, "expected a folder that can be read: " + ec.message());
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code type_ec;
        const bool is_folder = it->is_directory(type_ec);
        if (!is_folder && !keep_file(name)) continue;
        if (listing.entries.size() == kMaxFolderEntries) {
            listing.truncated = true;
            break;
        }
        listing.entries.push_back({name, is_folder});
    }
    std::sort(listing.entries.begin(), listing.entries.end(), name_less);
    return listing;
}

std::string parent_folder(const std::string& folder) {
    const fs::path p = fs::path(normalized_path(folder)).lexically_normal();
    const fs::path trimmed = p.has_filename() ? p : p.parent_path();
    const fs::path parent = trimmed.parent_path();
    return parent.empty() ? trimmed.string() : parent.string();
}

}  // namespace motex::app
