#include "app/menu_bar.h"

#include <imgui.h>

#include <filesystem>

namespace motex::app {

namespace {

MenuChoice choose(MenuAction action) { return MenuChoice{action, {}}; }

void recent_menu(const std::vector<std::string>& recent, MenuChoice& choice) {
    if (!ImGui::BeginMenu("Recent files", !recent.empty())) return;
    for (size_t i = 0; i < recent.size(); ++i) {
        // The name to recognise it by, the folder to tell apart two files of the same name.
        const std::filesystem::path path(recent[i]);
        const std::string label =
            std::to_string(i + 1) + "  " + path.filename().string() + "###recent" + std::to_string(i);
        if (ImGui::MenuItem(label.c_str(), path.parent_path().string().c_str()))
            choice = {MenuAction::OpenRecent, recent[i]};
    }
    ImGui::EndMenu();
}

}  // namespace

MenuChoice MenuBar::handle_shortcuts(const ImGuiIO& io) const {
    if (io.WantTextInput || !io.KeyCtrl) return {};
    // GLFW reports letters by their upper-case ASCII codes, whatever the keyboard layout.
    if (ImGui::IsKeyPressed('O', false)) return choose(io.KeyShift ? MenuAction::OpenProject : MenuAction::Open);
    if (ImGui::IsKeyPressed('S', false))
        return choose(io.KeyShift ? MenuAction::SaveProjectAs : MenuAction::SaveProject);
    if (ImGui::IsKeyPressed('E', false)) return choose(MenuAction::Export);
    if (ImGui::IsKeyPressed('Q', false)) return choose(MenuAction::Quit);
    return {};
}

MenuChoice MenuBar::gui(const std::vector<std::string>& recent, bool can_save, const std::vector<ViewToggle>& toggles,
                        const std::string& note) const {
    MenuChoice choice;
    if (!ImGui::BeginMainMenuBar()) return choice;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) choice = choose(MenuAction::Open);
        if (ImGui::MenuItem("Open project...", "Ctrl+Shift+O")) choice = choose(MenuAction::OpenProject);
        recent_menu(recent, choice);
        ImGui::Separator();
        if (ImGui::MenuItem("Save project", "Ctrl+S", false, can_save)) choice = choose(MenuAction::SaveProject);
        if (ImGui::MenuItem("Save project as...", "Ctrl+Shift+S", false, can_save))
            choice = choose(MenuAction::SaveProjectAs);
        if (ImGui::MenuItem("Export...", "Ctrl+E", false, can_save)) choice = choose(MenuAction::Export);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) choice = choose(MenuAction::Quit);
        ImGui::EndMenu();
    }
    if (!toggles.empty() && ImGui::BeginMenu("View")) {
        for (const ViewToggle& toggle : toggles) ImGui::MenuItem(toggle.label, toggle.shortcut, toggle.shown);
        ImGui::EndMenu();
    }
    // After the menus: the right end of the bar is under the docked plots window.
    if (!note.empty()) {
        ImGui::Spacing();
        ImGui::TextDisabled("%s", note.c_str());
    }
    ImGui::EndMainMenuBar();
    return choice;
}

}  // namespace motex::app
