#include "app/model/open_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace motex::app {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// An Error as one line: the loader's errors name their file already.
std::string describe(const Error& error) { return error.file.empty() ? error.message : error.to_string(); }

}  // namespace

bool is_openable_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".bvh" || ext == ".amc" || ext == ".gltf" || ext == ".glb" || ext == ".json";
}

bool is_listed_motion_file(const std::string& path) {
    return is_openable_path(path) || lower_extension(path) == ".asf";
}

DropOutcome open_first_openable(const std::vector<std::string>& paths,
                                const std::function<Status(const std::string&)>& open) {
    DropOutcome outcome;
    const bool has_amc =
        std::any_of(paths.begin(), paths.end(), [](const std::string& p) { return lower_extension(p) == ".amc"; });
    for (const std::string& path : paths) {
        if (lower_extension(path) == ".asf" && has_amc) continue;
        if (!is_openable_path(path)) {
            outcome.failures.push_back(file_name(path) +
                                       ": expected a .bvh, .amc, .gltf, .glb motion or a .json project");
            continue;
        }
        if (!outcome.opened.empty()) {
            outcome.ignored.push_back(path);
            continue;
        }
        if (Status opened = open(path); opened)
            outcome.opened = path;
        else
            outcome.failures.push_back(describe(opened.error()));
    }
    return outcome;
}

std::string describe_drop(const DropOutcome& outcome) {
    std::string text;
    if (!outcome.opened.empty())
        text = "Opened " + file_name(outcome.opened) + ".";
    else
        text = "Nothing was opened.";
    for (const std::string& failure : outcome.failures) text += "\n" + failure;
    if (!outcome.ignored.empty()) {
        text += "\nOne file opens at a time; left out:";
        for (const std::string& path : outcome.ignored) text += " " + file_name(path);
    }
    return text;
}

}  // namespace motex::app
