#include "app/provenance_panel.h"

#include <imgui.h>

#include "core/plot/provenance.h"

namespace motex::app {

void ProvenancePanel::set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output,
                                  int input_frames) {
    m_plot.clear();
    m_names.clear();
    m_problem.clear();
    m_output = std::move(output);
    m_input_frames = input_frames;
    if (preview == nullptr || !m_output) return;
    const Provenance& p = m_output->provenance;
    const Skeleton& skeleton = preview->motion.skeleton;
    for (const TextureColumn& column : texture_columns(skeleton, root_motion_joint(preview->motion)))
        m_names.push_back(texture_column_name(skeleton, column));
    if (int(m_names.size()) != int(p.clip.cols())) {
        m_problem = "the provenance has " + std::to_string(p.clip.cols()) + " columns, the texture " +
                    std::to_string(m_names.size());
        return;
    }
    if (Status shown = m_plot.set(provenance_picture(p, input_frames), int(p.clip.cols()), int(p.clip.rows())); !shown)
        m_problem = shown.error().message;
}

std::optional<int> ProvenancePanel::gui(int frame) {
    if (!m_output) {
        ImGui::TextDisabled("Synthesize to see where each sample of the new walk came from.");
        return std::nullopt;
    }
    if (!m_problem.empty()) {
        ImGui::TextWrapped("%s", m_problem.c_str());
        return std::nullopt;
    }
    ImGui::TextDisabled("hue = source frame, grey = made (blended or PCA); %d seams ticked at the left",
                        int(m_output->seams.size()));
    const ImagePlotInput input = m_plot.draw(remaining_space(), frame, m_output->seams);
    if (!input.hovered) return std::nullopt;
    const PlotCell cell = *input.hovered;
    const int clip = m_output->provenance.clip(cell.row, cell.column);
    const int source = m_output->provenance.frame(cell.row, cell.column);
    ImGui::BeginTooltip();
    ImGui::Text("%s, output frame %d", m_names[size_t(cell.column)].c_str(), cell.row);
    if (clip < 0 || source < 0)
        ImGui::TextUnformatted("made here (blended or PCA), not copied");
    else
        ImGui::Text("copied from clip %d, frame %d", clip, source);
    ImGui::EndTooltip();
    if (input.pressed) return cell.row;
    return std::nullopt;
}

Picture ProvenancePanel::export_picture() const {
    if (!m_output) return {};
    return provenance_picture(m_output->provenance, m_input_frames, 8, 1);
}

}  // namespace motex::app
