#include "app/correlation_panel.h"

#include <imgui.h>

#include <algorithm>

#include "core/analysis/correlation.h"
#include "core/texture.h"

namespace motex::app {

namespace {

std::vector<JointGroup> joint_groups(const Skeleton& skeleton, const std::vector<TextureColumn>& columns) {
    std::vector<JointGroup> groups;
    for (int c = 0; c < int(columns.size()); ++c) {
        const int joint = columns[size_t(c)].joint;
        if (groups.empty() || groups.back().joint != skeleton.joints[size_t(joint)].name)
            groups.push_back({c, 0, skeleton.joints[size_t(joint)].name});
        ++groups.back().count;
    }
    return groups;
}

}  // namespace

void CorrelationPanel::set_document(const Document* doc) {
    m_rho.resize(0, 0);
    m_names.clear();
    m_groups.clear();
    m_plot.clear();
    if (doc == nullptr) return;
    const Texture texture = make_texture(doc->motion);
    m_rho = pearson_correlation(texture.values);
    for (const TextureColumn& column : texture.columns)
        m_names.push_back(texture_column_name(doc->motion.skeleton, column));
    m_groups = joint_groups(doc->motion.skeleton, texture.columns);
    show_picture();
}

void CorrelationPanel::show_picture() {
    m_problem.clear();
    if (Status shown = m_plot.set(correlation_picture(m_rho, m_absolute), int(m_rho.cols()), int(m_rho.rows())); !shown)
        m_problem = shown.error().message;
}

void CorrelationPanel::axis_labels(const PlotRect& plot, float label_width) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 window = ImGui::GetMainViewport()->Pos;
    const float x0 = window.x + plot.x, y0 = window.y + plot.y;
    const float cell = plot.height / float(std::max<Eigen::Index>(1, m_rho.rows()));
    const float font = ImGui::GetFontSize();
    const ImU32 tick = IM_COL32(200, 200, 200, 255), text = IM_COL32(210, 210, 210, 255);
    float last_label_end = -1e9f;
    for (const JointGroup& g : m_groups) {
        const float start = float(g.first) * cell;
        draw->AddLine(ImVec2(x0 - 5.0f, y0 + start), ImVec2(x0, y0 + start), tick);  // left axis
        draw->AddLine(ImVec2(x0 + start, y0 - 5.0f), ImVec2(x0 + start, y0), tick);  // top axis
        // A name where it fits: centred on its group, skipped when it would overlap the last.
        const float centre = y0 + start + 0.5f * float(g.count) * cell;
        if (centre - 0.5f * font < last_label_end) continue;
        std::string name = g.joint;
        while (!name.empty() && ImGui::CalcTextSize(name.c_str()).x > label_width - 8.0f) name.pop_back();
        draw->AddText(ImVec2(x0 - 8.0f - ImGui::CalcTextSize(name.c_str()).x, centre - 0.5f * font), text,
                      name.c_str());
        last_label_end = centre + 0.5f * font;
    }
}

void CorrelationPanel::gui() {
    if (m_rho.size() == 0) {
        ImGui::TextDisabled("No motion loaded.");
        return;
    }
    if (ImGui::Checkbox("|rho|", &m_absolute)) show_picture();
    ImGui::SameLine();
    ImGui::TextDisabled(m_absolute ? "viridis: 0 dark, 1 yellow" : "blue -1, grey 0, red +1");
    if (!m_problem.empty()) ImGui::TextWrapped("%s", m_problem.c_str());
    const float label_width = std::min(110.0f, ImGui::GetContentRegionAvail().x * 0.25f);
    ImGui::Dummy(ImVec2(1.0f, 6.0f));
    const ImVec2 space = remaining_space();
    const float side = std::max(1.0f, std::min(space.x - label_width, space.y));
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + label_width);
    const ImagePlotInput input = m_plot.draw(ImVec2(side, side));
    axis_labels(m_plot.rect(), label_width);
    if (!input.hovered) return;
    const PlotCell cell = *input.hovered;
    ImGui::BeginTooltip();
    ImGui::Text("%s", m_names[size_t(cell.row)].c_str());
    ImGui::Text("%s", m_names[size_t(cell.column)].c_str());
    ImGui::Text("rho = %.3f", m_rho(cell.row, cell.column));
    ImGui::EndTooltip();
}

Picture CorrelationPanel::export_picture() const {
    if (m_rho.size() == 0) return {};
    return correlation_picture(m_rho, m_absolute, 8);
}

}  // namespace motex::app
