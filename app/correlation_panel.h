#pragma once
// The correlation tab (paper Sec. 4): Pearson rho of every pair of texture channels of the
// shown clip as a heatmap (cool-warm for rho, viridis for |rho|), ticks and names per joint
// on the axes, hover showing both channel names and rho.
#include <string>
#include <vector>

#include "app/document.h"
#include "app/image_plot.h"
#include "core/eigen.h"

namespace motex::app {

// Consecutive channels of one joint: the axis groups.
struct JointGroup {
    int first = 0;
    int count = 0;
    std::string joint;
};

class CorrelationPanel {
public:
    // Recomputes rho for `doc` (null: nothing shown). Call when the document changes.
    void set_document(const Document* doc);
    void gui();
    // The heatmap at 8 pixels per cell, as shown (rho or |rho|), for Export PNG.
    Picture export_picture() const;
    const ImagePlot& plot() const { return m_plot; }
    bool absolute() const { return m_absolute; }

private:
    void show_picture();
    void axis_labels(const PlotRect& plot, float label_width);

    Eigen::MatrixXd m_rho;
    std::vector<std::string> m_names;
    std::vector<JointGroup> m_groups;
    bool m_absolute = false;
    ImagePlot m_plot;
    std::string m_problem;
};

}  // namespace motex::app
