#pragma once
// The curves tab: the ticked channels of the shown clip (orange) and of the synthesized
// preview (green) over time on one shared vertical range, a line at the current frame;
// clicking or dragging on the plot seeks. Export draws the same curves with core's
// curves_picture.
#include <optional>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/image_plot.h"
#include "core/plot/curves.h"

namespace motex::app {

class CurvesPanel {
public:
    // Resets the channel list for `doc` (null: nothing shown); keeps the ticks of the same
    // skeleton. Call when the document changes.
    void set_document(const Document* doc);
    std::optional<int> gui(const Document* preview, int frame);
    // 1200 x 400 pixels, cursor at `frame`.
    Picture export_picture(const Document* preview, int frame) const;
    const PlotRect& rect() const { return m_rect; }
    const std::vector<int>& selected() const { return m_selected; }

private:
    std::vector<CurveSeries> series(const Document* preview) const;

    const Document* m_doc = nullptr;
    std::vector<std::string> m_names;
    std::vector<int> m_selected;  // frame-image columns, ascending
    PlotRect m_rect;
};

}  // namespace motex::app
