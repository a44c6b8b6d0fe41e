#include "app/stride_ruler.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace motex::app {

namespace {

// Blues and greys only: the screenshot tests look for the skeleton's orange.
constexpr ImU32 kBackground = IM_COL32(38, 40, 46, 255);
constexpr ImU32 kBandEven = IM_COL32(52, 84, 124, 255);
constexpr ImU32 kBandOdd = IM_COL32(40, 64, 98, 255);
constexpr ImU32 kTrimmedAway = IM_COL32(0, 0, 0, 150);
constexpr ImU32 kMark = IM_COL32(120, 215, 250, 255);
constexpr ImU32 kSelectedMark = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kCursor = IM_COL32(230, 230, 235, 255);
constexpr float kGrabPixels = 5.0f;  // how near a mark a press must be to take it

struct FrameScale {
    float x0 = 0.0f, width = 1.0f;
    int frames = 1;
    float x_of(int frame) const { return x0 + width * (frames > 1 ? float(frame) / float(frames - 1) : 0.5f); }
    int frame_at(float x) const {
        if (frames <= 1) return 0;
        return std::clamp(int(std::lround((x - x0) / width * float(frames - 1))), 0, frames - 1);
    }
};

// The mark nearest to `x` within the grab distance, or -1.
int mark_near(const std::vector<int>& marks, const FrameScale& scale, float x) {
    int best = -1;
    float best_distance = kGrabPixels;
    for (const int mark : marks) {
        const float distance = std::abs(scale.x_of(mark) - x);
        if (distance <= best_distance) {
            best_distance = distance;
            best = mark;
        }
    }
    return best;
}

}  // namespace

void StrideRuler::drag_to(int frame, Editor& editor) {
    if (frame == m_selected) return;
    const std::vector<int>& marks = editor.state().current_clip()->marks;
    // Passing over another mark: wait until the pointer is past it rather than merge two marks.
    if (std::binary_search(marks.begin(), marks.end(), frame)) return;
    if (Status moved = editor.move_mark(m_selected, frame, m_drag_id); moved) m_selected = frame;
}

void StrideRuler::gui(Playback& playback, Editor& editor, float height) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
    ImGui::InvisibleButton("##stride-ruler", ImVec2(width, height));
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), kBackground);

    const ClipState* clip = editor.state().current_clip();
    const int frames = editor.current_frame_count();
    if (clip == nullptr || frames == 0) return;
    const FrameScale scale{origin.x + 4.0f, width - 8.0f, frames};
    const float top = origin.y, bottom = origin.y + height;

    const std::vector<int>& marks = clip->marks;
    for (size_t i = 0; i + 1 < marks.size(); ++i)
        draw->AddRectFilled(ImVec2(scale.x_of(marks[i]), top + 3.0f), ImVec2(scale.x_of(marks[i + 1]), bottom - 3.0f),
                            i % 2 == 0 ? kBandEven : kBandOdd);
    const int trim_first = clip->trim_first, trim_last = clip->trim_end(frames);
    if (trim_first > 0)
        draw->AddRectFilled(ImVec2(origin.x, top), ImVec2(scale.x_of(trim_first), bottom), kTrimmedAway);
    if (trim_last < frames - 1)
        draw->AddRectFilled(ImVec2(scale.x_of(trim_last), top), ImVec2(origin.x + width, bottom), kTrimmedAway);
    for (const int mark : marks) {
        const float x = scale.x_of(mark);
        draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), mark == m_selected ? kSelectedMark : kMark,
                      mark == m_selected ? 3.0f : 2.0f);
    }
    const float cursor = scale.x_of(playback.frame());
    draw->AddTriangleFilled(ImVec2(cursor - 4.0f, top), ImVec2(cursor + 4.0f, top), ImVec2(cursor, top + 6.0f),
                            kCursor);
    draw->AddLine(ImVec2(cursor, top), ImVec2(cursor, bottom), kCursor, 1.0f);

    const float mouse_x = ImGui::GetIO().MousePos.x;
    if (ImGui::IsItemActivated()) {
        m_selected = mark_near(marks, scale, mouse_x);
        m_drag_id = m_selected >= 0 ? editor.new_drag_id() : 0;
        m_problem.clear();
    }
    if (ImGui::IsItemActive()) {
        if (m_drag_id != 0)
            drag_to(scale.frame_at(mouse_x), editor);
        else
            playback.seek(scale.frame_at(mouse_x));
    } else {
        m_drag_id = 0;
    }
    if (ImGui::IsItemHovered()) {
        const int hovered = mark_near(marks, scale, mouse_x);
        ImGui::SetTooltip(hovered >= 0 ? "mark at frame %d: drag to move, Delete removes it" : "frame %d",
                          hovered >= 0 ? hovered : scale.frame_at(mouse_x));
    }
    // A mark removed by undo is no longer selected.
    if (m_selected >= 0 && !std::binary_search(marks.begin(), marks.end(), m_selected)) m_selected = -1;
}

}  // namespace motex::app
