#include "app/image_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace motex::app {

namespace {

// Every k-th row of `picture`, so that at most `max_rows` are left.
Picture thin_rows(const Picture& picture, int max_rows) {
    const int step = (picture.height + max_rows - 1) / max_rows;
    Picture thinned;
    thinned.width = picture.width;
    thinned.height = (picture.height + step - 1) / step;
    thinned.rgba.resize(std::size_t(thinned.width) * std::size_t(thinned.height) * 4);
    const std::size_t row_bytes = std::size_t(picture.width) * 4;
    for (int y = 0; y < thinned.height; ++y)
        std::memcpy(thinned.rgba.data() + std::size_t(y) * row_bytes,
                    picture.rgba.data() + std::size_t(y) * step * row_bytes, row_bytes);
    return thinned;
}

ImTextureID texture_id(const render::ImageTexture& texture) {
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture.id()));
}

}  // namespace

ImVec2 remaining_space(float reserve_below) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    return ImVec2(std::max(1.0f, avail.x), std::max(1.0f, avail.y - reserve_below));
}

Status ImagePlot::set(const Picture& picture, int columns, int rows) {
    clear();
    if (columns <= 0 || rows <= 0 || picture.width <= 0 || picture.height <= 0) return Ok{};
    const int side = render::ImageTexture::max_side();
    if (picture.width > side) return make_error("", "expected a plot at most " + std::to_string(side) + " pixels wide");
    Status uploaded = Ok{};
    if (picture.height > side) {
        const Picture thinned = thin_rows(picture, side);
        uploaded = m_texture.upload(thinned.rgba, thinned.width, thinned.height);
    } else {
        uploaded = m_texture.upload(picture.rgba, picture.width, picture.height);
    }
    if (!uploaded) return uploaded;
    m_columns = columns;
    m_rows = rows;
    return Ok{};
}

void ImagePlot::clear() {
    m_texture.clear();
    m_columns = m_rows = 0;
}

ImagePlotInput ImagePlot::draw(ImVec2 size, int cursor_row, const std::vector<int>& seam_rows) {
    ImagePlotInput input;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 window = ImGui::GetMainViewport()->Pos;
    m_rect = {origin.x - window.x, origin.y - window.y, size.x, size.y};
    ImGui::InvisibleButton("##plot", size);
    if (empty() || !m_texture.valid()) return input;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    draw->AddImage(texture_id(m_texture), origin, end);
    const float row_height = size.y / float(m_rows);
    for (const int seam : seam_rows) {
        const float y = origin.y + (float(seam) + 0.5f) * row_height;
        draw->AddLine(ImVec2(origin.x - 6.0f, y), ImVec2(origin.x, y), IM_COL32(255, 255, 255, 220), 2.0f);
    }
    if (cursor_row >= 0 && cursor_row < m_rows) {
        const float y = origin.y + (float(cursor_row) + 0.5f) * row_height;
        draw->AddLine(ImVec2(origin.x, y), ImVec2(end.x, y), IM_COL32(255, 255, 255, 255), 2.0f);
    }
    if (ImGui::IsItemHovered()) {
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        const int column = int(std::floor((mouse.x - origin.x) / size.x * float(m_columns)));
        const int row = int(std::floor((mouse.y - origin.y) / size.y * float(m_rows)));
        if (column >= 0 && column < m_columns && row >= 0 && row < m_rows) input.hovered = PlotCell{column, row};
    }
    input.pressed = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    return input;
}

}  // namespace motex::app
