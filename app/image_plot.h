#pragma once
// A picture plot inside an ImGui window: a grid of cells (columns x rows) drawn as a texture,
// scaled to the space given, with hover and click reported as the cell under the mouse. The
// frame image, provenance and correlation windows are built on it.
#include <imgui.h>

#include <optional>

#include "core/error.h"
#include "core/plot/pictures.h"
#include "render/image_texture.h"

namespace motex::app {

struct PlotCell {
    int column = 0;
    int row = 0;
};

struct ImagePlotInput {
    std::optional<PlotCell> hovered;  // the cell under the mouse
    bool pressed = false;             // the left button is down on the plot (click or drag)
};

// Where a plot was last drawn, in window pixels (top-left origin), for tests and exports.
struct PlotRect {
    float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};

class ImagePlot {
public:
    // Shows `picture`, a grid of `columns` x `rows` cells; rows beyond the driver's texture
    // size are thinned (every k-th row) for display only. Fails when the upload does.
    Status set(const Picture& picture, int columns, int rows);
    void clear();
    bool empty() const { return m_columns == 0 || m_rows == 0; }
    int columns() const { return m_columns; }
    int rows() const { return m_rows; }

    // Draws into a `size` region at the cursor. `cursor_row` >= 0 draws a horizontal line
    // across that row (the current frame); `seam_rows` mark rows at the left edge.
    ImagePlotInput draw(ImVec2 size, int cursor_row = -1, const std::vector<int>& seam_rows = {});
    const PlotRect& rect() const { return m_rect; }

private:
    render::ImageTexture m_texture;
    int m_columns = 0;
    int m_rows = 0;
    PlotRect m_rect;
};

// The space left in the current window below the cursor, at least 1 x 1.
ImVec2 remaining_space(float reserve_below = 0.0f);

}  // namespace motex::app
