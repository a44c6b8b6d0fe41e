#pragma once
// What the app remembers between runs that is not part of a document: the recent files, the
// window's size and position, which panels are shown and the folder the file browser was last
// in. Stored as JSON in $XDG_CONFIG_HOME/motex/settings.json (else ~/.config/motex/...),
// written atomically. Layout (version 1):
//   {"format": "motex-settings", "version": 1, "recent_files": ["/walks/07_05.bvh"],
//    "window": {"width": 1280, "height": 720, "x": 40, "y": 30}, "panels": {"history": false},
//    "last_folder": "/walks"}
// A file that does not parse or holds wrong fields is an error value; the app reports it and
// runs with the defaults.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace motex::app {

constexpr int kSettingsVersion = 1;
constexpr size_t kMaxRecentFiles = 10;

struct WindowPlacement {
    int width = 1280;  // logical units (screen coordinates)
    int height = 720;
    bool has_position = false;  // false: the window system places the window
    int x = 0;
    int y = 0;
    bool operator==(const WindowPlacement&) const = default;
};

struct AppSettings {
    std::vector<std::string> recent_files;  // most recent first, absolute, unique, at most kMaxRecentFiles
    WindowPlacement window;
    std::map<std::string, bool> panels;  // panel name -> shown; panels not listed keep their default
    std::string last_folder;             // where the file browser opens; "" = the working folder
    bool operator==(const AppSettings&) const = default;
};

// Puts `path` (made absolute) first in the recent list, removing an earlier entry of the same
// file and the oldest entries beyond kMaxRecentFiles.
void add_recent_file(AppSettings& settings, const std::string& path);
// Removes one entry (after it failed to open because the file is gone).
void remove_recent_file(AppSettings& settings, const std::string& path);
// Removes entries whose file no longer exists.
void drop_missing_recent_files(AppSettings& settings);

// $XDG_CONFIG_HOME/motex/settings.json, else ~/.config/motex/settings.json, else in the
// working folder.
std::string default_settings_path();
// Where ImGui's own window layout is kept: imgui.ini beside the settings file.
std::string imgui_layout_path(const std::string& settings_path);

// The file's text: pretty JSON ending in a newline; the same settings always give the same bytes.
std::string settings_json(const AppSettings& settings);
// Parses and validates; errors name `path`, with line and column for malformed JSON. Recent
// entries beyond kMaxRecentFiles and repeats are dropped, not errors.
Result<AppSettings> parse_settings(std::string_view text, const std::string& path);

// A missing file gives the defaults; an unreadable or bad one an error. Recent files that no
// longer exist are dropped.
Result<AppSettings> load_settings(const std::string& path);
// Creates the folder when needed and writes atomically.
Status save_settings(const AppSettings& settings, const std::string& path);

}  // namespace motex::app
