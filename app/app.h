#pragma once
// The app: one document, the playback state and the panels, driven each frame by
// update (engine) -> display (render) -> gui (ImGui), STYLE.md rule 13. It knows nothing
// of GLFW; the runners (interactive.cpp, headless.cpp) own the window and the frame loop.
#include <memory>
#include <optional>
#include <string>

#include "app/document.h"
#include "app/error_popup.h"
#include "app/layout.h"
#include "app/playback.h"
#include "app/timeline_panel.h"
#include "app/viewport_panel.h"
#include "core/error.h"
#include "render/scene_renderer.h"

namespace motex::app {

class App {
public:
    explicit App(render::SceneRenderer renderer) : m_renderer(std::move(renderer)) {}

    // Makes `doc` the open document and frames it; starts playing when `play`.
    void set_document(Document doc, bool play);
    // Loads `path`. On failure the error popup shows why and the current document stays.
    Status open(const std::string& path, bool play);
    // Shows `error` in the popup (e.g. the default file was missing at start-up).
    void report_error(const Error& error);

    const Document* document() const { return m_document ? m_document.get() : nullptr; }
    Playback& playback() { return m_playback; }

    // Engine step: input that ImGui did not take, then playback by `seconds` of wall time.
    // Call after ImGui's new frame has begun.
    void update(double seconds);
    // Draws the 3D view into the bound framebuffer.
    void display(const Layout& layout);
    // Builds this frame's ImGui windows.
    void gui(const Layout& layout);

    // GL errors of the last display() (empty when clean).
    const std::string& gl_errors() const { return m_renderer.gl_errors(); }

private:
    render::SceneRenderer m_renderer;
    std::unique_ptr<Document> m_document;  // heap: its PoseTrack is large and it is swapped whole
    Playback m_playback;
    ViewportPanel m_viewport;
    TimelinePanel m_timeline;
    ErrorPopup m_error_popup;
    std::string m_note = "No motion loaded.";
};

}  // namespace motex::app
