#include "app/synthesis_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace motex::app {

namespace {

// Reports a refused parameter in the status line rather than dropping it silently.
void set(Editor& editor, SynthesisStatus& status, const char* name, const std::string& value, int drag_id = 0) {
    if (Status done = editor.set_parameter(name, value, drag_id); !done) status.message = done.error().message;
}

}  // namespace

void SynthesisPanel::int_parameter(Editor& editor, SynthesisStatus& status, const char* label, const char* name, int lo,
                                   int hi) {
    const Parameter& parameter = *find_parameter(name);
    const int value = editor.state().synthesis.*std::get<int SynthesisSettings::*>(parameter.field);
    lo = std::max(lo, static_cast<int>(parameter.min));
    hi = std::min(hi, static_cast<int>(parameter.max));
    int edited = value;
    const bool changed = ImGui::SliderInt(label, &edited, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemActivated()) m_drag_id = editor.new_drag_id();
    if (changed && edited != value) set(editor, status, name, std::to_string(edited), m_drag_id);
}

void SynthesisPanel::double_parameter(Editor& editor, SynthesisStatus& status, const char* label, const char* name,
                                      double lo, double hi, const char* format, bool logarithmic) {
    const Parameter& parameter = *find_parameter(name);
    const double value = editor.state().synthesis.*std::get<double SynthesisSettings::*>(parameter.field);
    lo = std::max(lo, parameter.min);
    hi = std::min(hi, parameter.max);
    double edited = value;
    const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
    const bool changed = ImGui::SliderScalar(label, ImGuiDataType_Double, &edited, &lo, &hi, format, flags);
    if (ImGui::IsItemActivated()) m_drag_id = editor.new_drag_id();
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", edited);
    if (changed && edited != value) set(editor, status, name, text, m_drag_id);
}

// A run longer than a glance shows how far it has come and can be stopped; a short one (the
// live preview of most edits) only says it is running, so the panel does not flicker.
void SynthesisPanel::progress_line(SynthesisStatus& status) {
    constexpr double kProgressAfterSeconds = 0.3;
    if (status.running_seconds < kProgressAfterSeconds) {
        ImGui::SameLine();
        ImGui::TextUnformatted("running...");
        return;
    }
    const ImGuiStyle& style = ImGui::GetStyle();
    const float cancel_width = ImGui::CalcTextSize("Cancel").x + 2.0f * style.FramePadding.x;
    const float bar_width = std::max(1.0f, ImGui::GetContentRegionAvail().x - cancel_width - style.ItemSpacing.x);
    const std::string label = std::to_string(static_cast<int>(status.progress * 100.0)) + "%";
    ImGui::ProgressBar(static_cast<float>(status.progress), ImVec2(bar_width, 0.0f), label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) status.cancel_requested = true;
}

bool SynthesisPanel::gui(Editor& editor, SynthesisStatus& status, float window_width) {
    constexpr float kRoomyWidth = 900.0f;
    bool run_now = false;
    ImGui::SetNextWindowCollapsed(window_width < kRoomyWidth, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(12.0f, 12.0f + ImGui::GetFrameHeight()),
                            ImGuiCond_FirstUseEver);  // below the menu bar
    ImGui::SetNextWindowSize(ImVec2(300.0f, 0.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Synthesis")) {
        ImGui::End();
        return false;
    }
    // The sliders take the width the longest label leaves: beside ImGui's default (65% of the
    // window) "minimum jump" was cut off at the app's 15 px font.
    float label_room = 0.0f;
    for (const char* label :
         {"top-k (0 = all)", "physical radius", "neighborhood", "patch frames", "minimum jump", "coarse patches"})
        label_room = std::max(label_room, ImGui::CalcTextSize(label).x);
    ImGui::PushItemWidth(-(label_room + ImGui::GetStyle().ItemInnerSpacing.x));
    const SynthesisSettings s = editor.state().synthesis;
    const auto shown = [&](const char* name) { return applies_to(*find_parameter(name), s.method); };
    std::vector<const char*> methods;
    for (const std::string_view name : find_parameter("method")->choices) methods.push_back(name.data());  // literals
    int method = static_cast<int>(s.method);
    if (ImGui::Combo("method", &method, methods.data(), static_cast<int>(methods.size())) &&
        method != static_cast<int>(s.method))
        set(editor, status, "method", methods[static_cast<size_t>(method)]);
    // The sliders' practical ranges: what a walk of a few seconds needs, narrower than the table's.
    int_parameter(editor, status, "frames", "frames", 60, 7200);
    if (shown("neighborhood")) int_parameter(editor, status, "neighborhood", "neighborhood", 1, 60);
    if (shown("weighting")) {
        bool correlation = s.weighting == Weighting::Correlation;
        if (ImGui::Checkbox("correlation weighting", &correlation))
            set(editor, status, "weighting", correlation ? "correlation" : "physical");
        if (correlation)
            int_parameter(editor, status, "top-k (0 = all)", "top_k", 0, 64);
        else
            int_parameter(editor, status, "physical radius", "physical_radius", 0, 8);
    }
    if (shown("overlap")) int_parameter(editor, status, "overlap", "overlap", 2, 60);
    if (shown("blend")) int_parameter(editor, status, "blend", "blend", 0, 20);
    if (shown("patch_frames")) int_parameter(editor, status, "patch frames", "patch_frames", 10, 600);
    if (shown("min_jump")) int_parameter(editor, status, "minimum jump", "min_jump", 0, 600);
    if (shown("transition")) double_parameter(editor, status, "transition", "transition", 0.0, 1.0, "%.2f s");
    if (shown("patch_seconds")) double_parameter(editor, status, "patch length", "patch_seconds", 0.125, 1.5, "%.2f s");
    if (shown("coarse_patches")) int_parameter(editor, status, "coarse patches", "coarse_patches", 1, 20);
    if (shown("rounds")) int_parameter(editor, status, "rounds", "rounds", 1, 10);
    if (shown("alpha")) double_parameter(editor, status, "alpha", "alpha", 0.001, 1000.0, "%.3g", true);
    bool cleanup = s.cleanup;
    if (ImGui::Checkbox("foot cleanup", &cleanup)) set(editor, status, "cleanup", cleanup ? "on" : "off");
    ImGui::Text("seed %llu", static_cast<unsigned long long>(s.seed));
    ImGui::SameLine();
    if (ImGui::Button("new seed")) set(editor, status, "seed", std::to_string(s.seed + 1));
    ImGui::Separator();
    ImGui::Checkbox("live preview", &status.live);
    ImGui::SameLine();
    if (ImGui::Button("Synthesize")) run_now = true;
    if (status.running) progress_line(status);
    if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());
    ImGui::PopItemWidth();
    ImGui::End();
    return run_now;
}

}  // namespace motex::app
