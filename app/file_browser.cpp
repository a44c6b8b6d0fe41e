#include "app/file_browser.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace motex::app {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& name) {
    std::string ext = fs::path(name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string joined(const std::string& folder, const std::string& name) { return (fs::path(folder) / name).string(); }

}  // namespace

std::vector<FileFilter> open_filters() {
    return {{"All supported (.bvh .amc .asf .gltf .glb .json)", {".bvh", ".amc", ".asf", ".gltf", ".glb", ".json"}},
            {"Motions (.bvh .amc .asf .gltf .glb)", {".bvh", ".amc", ".asf", ".gltf", ".glb"}},
            {"Projects (.json)", {".json"}},
            {"All files", {}}};
}

void FileBrowser::open(Mode mode, std::string title, const std::string& folder, std::vector<FileFilter> filters,
                       std::string file_name) {
    m_mode = mode;
    m_title = std::move(title);
    m_filters = filters.empty() ? std::vector<FileFilter>{{"All files", {}}} : std::move(filters);
    m_filter = 0;
    m_name = std::move(file_name);
    m_visible = true;
    m_pending_open = true;
    change_folder(folder);
    if (!m_problem.empty() && folder != ".") change_folder(".");
}

bool FileBrowser::keeps(const std::string& name) const {
    const std::vector<std::string>& wanted = m_filters[size_t(m_filter)].extensions;
    return wanted.empty() || std::find(wanted.begin(), wanted.end(), lower_extension(name)) != wanted.end();
}

void FileBrowser::change_folder(const std::string& folder) {
    Result<FolderListing> listing = list_folder(folder, [this](const std::string& name) { return keeps(name); });
    if (!listing) {
        // Keep showing the folder we were in: the user can correct the path.
        m_problem = listing.error().to_string();
        if (m_listing.folder.empty()) m_path_text = folder;
        return;
    }
    m_problem.clear();
    m_listing = std::move(*listing);
    m_path_text = m_listing.folder;
}

void FileBrowser::path_row() {
    if (ImGui::Button("Up")) change_folder(parent_folder(m_listing.folder));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputText("##path", &m_path_text, ImGuiInputTextFlags_EnterReturnsTrue)) {
        std::error_code ec;
        if (fs::is_directory(m_path_text, ec)) {
            change_folder(m_path_text);
        } else if (m_mode == Mode::Open && fs::is_regular_file(m_path_text, ec)) {
            const fs::path typed(m_path_text);
            change_folder(typed.parent_path().empty() ? "." : typed.parent_path().string());
            m_name = typed.filename().string();
        } else {
            m_problem = m_path_text + ": expected a folder" + (m_mode == Mode::Open ? " or a file" : "");
        }
    }
}

std::optional<std::string> FileBrowser::entry_list(float height) {
    std::optional<std::string> chosen;
    std::string enter_folder;
    if (ImGui::BeginChild("##entries", ImVec2(0.0f, height), true)) {
        for (const FolderEntry& entry : m_listing.entries) {
            const std::string label = entry.is_folder ? "[folder]  " + entry.name : entry.name;
            const bool selected = !entry.is_folder && entry.name == m_name;
            if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
                if (entry.is_folder) {
                    if (ImGui::IsMouseDoubleClicked(0)) enter_folder = joined(m_listing.folder, entry.name);
                } else {
                    m_name = entry.name;
                    if (ImGui::IsMouseDoubleClicked(0)) chosen = chosen_path();
                }
            }
        }
        if (m_listing.entries.empty()) ImGui::TextDisabled("no folders or matching files here");
        if (m_listing.truncated)
            ImGui::TextDisabled("only the first %zu entries are listed: type a path above", kMaxFolderEntries);
    }
    ImGui::EndChild();
    if (!enter_folder.empty()) change_folder(enter_folder);
    return chosen;
}

std::optional<std::string> FileBrowser::chosen_path() const {
    if (m_name.empty()) return std::nullopt;
    std::string path = fs::path(m_name).is_absolute() ? m_name : joined(m_listing.folder, m_name);
    const std::vector<std::string>& wanted = m_filters.front().extensions;
    if (m_mode == Mode::Save && !wanted.empty() && lower_extension(path) != wanted.front()) path += wanted.front();
    return path;
}

std::optional<std::string> FileBrowser::bottom_row() {
    std::optional<std::string> chosen;
    if (m_mode == Mode::Open && m_filters.size() > 1) {
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
        if (ImGui::BeginCombo("##filter", m_filters[size_t(m_filter)].label.c_str())) {
            for (size_t i = 0; i < m_filters.size(); ++i)
                if (ImGui::Selectable(m_filters[i].label.c_str(), int(i) == m_filter) && int(i) != m_filter) {
                    m_filter = int(i);
                    change_folder(m_listing.folder);
                }
            ImGui::EndCombo();
        }
        ImGui::SameLine();
    }
    const float buttons = ImGui::GetFontSize() * 10.0f;
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - buttons, 80.0f));
    if (ImGui::InputTextWithHint("##name", "file name", &m_name, ImGuiInputTextFlags_EnterReturnsTrue))
        chosen = chosen_path();
    ImGui::SameLine();
    ImGui::BeginDisabled(m_name.empty());
    if (ImGui::Button(m_mode == Mode::Open ? "Open" : "Save")) chosen = chosen_path();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) m_visible = false;
    return chosen;
}

std::optional<std::string> FileBrowser::gui() {
    if (!m_visible) return std::nullopt;
    const std::string id = m_title + "###file-browser";
    if (m_pending_open) {
        ImGui::OpenPopup(id.c_str());
        m_pending_open = false;
    }
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(viewport->Size.x * 0.7f, viewport->Size.y * 0.7f), ImGuiCond_Appearing);
    std::optional<std::string> chosen;
    if (!ImGui::BeginPopupModal(id.c_str(), &m_visible, ImGuiWindowFlags_NoSavedSettings)) {
        m_visible = false;
        return std::nullopt;
    }
    path_row();
    if (!m_problem.empty()) ImGui::TextColored(ImVec4(0.95f, 0.55f, 0.55f, 1.0f), "%s", m_problem.c_str());
    const float bottom = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    if (std::optional<std::string> picked = entry_list(std::max(ImGui::GetContentRegionAvail().y - bottom, 60.0f)))
        chosen = picked;
    if (std::optional<std::string> picked = bottom_row()) chosen = picked;
    if (chosen) m_visible = false;
    if (!m_visible) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace motex::app
