#include "app/timeline_panel.h"

#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <utility>

namespace motex::app {

void TimelinePanel::handle_shortcuts(const ImGuiIO& io, Playback& playback, Editor& editor) {
    if (io.WantCaptureKeyboard || io.WantTextInput) return;
    // GLFW reports letters by their upper-case ASCII codes.
    if (!io.KeyCtrl && ImGui::IsKeyPressed('M', false)) add_mark_here(playback, editor);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) delete_selected_mark(editor);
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

void TimelinePanel::report(const Status& status) { m_problem = status ? std::string() : status.error().message; }

void TimelinePanel::add_mark_here(const Playback& playback, Editor& editor) {
    const Status added = editor.add_mark(playback.frame());
    report(added);
    if (added) m_ruler.select(playback.frame());
}

void TimelinePanel::delete_selected_mark(Editor& editor) {
    if (m_ruler.selected() < 0) return;
    report(editor.remove_mark(m_ruler.selected()));
    m_ruler.select(-1);
}

void TimelinePanel::edit_buttons(const Playback& playback, Editor& editor) {
    if (ImGui::Button("Add mark (M)")) add_mark_here(playback, editor);
    ImGui::SameLine();
    ImGui::BeginDisabled(m_ruler.selected() < 0);
    if (ImGui::Button("Delete mark")) delete_selected_mark(editor);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Detect strides")) report(editor.detect_marks());
    ImGui::SameLine();
    const ClipState* clip = editor.state().current_clip();
    const int last = editor.current_frame_count() - 1;
    if (ImGui::Button("Trim start here")) report(editor.set_trim(playback.frame(), clip->trim_end(last + 1)));
    ImGui::SameLine();
    if (ImGui::Button("Trim end here")) report(editor.set_trim(clip->trim_first, playback.frame()));
    ImGui::SameLine();
    if (ImGui::Button("Untrim")) report(editor.set_trim(0, last));
    ImGui::SameLine();
    bool in_place = editor.state().in_place;
    if (ImGui::Checkbox("In place", &in_place)) report(editor.set_in_place(in_place));
    ImGui::SameLine();
    ImGui::BeginDisabled(!editor.history().can_undo());
    if (ImGui::Button("Undo")) editor.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!editor.history().can_redo());
    if (ImGui::Button("Redo")) editor.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("History")) m_history_requested = true;
}

void TimelinePanel::gui(const Layout& layout, Playback& playback, Editor& editor, const Document* doc,
                        const std::string& note) {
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
        if (ImGui::Button(playback.playing() ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 4.0f, 0.0f)))
            playback.toggle();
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
        if (ImGui::SliderInt("##frame", &frame, 0, last, "frame %d", ImGuiSliderFlags_AlwaysClamp))
            playback.seek(frame);
        ImGui::SameLine();
        ImGui::TextUnformatted(time_label);

        m_ruler.gui(playback, editor, stride_ruler_height(ImGui::GetFontSize()));
        if (has_clip && editor.current_frame_count() > 0) edit_buttons(playback, editor);
        ImGui::EndDisabled();

        ImGui::Separator();
        const std::string& problem = m_problem.empty() ? m_ruler.problem() : m_problem;
        if (!problem.empty())
            ImGui::TextColored(ImVec4(0.95f, 0.55f, 0.55f, 1.0f), "%s", problem.c_str());
        else if (doc != nullptr)
            ImGui::TextUnformatted(status_text(*doc).c_str());
        else
            ImGui::TextDisabled("%s", note.c_str());
    }
    ImGui::End();
}

}  // namespace motex::app
