#pragma once
// The bottom strip: transport buttons, the frame slider, and the status line (file, frames,
// fps). Space plays/pauses, Left/Right step a frame, Home/End jump to the ends. Later
// issues add stride marks to this panel (as undoable commands).
#include <string>

#include "app/document.h"
#include "app/layout.h"
#include "app/playback.h"

struct ImGuiIO;

namespace motex::app {

class TimelinePanel {
public:
    // Keyboard shortcuts, unless an ImGui widget has the keyboard.
    void handle_shortcuts(const ImGuiIO& io, Playback& playback);
    // `note` replaces the status line when there is no document (e.g. why loading failed).
    void gui(const Layout& layout, Playback& playback, const Document* doc, const std::string& note);
};

// "07_05.bvh   343 frames   120 fps   2.85 s   38 joints   unit cm" (file name only).
std::string status_text(const Document& doc);

}  // namespace motex::app
