#include "app/app.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>

namespace motex::app {

bool is_project_path(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

Status App::open(const std::string& path, bool play) {
    const bool project = is_project_path(path);
    Status opened = project ? m_editor.open_project(path) : m_editor.open_clip(path);
    if (!opened) {
        report_error(project ? "Could not open the project" : "Could not open the motion", opened.error());
        return opened;
    }
    sync_document(play);
    return Ok{};
}

void App::report_error(const std::string& title, const Error& error) {
    const std::string text = error.file.empty() ? error.message : error.to_string();
    m_error_popup.show(title, text);
    if (!m_document) m_note = "No motion loaded: " + text;
}

void App::offer_recovery(ProjectFile autosave, std::string autosave_path) {
    m_recovery.offer(std::move(autosave), std::move(autosave_path));
}

std::string App::window_title() const {
    std::string title = "motex";
    if (const ClipState* clip = m_editor.state().current_clip())
        title += " - " + std::filesystem::path(clip->path).filename().string();
    if (!m_editor.project_path().empty())
        title += " [" + std::filesystem::path(m_editor.project_path()).filename().string() + "]";
    if (!m_editor.is_clean()) title += " *";
    return title;
}

void App::sync_document(bool play) {
    const ShownClip wanted{m_editor.current_motion(), m_editor.state().in_place};
    if (wanted == m_shown) return;
    const bool same_clip = wanted.motion == m_shown.motion;
    m_shown = wanted;
    if (!wanted.motion) {
        m_document.reset();
        m_plots.set_document(nullptr);
        m_viewport.set_documents(nullptr, preview());
        m_playback.reset(0, 30.0, false);
        return;
    }
    Result<Motion> motion = m_editor.display_motion();
    Result<Document> doc = motion ? make_document(m_editor.state().current_clip()->path, std::move(*motion))
                                  : Result<Document>(motion.error());
    if (!doc) {
        report_error("Could not show the motion", doc.error());
        return;
    }
    const int frame = m_playback.frame();
    const bool playing = m_playback.playing();
    m_document = std::make_unique<Document>(std::move(*doc));
    m_plots.set_document(m_document.get());
    m_viewport.set_documents(document(), preview());
    m_playback.reset(m_document->frame_count(), m_document->motion.fps, same_clip ? playing : play);
    if (same_clip) {
        m_playback.seek(frame);
    } else {
        m_viewport.reset_camera(*m_document);
    }
    m_viewport.follow(*m_document, m_playback.frame());
    fit_playback();
}

void App::update(double seconds) {
    const ImGuiIO& io = ImGui::GetIO();
    // A modal popup owns the keyboard: Space must not start playback behind it.
    if (!modal_open()) {
        m_timeline.handle_shortcuts(io, m_playback, m_editor);
        m_history.handle_shortcuts(io, m_editor);
        run_menu_choice(m_menu.handle_shortcuts(io));
    }
    sync_document(false);
    m_viewport.handle_input(io, document(), m_playback.frame());
    if (std::optional<SynthesisOutcome> outcome = m_job.take_result()) adopt_synthesis(std::move(*outcome));
    const bool stale =
        m_editor.revision() != m_requested_revision || m_editor.current_motion().get() != m_requested_clip;
    if (m_live_allowed && m_synthesis_status.live && m_document && stale) (void)request_synthesis();
    update_synthesis_progress();
    m_plots.update(m_editor, !m_live_allowed);  // headless runs wait: their pictures must be complete
    m_playback.update(seconds);
    if (m_document) m_viewport.follow(*m_document, m_playback.frame());
}

void App::cancel_synthesis() {
    m_job.cancel();
    m_synthesis_status.cancel_requested = false;
    m_synthesis_status.message = "synthesis cancelled";
}

void App::update_synthesis_progress() {
    if (m_synthesis_status.cancel_requested) cancel_synthesis();
    m_synthesis_status.running = m_job.busy();
    m_synthesis_status.progress = m_job.progress();
    m_synthesis_status.running_seconds = m_job.running_seconds();
}

Status App::request_synthesis() {
    m_requested_revision = m_editor.revision();
    m_requested_clip = m_editor.current_motion().get();
    Result<SynthesisRequest> request = m_editor.synthesis_request();
    if (!request) {
        m_synthesis_status.message = request.error().message;
        return request.error();
    }
    m_job.submit(std::move(*request));
    m_synthesis_status.running = true;
    return Ok{};
}

void App::adopt_synthesis(SynthesisOutcome outcome) {
    if (!outcome.result) {
        m_synthesis_status.message = "synthesis failed: " + outcome.result.error().message;
        return;
    }
    SynthesisResult& result = *outcome.result;
    Result<Document> doc = make_document("synthesized", std::move(result.motion));
    if (!doc) {
        m_synthesis_status.message = doc.error().message;
        return;
    }
    m_preview = std::make_unique<Document>(std::move(*doc));
    m_viewport.set_documents(document(), preview());
    const ClipState* clip = m_editor.state().current_clip();
    const int input_frames = clip ? clip->trim_end(m_editor.current_frame_count()) - clip->trim_first + 1 : 0;
    m_plots.set_preview(m_preview.get(), std::make_shared<const MethodOutput>(std::move(result.output)), input_frames,
                        ++m_preview_generation);
    m_synthesis_status.message = std::to_string(m_preview->frame_count()) + " frames by " +
                                 method_name(m_editor.state().synthesis.method) + " in " +
                                 std::to_string(static_cast<int>(outcome.seconds * 1000.0 + 0.5)) + " ms";
    fit_playback();
}

Status App::synthesize_now() {
    if (Status requested = request_synthesis(); !requested) return requested;
    SynthesisOutcome outcome = m_job.wait();
    const bool ok = outcome.result.ok();
    Error error = ok ? Error{} : outcome.result.error();
    adopt_synthesis(std::move(outcome));
    m_synthesis_status.running = false;
    if (!ok) return error;
    return Ok{};
}

void App::fit_playback() {
    if (!m_document) return;
    const int frames = std::max(m_document->frame_count(), m_preview ? m_preview->frame_count() : 0);
    if (frames == m_playback.frame_count()) return;
    const int frame = m_playback.frame();
    m_playback.reset(frames, m_document->motion.fps, m_playback.playing());
    m_playback.seek(frame);
}

Layout App::view_layout(const Layout& layout) const {
    if (m_solo != PanelId::Viewport)
        return without_right_strip(layout, !m_show_plots || m_plots.collapsed() ? 0.0f : m_plots.width(layout));
    Layout whole = layout;
    whole.viewport.height += whole.viewport.y;
    whole.viewport.y = 0;
    return whole;
}

void App::display(const Layout& layout) {
    if (m_solo && *m_solo != PanelId::Viewport) return;
    const ClipState* clip = m_editor.state().current_clip();
    m_viewport.display(m_renderer, view_layout(layout), document(), preview(), m_playback.frame(),
                       clip != nullptr ? std::span<const int>(clip->marks) : std::span<const int>());
}

Status App::set_view(const std::string& name, bool shown) {
    const OverlaySwitch* overlay = find_overlay_switch(name);
    if (overlay == nullptr) return make_error("", "expected " + overlay_switch_choices() + ", got \"" + name + "\"");
    m_viewport.overlay_options().*overlay->shown = shown;
    return Ok{};
}

void App::gui(const Layout& layout) {
    if (m_solo) {
        if (*m_solo != PanelId::Viewport)
            if (std::optional<int> seek = m_plots.gui_solo(*m_solo, layout, m_editor, preview(), m_playback.frame()))
                m_playback.seek(*seek);
        m_error_popup.gui();
        return;
    }
    if (m_show_plots)
        if (std::optional<int> seek = m_plots.gui(layout, m_editor, preview(), m_playback.frame()))
            m_playback.seek(*seek);
    m_viewport.gui(without_right_strip(layout, m_show_plots ? m_plots.width(layout) : 0.0f));
    m_timeline.gui(layout, m_playback, m_editor, document(), m_note);
    if (m_timeline.history_requested()) m_history.toggle();
    m_history.gui(m_editor);
    if (m_show_synthesis && m_synthesis_panel.gui(m_editor, m_synthesis_status, layout.width))
        (void)request_synthesis();
    files_gui();
    // The modals come last: ImGui 1.86 asserts when a plain window begins after a modal in
    // the frame the modal opens (ocornut/imgui#4920).
    if (Status recovered = m_recovery.gui(m_editor); !recovered)
        report_error("Could not recover the autosave", recovered.error());
    m_error_popup.gui();
}

}  // namespace motex::app
