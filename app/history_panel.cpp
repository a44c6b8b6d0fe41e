#include "app/history_panel.h"

#include <imgui.h>

namespace motex::app {

void HistoryPanel::handle_shortcuts(const ImGuiIO& io, Editor& editor) {
    if (io.WantTextInput || !io.KeyCtrl) return;
    // GLFW reports letters by their upper-case ASCII codes, whatever the keyboard layout.
    if (ImGui::IsKeyPressed('Z')) {
        if (io.KeyShift)
            editor.redo();
        else
            editor.undo();
    }
    if (ImGui::IsKeyPressed('Y')) editor.redo();
    if (ImGui::IsKeyPressed('H', false)) toggle();
}

void HistoryPanel::gui(Editor& editor) {
    if (!m_visible) return;
    ImGui::SetNextWindowPos(ImVec2(12.0f, 12.0f + ImGui::GetFrameHeight()),
                            ImGuiCond_FirstUseEver);  // below the menu bar
    ImGui::SetNextWindowSize(ImVec2(260.0f, 280.0f), ImGuiCond_FirstUseEver);
    if (ImGui::Begin("Undo history", &m_visible)) {
        const CommandStack& history = editor.history();
        // Row 0 is the state before any command; row i is the state after command i.
        size_t target = history.position();
        if (ImGui::Selectable("<start>", history.position() == 0)) target = 0;
        for (size_t i = 0; i < history.size(); ++i) {
            const bool applied = i < history.position();
            if (!applied) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
            ImGui::PushID(int(i));
            if (ImGui::Selectable(history.name(i).c_str(), i + 1 == history.position())) target = i + 1;
            ImGui::PopID();
            if (!applied) ImGui::PopStyleColor();
        }
        if (target != history.position()) editor.go_to_history(target);
    }
    ImGui::End();
}

}  // namespace motex::app
