#pragma once
// The frame image tab (paper Fig. 1): rows = frames, columns = channels of the shown clip,
// each channel normalized to its own range on the sequential map, a line at the current
// frame; hovering names the channel, frame and value; clicking or dragging seeks there.
#include <optional>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/image_plot.h"

namespace motex::app {

class FrameImagePanel {
public:
    // Rebuilds the picture for `doc` (null: nothing shown). Call when the document changes.
    void set_document(const Document* doc);
    // Returns the frame to seek to when the user clicked or dragged on the plot.
    std::optional<int> gui(int frame);
    // The frame image at 8 x 1 pixels per cell (channels x frames), for Export PNG.
    Picture export_picture() const;
    const ImagePlot& plot() const { return m_plot; }

private:
    const Document* m_doc = nullptr;
    std::vector<std::string> m_names;  // "Hips.Xposition", per frame-image column
    ImagePlot m_plot;
    std::string m_problem;
};

}  // namespace motex::app
