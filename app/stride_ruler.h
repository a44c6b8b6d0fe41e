#pragma once
// The timeline's frame ruler: the current clip's strides as alternating bands between the
// stride marks, the marks themselves (the selected one highlighted), the trimmed-away frames
// darkened and the current frame. Click seeks; press on a mark selects it and dragging moves
// it (one undo step per drag, through the editor).
#include <string>

#include "app/model/editor.h"
#include "app/playback.h"

namespace motex::app {

class StrideRuler {
public:
    // Draws the ruler `height` logical units tall across the window's remaining width.
    void gui(Playback& playback, Editor& editor, float height);

    // Frame of the selected mark, -1 when none.
    int selected() const { return m_selected; }
    void select(int frame) { m_selected = frame; }
    // Why the last edit made here failed ("" when it worked), for the status line.
    const std::string& problem() const { return m_problem; }

private:
    void drag_to(int frame, Editor& editor);

    int m_selected = -1;
    int m_drag_id = 0;  // non-zero while a mark is dragged
    std::string m_problem;
};

}  // namespace motex::app
