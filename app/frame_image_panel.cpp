#include "app/frame_image_panel.h"

#include <imgui.h>

#include "core/plot/pictures.h"

namespace motex::app {

void FrameImagePanel::set_document(const Document* doc) {
    m_doc = doc;
    m_names.clear();
    m_problem.clear();
    m_plot.clear();
    if (doc == nullptr) return;
    const Motion& motion = doc->motion;
    for (int c = 0; c < int(motion.frames.cols()); ++c) m_names.push_back(motion.column_name(c));
    if (Status shown = m_plot.set(frame_image_picture(motion.frames), int(motion.frames.cols()), motion.frame_count());
        !shown)
        m_problem = shown.error().message;
}

std::optional<int> FrameImagePanel::gui(int frame) {
    if (m_doc == nullptr) {
        ImGui::TextDisabled("No motion loaded.");
        return std::nullopt;
    }
    if (!m_problem.empty()) ImGui::TextWrapped("%s", m_problem.c_str());
    ImGui::TextDisabled("%d frames (rows) x %d channels (columns), each channel on its own range", m_doc->frame_count(),
                        int(m_names.size()));
    const ImagePlotInput input = m_plot.draw(remaining_space(), frame);
    if (!input.hovered) return std::nullopt;
    const PlotCell cell = *input.hovered;
    ImGui::BeginTooltip();
    ImGui::Text("%s", m_names[size_t(cell.column)].c_str());
    ImGui::Text("frame %d   value %.3f", cell.row, m_doc->motion.frames(cell.row, cell.column));
    ImGui::EndTooltip();
    if (input.pressed) return cell.row;
    return std::nullopt;
}

Picture FrameImagePanel::export_picture() const {
    if (m_doc == nullptr) return {};
    return frame_image_picture(m_doc->motion.frames, 8, 1);
}

}  // namespace motex::app
