#include "app/timeline_panel.h"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace motex::app {

void TimelinePanel::handle_shortcuts(const ImGuiIO& io, Playback& playback) {
    if (io.WantCaptureKeyboard || io.WantTextInput) return;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) playback.toggle();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) playback.step(+1);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) playback.step(-1);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) playback.seek(0);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End), false)) playback.seek(playback.frame_count() - 1);
}

std::string status_text(const Document& doc) {
    const Motion& m = doc.motion;
    char text[512];
    std::snprintf(text, sizeof text, "%s    %d frames    %.4g fps    %.2f s    %d joints    unit %s%s",
                  std::filesystem::path(doc.path).filename().string().c_str(), m.frame_count(), m.fps, m.duration(),
                  m.skeleton.animated_joint_count(), m.unit.name.c_str(), m.unit.detected ? " (guessed)" : "");
    return text;
}

void TimelinePanel::gui(const Layout& layout, Playback& playback, const Document* doc, const std::string& note) {
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
    ImGui::SetNextWindowPos(ImVec2(0.0f, layout.height - layout.timeline_height));
    ImGui::SetNextWindowSize(ImVec2(layout.width, layout.timeline_height));
    if (ImGui::Begin("##timeline", nullptr, flags)) {
        const bool has_clip = doc != nullptr && playback.frame_count() > 0;
        ImGui::BeginDisabled(!has_clip);
        if (ImGui::Button("|<")) playback.seek(0);
        ImGui::SameLine();
        if (ImGui::Button("<")) playback.step(-1);
        ImGui::SameLine();
        if (ImGui::Button(playback.playing() ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 4.0f, 0.0f))) playback.toggle();
        ImGui::SameLine();
        if (ImGui::Button(">")) playback.step(+1);
        ImGui::SameLine();
        if (ImGui::Button(">|")) playback.seek(playback.frame_count() - 1);
        ImGui::SameLine();

        char time_label[64];
        std::snprintf(time_label, sizeof time_label, "%7.2f s", playback.time());
        const float label_width = ImGui::CalcTextSize(time_label).x + ImGui::GetStyle().ItemSpacing.x;
        ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - label_width, 50.0f));
        int frame = playback.frame();
        const int last = std::max(playback.frame_count() - 1, 0);
        if (ImGui::SliderInt("##frame", &frame, 0, last, "frame %d", ImGuiSliderFlags_AlwaysClamp)) playback.seek(frame);
        ImGui::SameLine();
        ImGui::TextUnformatted(time_label);
        ImGui::EndDisabled();

        ImGui::Separator();
        if (doc != nullptr) ImGui::TextUnformatted(status_text(*doc).c_str());
        else ImGui::TextDisabled("%s", note.c_str());
    }
    ImGui::End();
}

}  // namespace motex::app
