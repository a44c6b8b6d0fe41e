#include "app/export_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

namespace motex::app {

namespace {

constexpr ExportFormat kFormats[] = {ExportFormat::Glb, ExportFormat::Gltf, ExportFormat::Bvh};
constexpr const char* kFormatLabels[] = {"glTF binary (.glb)", "glTF (.gltf)", "BVH (.bvh)"};

}  // namespace

void ExportDialog::open(const std::string& folder, const std::string& stem, bool has_synthesis) {
    m_source = has_synthesis ? ExportSource::Synthesized : ExportSource::Original;
    const std::string name = stem.empty() ? "motion" : stem;
    m_path = with_format_extension((std::filesystem::path(folder) / name).string(), m_format);
    m_result.clear();
    m_failed = false;
    m_visible = true;
    m_pending_open = true;
}

void ExportDialog::show_result(const Result<std::string>& result) {
    m_failed = !result;
    m_result = result ? *result : (result.error().file.empty() ? result.error().message : result.error().to_string());
}

void ExportDialog::format_row() {
    int format = 0;
    while (kFormats[format] != m_format) ++format;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
    if (ImGui::Combo("format", &format, kFormatLabels, IM_ARRAYSIZE(kFormatLabels))) {
        m_format = kFormats[format];
        m_path = with_format_extension(m_path, m_format);
    }
}

std::optional<ExportRequest> ExportDialog::gui(bool has_synthesis) {
    if (!m_visible) return std::nullopt;
    constexpr const char* kId = "Export motion###export-dialog";
    if (m_pending_open) {
        ImGui::OpenPopup(kId);
        m_pending_open = false;
    }
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(viewport->Size.x * 0.8f, 640.0f), 0.0f), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(kId, &m_visible, ImGuiWindowFlags_NoSavedSettings)) {
        m_visible = false;
        return std::nullopt;
    }
    std::optional<ExportRequest> request;
    if (!has_synthesis && m_source == ExportSource::Synthesized) m_source = ExportSource::Original;
    int source = int(m_source);
    ImGui::RadioButton("the clip as edited (trim, in place)", &source, int(ExportSource::Original));
    ImGui::BeginDisabled(!has_synthesis);
    ImGui::RadioButton(has_synthesis ? "the synthesized walk" : "the synthesized walk (synthesize first)", &source,
                       int(ExportSource::Synthesized));
    ImGui::EndDisabled();
    m_source = ExportSource(source);
    format_row();
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 6.0f);
    ImGui::InputText("##export-path", &m_path);
    ImGui::SameLine();
    if (ImGui::Button("Browse...")) {
        const std::filesystem::path current(m_path);
        m_browser.open(FileBrowser::Mode::Save, "Export to", current.parent_path().string(),
                       {{std::string("Export (") + format_extension(m_format) + ")", {format_extension(m_format)}}},
                       current.filename().string());
    }
    if (std::optional<std::string> picked = m_browser.gui()) m_path = *picked;
    ImGui::Separator();
    ImGui::BeginDisabled(m_path.empty());
    if (ImGui::Button("Export", ImVec2(ImGui::GetFontSize() * 7.0f, 0.0f))) request = ExportRequest{m_source, m_path};
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Close") || (!m_browser.is_open() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))))
        m_visible = false;
    if (!m_result.empty()) {
        const ImVec4 colour = m_failed ? ImVec4(0.95f, 0.55f, 0.55f, 1.0f) : ImVec4(0.55f, 0.85f, 0.55f, 1.0f);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(colour, "%s", m_result.c_str());
        ImGui::PopTextWrapPos();
    }
    if (!m_visible) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return request;
}

}  // namespace motex::app
