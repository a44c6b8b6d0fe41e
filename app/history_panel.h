#pragma once
// Undo and redo: the shortcuts (Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y; Ctrl+H shows the history)
// and the "Undo history" window listing the editor's commands, where a click goes back (or
// forward) to that point.
#include "app/model/editor.h"

struct ImGuiIO;

namespace motex::app {

class HistoryPanel {
public:
    // Keyboard shortcuts, unless an ImGui text field has the keyboard.
    void handle_shortcuts(const ImGuiIO& io, Editor& editor);
    void toggle() { m_visible = !m_visible; }
    bool visible() const { return m_visible; }
    void gui(Editor& editor);

private:
    bool m_visible = false;
};

}  // namespace motex::app
