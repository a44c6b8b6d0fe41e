#pragma once
// The synthesis window: method and its parameters (each change an undoable editor command, so
// the live preview re-runs), the preview's status, and "new seed" / "synthesize" buttons.
#include <string>

#include "app/model/editor.h"

namespace motex::app {

struct SynthesisStatus {
    bool running = false;
    bool live = true;               // re-synthesize on every change
    std::string message;            // "1200 frames in 31 ms" or the engine's error
    double progress = 0.0;          // of the running request, 0 .. 1
    double running_seconds = 0.0;   // how long it has been running
    bool cancel_requested = false;  // set by the panel's Cancel button, cleared by the app
};

class SynthesisPanel {
public:
    // Returns true when the user asked for a run now (the Synthesize button). Starts
    // collapsed in a window narrower than 900 logical units so it does not hide the figure.
    bool gui(Editor& editor, SynthesisStatus& status, float window_width);

private:
    void progress_line(SynthesisStatus& status);
    // A slider over the practical range [lo, hi] of parameter `name`, kept inside the table's
    // range (core/synth/settings.h) so it never offers a value the engine refuses.
    void int_parameter(Editor& editor, SynthesisStatus& status, const char* label, const char* name, int lo, int hi);
    // `format` as ImGui's ("%.2f s"); a logarithmic slider for a parameter whose scale is a ratio.
    void double_parameter(Editor& editor, SynthesisStatus& status, const char* label, const char* name, double lo,
                          double hi, const char* format, bool logarithmic = false);
    int m_drag_id = 0;  // one undo step per slider drag
};

}  // namespace motex::app
