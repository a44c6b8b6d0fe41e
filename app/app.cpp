#include "app/app.h"

#include <imgui.h>

namespace motex::app {

void App::set_document(Document doc, bool play) {
    m_document = std::make_unique<Document>(std::move(doc));
    m_playback.reset(m_document->frame_count(), m_document->motion.fps, play);
    m_viewport.reset_camera(*m_document);
    m_viewport.follow(*m_document, 0);
}

Status App::open(const std::string& path, bool play) {
    Result<Document> doc = load_document(path);
    if (!doc) {
        report_error(doc.error());
        return doc.error();
    }
    set_document(std::move(*doc), play);
    return Ok{};
}

void App::report_error(const Error& error) {
    m_error_popup.show("Could not open the motion", error.to_string());
    if (!m_document) m_note = "No motion loaded: " + error.to_string();
}

void App::update(double seconds) {
    const ImGuiIO& io = ImGui::GetIO();
    // A modal popup owns the keyboard: Space must not start playback behind it.
    if (!m_error_popup.is_pending()) m_timeline.handle_shortcuts(io, m_playback);
    m_viewport.handle_input(io, document(), m_playback.frame());
    m_playback.update(seconds);
    if (m_document) m_viewport.follow(*m_document, m_playback.frame());
}

void App::display(const Layout& layout) { m_viewport.display(m_renderer, layout, document(), m_playback.frame()); }

void App::gui(const Layout& layout) {
    m_viewport.gui(layout);
    m_timeline.gui(layout, m_playback, document(), m_note);
    m_error_popup.gui();
}

}  // namespace motex::app
