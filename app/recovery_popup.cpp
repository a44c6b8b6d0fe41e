#include "app/recovery_popup.h"

#include <imgui.h>

#include <filesystem>

namespace motex::app {

void RecoveryPopup::offer(ProjectFile autosave, std::string path) {
    m_autosave = std::move(autosave);
    m_path = std::move(path);
    m_opened = false;
}

Status RecoveryPopup::gui(Editor& editor) {
    if (!m_autosave) return Ok{};
    const char* id = "Recover unsaved work?###recovery";
    if (!m_opened) {
        ImGui::OpenPopup(id);
        m_opened = true;
    }
    Status result = Ok{};
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        const std::string& of = m_autosave->autosave_of;
        ImGui::Text("motex did not exit cleanly last time. An autosave holds edits to %s",
                    of.empty() ? "an unsaved document" : std::filesystem::path(of).filename().string().c_str());
        ImGui::Text("(%zu clip(s)) that were never saved.", m_autosave->state.clips.size());
        ImGui::TextDisabled("%s", m_path.c_str());
        ImGui::Spacing();
        if (ImGui::Button("Recover", ImVec2(120.0f, 0.0f))) {
            result = editor.recover(*m_autosave);
            m_autosave.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(120.0f, 0.0f))) {
            std::error_code ec;
            std::filesystem::remove(m_path, ec);
            m_autosave.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return result;
}

}  // namespace motex::app
