#include "app/curves_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace motex::app {

namespace {

constexpr Rgb8 kInputColor{232, 140, 52};  // the clip's bone orange
constexpr Rgb8 kOutputColor{41, 184, 97};  // the preview's green
constexpr int kExportWidth = 1200, kExportHeight = 400;

// Each further channel a little darker, so overlaid curves of one source stay apart.
Rgb8 shade(const Rgb8& color, int index) {
    const double f = std::max(0.45, 1.0 - 0.18 * double(index));
    return {std::uint8_t(color[0] * f), std::uint8_t(color[1] * f), std::uint8_t(color[2] * f)};
}

ImU32 im_color(const Rgb8& c) { return IM_COL32(c[0], c[1], c[2], 255); }

std::vector<double> column_values(const Motion& motion, int column) {
    std::vector<double> values(size_t(motion.frame_count()));
    for (int t = 0; t < motion.frame_count(); ++t) values[size_t(t)] = motion.frames(t, column);
    return values;
}

// The first rotation of the right hip, knee and ankle when the skeleton has them: a walk's
// clearest cycles.
std::vector<int> default_channels(const Motion& motion) {
    std::vector<int> chosen;
    const std::vector<ColumnInfo> columns = motion.columns();
    for (const char* joint : {"RightUpLeg", "RightLeg", "RightFoot"})
        if (const std::optional<int> j = motion.skeleton.find(joint))
            for (int c = 0; c < int(motion.frames.cols()); ++c)
                if (columns[size_t(c)].joint == *j) {
                    chosen.push_back(c);
                    break;
                }
    if (chosen.empty() && motion.frames.cols() > 6) chosen.push_back(6);
    if (chosen.empty() && motion.frames.cols() > 0) chosen.push_back(0);
    std::sort(chosen.begin(), chosen.end());
    return chosen;
}

}  // namespace

void CurvesPanel::set_document(const Document* doc) {
    const std::vector<std::string> old_names = std::move(m_names);
    m_doc = doc;
    m_names.clear();
    if (doc == nullptr) {
        m_selected.clear();
        return;
    }
    for (int c = 0; c < int(doc->motion.frames.cols()); ++c) m_names.push_back(doc->motion.column_name(c));
    if (m_names != old_names) m_selected = default_channels(doc->motion);
}

std::vector<CurveSeries> CurvesPanel::series(const Document* preview) const {
    std::vector<CurveSeries> out;
    if (m_doc == nullptr) return out;
    const bool same_channels = preview != nullptr && preview->motion.frames.cols() == m_doc->motion.frames.cols();
    for (size_t i = 0; i < m_selected.size(); ++i) {
        out.push_back({column_values(m_doc->motion, m_selected[i]), shade(kInputColor, int(i))});
        if (same_channels) out.push_back({column_values(preview->motion, m_selected[i]), shade(kOutputColor, int(i))});
    }
    return out;
}

std::optional<int> CurvesPanel::gui(const Document* preview, int frame) {
    if (m_doc == nullptr) {
        ImGui::TextDisabled("No motion loaded.");
        return std::nullopt;
    }
    const float list_width = std::min(210.0f, ImGui::GetContentRegionAvail().x * 0.35f);
    ImGui::BeginChild("##channels", ImVec2(list_width, 0.0f), true);
    for (int c = 0; c < int(m_names.size()); ++c) {
        const auto found = std::lower_bound(m_selected.begin(), m_selected.end(), c);
        bool ticked = found != m_selected.end() && *found == c;
        if (ImGui::Checkbox(m_names[size_t(c)].c_str(), &ticked)) {
            if (ticked)
                m_selected.insert(found, c);
            else
                m_selected.erase(found);
        }
    }
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::TextColored(ImVec4(0.91f, 0.55f, 0.2f, 1.0f), "clip");
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.16f, 0.72f, 0.38f, 1.0f), preview ? "synthesized" : "synthesized (none yet)");
    const std::vector<CurveSeries> curves = series(preview);
    const ImVec2 size = remaining_space();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 window = ImGui::GetMainViewport()->Pos;
    m_rect = {origin.x - window.x, origin.y - window.y, size.x, size.y};
    ImGui::InvisibleButton("##curves", size);
    const bool hovered_plot = ImGui::IsItemHovered(), pressed = ImGui::IsItemActive();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(30, 32, 36, 255));
    size_t frames = 0;
    for (const CurveSeries& s : curves) frames = std::max(frames, s.values.size());
    const ValueRange range = curves_range(curves);
    const float x_scale = frames > 1 ? size.x / float(frames - 1) : 0.0f;
    const auto to_y = [&](double v) { return origin.y + float((range.hi - v) / (range.hi - range.lo)) * size.y; };
    // At most about two points per pixel: a long clip is thinned, not drawn frame by frame.
    const size_t step = std::max<size_t>(1, frames / std::max<size_t>(1, size_t(size.x * 2.0f)));
    std::vector<ImVec2> points;
    for (const CurveSeries& s : curves) {
        points.clear();
        for (size_t t = 0; t < s.values.size(); t += step)
            if (std::isfinite(s.values[t])) points.emplace_back(origin.x + float(t) * x_scale, to_y(s.values[t]));
        draw->AddPolyline(points.data(), int(points.size()), im_color(s.color), 0, 1.5f);
    }
    if (frames > 0) {
        const float x = origin.x + float(std::min<size_t>(size_t(std::max(frame, 0)), frames - 1)) * x_scale;
        draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y), IM_COL32(235, 235, 235, 255));
    }
    ImGui::EndGroup();
    if (frames > 0 && hovered_plot) {
        const float mouse_x = ImGui::GetIO().MousePos.x;
        const int hovered =
            std::clamp(int(std::lround((mouse_x - origin.x) / std::max(x_scale, 1e-6f))), 0, int(frames) - 1);
        ImGui::SetTooltip("frame %d   range %.2f .. %.2f", hovered, range.lo, range.hi);
        if (pressed) return hovered;
    }
    return std::nullopt;
}

Picture CurvesPanel::export_picture(const Document* preview, int frame) const {
    return curves_picture(series(preview), kExportWidth, kExportHeight, frame);
}

}  // namespace motex::app
