#pragma once
// The app: the editor (document state + undo), the document shown, the playback state and the
// panels, driven each frame by update (engine) -> display (render) -> gui (ImGui), STYLE.md
// rule 13. It knows nothing of GLFW; the runners (interactive.cpp, headless.cpp,
// script_runner.cpp) own the window and the frame loop.
#include <memory>
#include <optional>
#include <string>

#include "app/document.h"
#include "app/error_popup.h"
#include "app/history_panel.h"
#include "app/layout.h"
#include "app/model/editor.h"
#include "app/playback.h"
#include "app/recovery_popup.h"
#include "app/synthesis_panel.h"
#include "app/timeline_panel.h"
#include "app/viewport_panel.h"
#include "core/error.h"
#include "render/scene_renderer.h"

namespace motex::app {

class App {
public:
    explicit App(render::SceneRenderer renderer, Editor editor = {})
        : m_renderer(std::move(renderer)), m_editor(std::move(editor)) {}

    // Opens a motion, or a project when `path` ends in .json, through the editor. On failure
    // the error popup shows why and the current document stays.
    Status open(const std::string& path, bool play);
    // Shows `error` in the popup (e.g. the default file was missing at start-up).
    void report_error(const std::string& title, const Error& error);
    // Asks the user whether to take over `autosave` (the popup's Recover / Discard).
    void offer_recovery(ProjectFile autosave, std::string autosave_path);
    bool recovery_pending() const { return m_recovery.is_pending(); }

    Editor& editor() { return m_editor; }
    const Editor& editor() const { return m_editor; }
    const Document* document() const { return m_document ? m_document.get() : nullptr; }
    Playback& playback() { return m_playback; }
    // "motex - 07_05.bvh *" (the star while there are unsaved edits).
    std::string window_title() const;

    // Rebuilds the shown document when the editor's current clip or in-place flag changed
    // (after an open, an undo of one, a script line). Playback keeps its frame for the same clip.
    void sync_document(bool play);

    // Engine step: input that ImGui did not take, then playback by `seconds` of wall time.
    // Call after ImGui's new frame has begun.
    void update(double seconds);
    // Draws the 3D view into the bound framebuffer.
    void display(const Layout& layout);
    // Builds this frame's ImGui windows.
    void gui(const Layout& layout);

    // Live preview: when allowed (the interactive window; headless runs stay deterministic)
    // every edit re-synthesizes in the background and the result is shown beside the clip.
    void allow_live_preview(bool allowed) { m_live_allowed = allowed; }
    // Synthesizes from the current clip and settings now and waits for the result (scripts).
    Status synthesize_now();
    // The last synthesized walk, shown beside the clip (null before the first).
    const Document* preview() const { return m_preview ? m_preview.get() : nullptr; }

    // GL errors of the last display() (empty when clean).
    const std::string& gl_errors() const { return m_renderer.gl_errors(); }

private:
    struct ShownClip {
        std::shared_ptr<const Motion> motion;
        bool in_place = false;
        bool operator==(const ShownClip&) const = default;
    };
    bool modal_open() const { return m_error_popup.is_pending() || m_recovery.is_pending(); }
    Status request_synthesis();
    // Takes a finished preview run, if any: the new walk or the engine's refusal.
    void adopt_synthesis(SynthesisOutcome outcome);
    // Playback spans the longer of the clip and the preview.
    void fit_playback();

    render::SceneRenderer m_renderer;
    Editor m_editor;
    ShownClip m_shown;
    std::unique_ptr<Document> m_document;  // heap: its PoseTrack is large and it is swapped whole
    Playback m_playback;
    ViewportPanel m_viewport;
    TimelinePanel m_timeline;
    HistoryPanel m_history;
    ErrorPopup m_error_popup;
    RecoveryPopup m_recovery;
    std::string m_note = "No motion loaded.";
    SynthesisPanel m_synthesis_panel;
    SynthesisStatus m_synthesis_status;
    std::unique_ptr<Document> m_preview;
    unsigned long long m_requested_revision = ~0ull;  // editor revision of the last request
    const Motion* m_requested_clip = nullptr;
    bool m_live_allowed = false;
    SynthesisJob m_job;  // last: its worker stops before the rest goes
};

// True for a project file name (".json", e.g. walk.motex.json).
bool is_project_path(const std::string& path);

}  // namespace motex::app
