#pragma once
// An in-app file browser (a modal ImGui window, not a native dialog, so the frame loop never
// stops): the folder's subfolders and the files that pass the chosen filter, a path field
// (type a folder or a file and press Enter), the parent folder button, and the reason when a
// folder cannot be read. The folder is read once when it changes, never every frame.
#include <optional>
#include <string>
#include <vector>

#include "app/model/folder_listing.h"

namespace motex::app {

struct FileFilter {
    std::string label;                    // "Motions (.bvh .amc .asf .gltf .glb)"
    std::vector<std::string> extensions;  // lower case, with the dot; empty = every file
};

// The filters of File > Open...: all supported files, motions only, projects only.
std::vector<FileFilter> open_filters();

class FileBrowser {
public:
    enum class Mode { Open, Save };

    // Shows the browser from the next gui() on, in `folder` (the working folder when it cannot
    // be read). Save mode proposes `file_name` and keeps to the first filter's extension.
    void open(Mode mode, std::string title, const std::string& folder, std::vector<FileFilter> filters,
              std::string file_name = "");
    bool is_open() const { return m_visible; }
    // Draws the browser while it is open. Returns the chosen path once, when the user presses
    // Open / Save, presses Enter in the name field or double-clicks a file; the browser closes.
    std::optional<std::string> gui();
    // The folder shown last (the app remembers it between runs).
    const std::string& folder() const { return m_listing.folder; }

private:
    void change_folder(const std::string& folder);
    void path_row();
    // The folder's entries; returns a path when a file was double-clicked.
    std::optional<std::string> entry_list(float height);
    std::optional<std::string> bottom_row();
    // The path for the current name (adds the save extension), or nothing when it is empty.
    std::optional<std::string> chosen_path() const;
    bool keeps(const std::string& name) const;

    Mode m_mode = Mode::Open;
    std::string m_title;
    std::vector<FileFilter> m_filters;
    int m_filter = 0;
    FolderListing m_listing;
    std::string m_problem;    // why the folder (or the typed path) could not be used
    std::string m_path_text;  // the path field
    std::string m_name;       // the selected or typed file name
    bool m_visible = false;
    bool m_pending_open = false;  // ImGui's popup is opened on the next gui()
};

}  // namespace motex::app
