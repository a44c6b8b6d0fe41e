#include "app/plots_window.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/io/png.h"

namespace motex::app {

namespace {

constexpr PanelId kTabs[] = {PanelId::FrameImage, PanelId::Provenance, PanelId::Correlation,
                             PanelId::Curves,     PanelId::Metrics,    PanelId::Pca};
constexpr const char* kTitles[] = {"Frame image", "Provenance", "Correlation", "Curves", "Metrics", "PCA", "Viewport"};

bool has_picture(PanelId panel) {
    return panel == PanelId::FrameImage || panel == PanelId::Provenance || panel == PanelId::Correlation ||
           panel == PanelId::Curves;
}

std::string rect_text(const PlotRect& r, int columns, int rows) {
    char text[160];
    std::snprintf(text, sizeof text, "plot %.1f,%.1f %.1fx%.1f, %d columns x %d rows", r.x, r.y, r.width, r.height,
                  columns, rows);
    return text;
}

}  // namespace

void PlotsWindow::set_document(const Document* doc) {
    m_frame_image.set_document(doc);
    m_correlation.set_document(doc);
    m_curves.set_document(doc);
    m_clip_stem = doc ? std::filesystem::path(doc->path).stem().string() : "motex";
}

void PlotsWindow::set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output, int input_frames,
                              unsigned long long generation) {
    m_provenance.set_preview(preview, output, input_frames);
    m_metrics.set_preview(preview, std::move(output), generation);
}

void PlotsWindow::update(const Editor& editor, bool wait) {
    if (m_metrics_shown) m_metrics.update(editor, wait);
    if (m_pca_shown) m_pca.update(editor);
}

float PlotsWindow::width(const Layout& layout) const {
    return std::clamp(layout.width * 0.42f, std::min(360.0f, layout.width), std::max(620.0f, layout.width * 0.3f));
}

std::optional<int> PlotsWindow::gui(const Layout& layout, Editor& editor, const Document* preview, int frame) {
    const float w = width(layout);
    const float top = ImGui::GetFrameHeight();  // below the main menu bar
    ImGui::SetNextWindowPos(ImVec2(layout.width - w, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, std::max(1.0f, layout.height - layout.timeline_height - top)), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
    m_metrics_shown = m_pca_shown = false;
    const bool open = ImGui::Begin("Plots", nullptr, flags);
    m_collapsed = ImGui::IsWindowCollapsed();
    std::optional<int> seek;
    if (open && ImGui::BeginTabBar("##plots")) {
        for (const PanelId panel : kTabs)
            if (ImGui::BeginTabItem(kTitles[static_cast<int>(panel)])) {
                if (has_picture(panel)) export_controls(panel, preview, frame);
                seek = panel_gui(panel, editor, preview, frame);
                ImGui::EndTabItem();
            }
        ImGui::EndTabBar();
    }
    ImGui::End();
    return seek;
}

std::optional<int> PlotsWindow::gui_solo(PanelId panel, const Layout& layout, Editor& editor, const Document* preview,
                                         int frame) {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(layout.width, layout.height), ImGuiCond_Always);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
    std::optional<int> seek;
    m_metrics_shown = m_pca_shown = false;
    if (ImGui::Begin(kTitles[static_cast<int>(panel)], nullptr, flags)) seek = panel_gui(panel, editor, preview, frame);
    ImGui::End();
    return seek;
}

std::optional<int> PlotsWindow::panel_gui(PanelId panel, Editor& editor, const Document* preview, int frame) {
    m_metrics_shown = m_metrics_shown || panel == PanelId::Metrics;
    m_pca_shown = m_pca_shown || panel == PanelId::Pca;
    switch (panel) {
        case PanelId::FrameImage:
            return m_frame_image.gui(frame);
        case PanelId::Provenance:
            return m_provenance.gui(frame);
        case PanelId::Correlation:
            m_correlation.gui();
            break;
        case PanelId::Curves:
            return m_curves.gui(preview, frame);
        case PanelId::Metrics:
            m_metrics.gui();
            break;
        case PanelId::Pca:
            m_pca.gui(editor);
            break;
        case PanelId::Viewport:
            break;
    }
    return std::nullopt;
}

void PlotsWindow::export_controls(PanelId panel, const Document* preview, int frame) {
    const std::string file = m_clip_stem + "-" + panel_name(panel) + ".png";
    if (ImGui::Button("Export PNG")) {
        const std::string path = (std::filesystem::path(m_export_folder) / file).string();
        const Result<PlotSize> written = export_png(panel, path, preview, frame);
        m_export_message = written ? "wrote " + path + " (" + std::to_string(written->width) + "x" +
                                         std::to_string(written->height) + ")"
                                   : written.error().message;
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.4f));
    ImGui::InputText("folder", m_export_folder, sizeof m_export_folder);
    if (!m_export_message.empty()) ImGui::TextDisabled("%s", m_export_message.c_str());
}

Result<Picture> PlotsWindow::export_picture(PanelId panel, const Document* preview, int frame) const {
    Picture picture;
    switch (panel) {
        case PanelId::FrameImage:
            picture = m_frame_image.export_picture();
            break;
        case PanelId::Provenance:
            picture = m_provenance.export_picture();
            break;
        case PanelId::Correlation:
            picture = m_correlation.export_picture();
            break;
        case PanelId::Curves:
            picture = m_curves.export_picture(preview, frame);
            break;
        default:
            return make_error(
                "", std::string("expected a panel with a plot (frame-image, provenance, correlation, curves), got ") +
                        panel_name(panel));
    }
    if (picture.width == 0 || picture.height == 0)
        return make_error("", std::string("expected something to plot in ") + panel_name(panel) +
                                  (panel == PanelId::Provenance ? ": synthesize first" : ": open a motion first"));
    return picture;
}

Result<PlotSize> PlotsWindow::export_png(PanelId panel, const std::string& path, const Document* preview,
                                         int frame) const {
    Result<Picture> picture = export_picture(panel, preview, frame);
    if (!picture) return picture.error();
    if (Status written = write_png(path, picture->rgba, picture->width, picture->height); !written)
        return written.error();
    return PlotSize{picture->width, picture->height};
}

std::string PlotsWindow::geometry(PanelId panel) const {
    switch (panel) {
        case PanelId::FrameImage:
            return rect_text(m_frame_image.plot().rect(), m_frame_image.plot().columns(), m_frame_image.plot().rows());
        case PanelId::Provenance:
            return rect_text(m_provenance.plot().rect(), m_provenance.plot().columns(), m_provenance.plot().rows());
        case PanelId::Correlation:
            return rect_text(m_correlation.plot().rect(), m_correlation.plot().columns(), m_correlation.plot().rows());
        case PanelId::Curves:
            return rect_text(m_curves.rect(), int(m_curves.selected().size()), 0);
        default:
            return "";
    }
}

}  // namespace motex::app
