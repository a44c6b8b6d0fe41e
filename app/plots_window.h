#pragma once
// The plots: one window docked at the right of the 3D view, below the menu bar and above the
// timeline (View > Plots shows and hides it), with a tab
// per plot (frame image, provenance, correlation, curves, metrics, PCA), collapsible from its
// title bar. `motex --panel NAME` draws one of them alone over the whole window. Each plot
// exports to PNG (atomically, core/io/png.h).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/correlation_panel.h"
#include "app/curves_panel.h"
#include "app/document.h"
#include "app/frame_image_panel.h"
#include "app/layout.h"
#include "app/metrics_panel.h"
#include "app/model/editor.h"
#include "app/panel_id.h"
#include "app/pca_panel.h"
#include "app/provenance_panel.h"

namespace motex::app {

struct PlotSize {
    int width = 0, height = 0;  // pixels
};

class PlotsWindow {
public:
    // The shown clip changed (null: none). Rebuilds the plots of it; needs the GL context.
    void set_document(const Document* doc);
    // A new synthesized preview (`generation` counts them) and the method's output; the
    // input it came from was `input_frames` long.
    void set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output, int input_frames,
                     unsigned long long generation);
    // Per frame: keeps the metrics and the PCA model current (`wait`: finish the metrics now).
    void update(const Editor& editor, bool wait);

    // Logical width the window covers at the right edge of `layout`.
    float width(const Layout& layout) const;
    bool collapsed() const { return m_collapsed; }
    // Draws the docked window; returns a frame to seek to (a click on a plot).
    std::optional<int> gui(const Layout& layout, Editor& editor, const Document* preview, int frame);
    // Draws only `panel` over the whole window.
    std::optional<int> gui_solo(PanelId panel, const Layout& layout, Editor& editor, const Document* preview,
                                int frame);

    // The panel's plot as a picture (what Export PNG writes); fails for a panel without one
    // or with nothing to plot yet.
    Result<Picture> export_picture(PanelId panel, const Document* preview, int frame) const;
    // Writes export_picture to `path` (atomically) and returns its size.
    Result<PlotSize> export_png(PanelId panel, const std::string& path, const Document* preview, int frame) const;
    // Where the panel's plot was last drawn, "plot X,Y WxH, C columns x R rows" in window
    // pixels (empty for a panel without a picture plot).
    std::string geometry(PanelId panel) const;

private:
    std::optional<int> panel_gui(PanelId panel, Editor& editor, const Document* preview, int frame);
    void export_controls(PanelId panel, const Document* preview, int frame);

    FrameImagePanel m_frame_image;
    ProvenancePanel m_provenance;
    CorrelationPanel m_correlation;
    CurvesPanel m_curves;
    MetricsPanel m_metrics;
    PcaPanel m_pca;
    std::string m_clip_stem = "motex";  // names the exported files
    char m_export_folder[1024] = ".";
    std::string m_export_message;
    bool m_collapsed = false;
    // Drawn in the last frame: only a tab on screen keeps its engine work (metrics, PCA) current.
    bool m_metrics_shown = false;
    bool m_pca_shown = false;
};

}  // namespace motex::app
