#include "app/error_popup.h"

#include <imgui.h>

#include <utility>

namespace motex::app {

void ErrorPopup::show(std::string title, std::string message) {
    m_title = std::move(title);
    m_message = std::move(message);
    m_pending = true;
    m_dismissed = false;
}

void ErrorPopup::gui() {
    // A fixed ID with the title as visible text, so a new title does not orphan the popup.
    const std::string id = m_title + "###error-popup";
    if (m_pending) {
        ImGui::OpenPopup(id.c_str());
        m_pending = false;
        m_open = true;
    }
    if (!m_open) return;
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(320.0f, 0.0f), ImVec2(viewport->Size.x * 0.8f, viewport->Size.y * 0.8f));
    if (ImGui::BeginPopupModal(id.c_str(), nullptr,
                               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::PushTextWrapPos(viewport->Size.x * 0.7f);
        ImGui::TextUnformatted(m_message.c_str());
        ImGui::PopTextWrapPos();
        ImGui::Spacing();
        if (ImGui::Button("OK", ImVec2(120.0f, 0.0f)) || std::exchange(m_dismissed, false) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
            ImGui::CloseCurrentPopup();
            m_open = false;
        }
        ImGui::EndPopup();
    } else {
        m_open = false;
    }
}

}  // namespace motex::app
