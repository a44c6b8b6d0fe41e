#pragma once
// The main menu bar at the top of the window. File: Open... (Ctrl+O), Open project...
// (Ctrl+Shift+O), Save project (Ctrl+S), Save project as... (Ctrl+Shift+S), Recent files,
// Export... (Ctrl+E), Quit (Ctrl+Q). View: one check item per panel. After the menus, the note
// of the last file action ("opened 07_05.bvh: frame 0 ... left out"). The bar only reports
// what was chosen; the app carries it out.
#include <string>
#include <vector>

struct ImGuiIO;

namespace motex::app {

enum class MenuAction { None, Open, OpenProject, SaveProject, SaveProjectAs, OpenRecent, Export, Quit };

struct MenuChoice {
    MenuAction action = MenuAction::None;
    std::string recent_path;  // OpenRecent: the file chosen
};

// A panel the View menu shows and hides; `shown` is read and written.
struct ViewToggle {
    const char* label;
    const char* shortcut;  // shown beside the item, or nullptr
    bool* shown;
};

class MenuBar {
public:
    // Ctrl+O, Ctrl+Shift+O, Ctrl+S, Ctrl+Shift+S, Ctrl+E, Ctrl+Q, unless a text field has the keyboard.
    MenuChoice handle_shortcuts(const ImGuiIO& io) const;
    // Draws the bar. `recent` is most recent first; `can_save` is false without a clip.
    MenuChoice gui(const std::vector<std::string>& recent, bool can_save, const std::vector<ViewToggle>& toggles,
                   const std::string& note) const;
};

}  // namespace motex::app
