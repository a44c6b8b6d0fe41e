#pragma once
// The bottom strip: transport buttons and the frame slider; the stride ruler (marks, strides
// as bands, trim); the edit buttons (add / delete / detect marks, trim, in place, undo, redo,
// history); the status line (file, frames, fps). Space plays/pauses, Left/Right step a frame,
// Home/End jump to the ends, M adds a mark at the current frame, Delete removes the selected
// mark. Every edit goes through the Editor (an undoable command).
#include <string>

#include "app/document.h"
#include "app/layout.h"
#include "app/model/editor.h"
#include "app/playback.h"
#include "app/stride_ruler.h"

struct ImGuiIO;

namespace motex::app {

class TimelinePanel {
public:
    // Keyboard shortcuts, unless an ImGui widget has the keyboard.
    void handle_shortcuts(const ImGuiIO& io, Playback& playback, Editor& editor);
    // `note` replaces the status line when there is no document (e.g. why loading failed).
    void gui(const Layout& layout, Playback& playback, Editor& editor, const Document* doc, const std::string& note);
    // True once after the History button was pressed.
    bool history_requested() { return std::exchange(m_history_requested, false); }

private:
    void add_mark_here(const Playback& playback, Editor& editor);
    void delete_selected_mark(Editor& editor);
    void edit_buttons(const Playback& playback, Editor& editor);
    void report(const Status& status);

    StrideRuler m_ruler;
    std::string m_problem;  // why the last edit failed, shown in the status line
    bool m_history_requested = false;
};

// "07_05.bvh   343 frames   120 fps   2.85 s   38 joints   unit cm" (file name only).
std::string status_text(const Document& doc);

}  // namespace motex::app
