#pragma once
// The provenance tab: the synthesized preview with each sample (output frame x texture
// column) coloured by where it came from (core/plot/provenance.h), so patches and seams show;
// seams are ticked at the left edge. Hovering says which input frame a sample copies.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/image_plot.h"
#include "core/synth/method_output.h"

namespace motex::app {

class ProvenancePanel {
public:
    // The new preview and what the method said about it (both null: none yet); `input_frames`
    // is the length of the clip it was synthesized from (for the colour scale).
    void set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output, int input_frames);
    // Returns the frame to seek to when the user clicked or dragged on the plot.
    std::optional<int> gui(int frame);
    Picture export_picture() const;  // 8 x 1 pixels per sample
    const ImagePlot& plot() const { return m_plot; }

private:
    std::shared_ptr<const MethodOutput> m_output;
    std::vector<std::string> m_names;  // texture column names
    int m_input_frames = 0;
    ImagePlot m_plot;
    std::string m_problem;
};

}  // namespace motex::app
