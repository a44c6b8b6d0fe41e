#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "app/app.h"
#include "app/frame_stats.h"
#include "app/model/app_settings.h"
#include "app/model/autosave.h"
#include "app/platform_window.h"
#include "app/runners.h"
#include "core/io/atomic_file.h"
#include "core/io/text_scanner.h"
#include "render/gl_check.h"
#include "render/render_target.h"

namespace motex::app {

namespace {

// Offers (or, with --recover, takes) the autosave of a session that did not exit cleanly.
void check_for_recovery(App& app, Autosave& autosave, bool recover) {
    const std::string& autosave_path = autosave.path();
    Result<std::optional<ProjectFile>> found = find_recovery(autosave_path);
    if (!found) {
        app.report_error("Could not read the autosave", found.error());
        return;
    }
    if (!found->has_value()) return;
    if (!recover) {
        app.offer_recovery(std::move(**found), autosave_path);
        return;
    }
    if (Status recovered = app.editor().recover(**found); !recovered)
        app.report_error("Could not recover the autosave", recovered.error());
    autosave.claim();
}

// ImGui's own window layout (panel positions and sizes), kept beside the settings. ImGui's
// io.IniFilename stays null: ImGui would write the file in place, and every file we write
// goes through write_file_atomic.
class ImGuiLayoutFile {
public:
    explicit ImGuiLayoutFile(std::string path) : m_path(std::move(path)) {}
    // Before the first frame. A missing or unreadable file leaves ImGui's defaults.
    void load() const {
        std::string text;
        if (read_text_file(m_path, text, kMaxBytes)) ImGui::LoadIniSettingsFromMemory(text.data(), text.size());
    }
    // Every frame: writes when ImGui says the layout changed (it waits a few seconds after a move).
    void save_if_changed() {
        ImGuiIO& io = ImGui::GetIO();
        if (!io.WantSaveIniSettings) return;
        io.WantSaveIniSettings = false;
        save();
    }
    void save() const {
        size_t size = 0;
        const char* text = ImGui::SaveIniSettingsToMemory(&size);
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(m_path).parent_path(), ec);
        if (Status saved = write_file_atomic(m_path, std::string_view(text, size)); !saved)
            std::fprintf(stderr, "motex: warning: could not save the window layout: %s\n",
                         saved.error().to_string().c_str());
    }

private:
    static constexpr size_t kMaxBytes = size_t(1) << 20;
    std::string m_path;
};

WindowPlacement placement_of(const PlatformWindow& window) {
    WindowPlacement placement;
    window.get_placement(placement.x, placement.y, placement.width, placement.height);
    placement.has_position = true;
    return placement;
}

// --play-for: the window plays the clip and logs the time of each whole frame (the swap
// included) for a given time, then says what it measured.
class PlaybackMeasurement {
public:
    PlaybackMeasurement(App& app, double seconds, double now)
        : m_app(app), m_seconds(seconds), m_start(now), m_counts_at_start(app.viewport().render_counts()) {
        app.playback().set_playing(true);
    }
    // The frame that ran from `last` to `now`; false once the time is up.
    bool frame(double last, double now) {
        if (last > m_start) m_log.add(1000.0 * (now - last), m_app.viewport().picture_quality());
        return now - m_start < m_seconds;
    }
    void report(const PlatformWindow& window, const AppOptions& options) const {
        const WindowPlacement placement = placement_of(window);
        std::printf(
            "%d frames in the window, %dx%d (3D view %dx MSAA, ImGui, %d skeleton%s, the swap included) on %s: %s; "
            "3D view render scale %s\n",
            m_log.frames(), placement.width, placement.height, options.msaa_samples, options.skeletons,
            options.skeletons == 1 ? "" : "s", render::gl_context_summary().c_str(), m_log.summary().c_str(),
            render_counts_text(counts_since(m_counts_at_start, m_app.viewport().render_counts())).c_str());
    }

private:
    App& m_app;
    double m_seconds, m_start;
    std::map<render::RenderQuality, int> m_counts_at_start;
    FrameLog m_log;
};

}  // namespace

int run_interactive(const AppOptions& options) {
    const std::string settings_path = default_settings_path();
    Result<AppSettings> loaded_settings = load_settings(settings_path);
    AppSettings settings = loaded_settings ? *loaded_settings : AppSettings{};
    const int width = options.size_given ? options.width : settings.window.width;
    const int height = options.size_given ? options.height : settings.window.height;
    Result<std::unique_ptr<PlatformWindow>> window = PlatformWindow::create({width, height, true, "motex"});
    if (!window) {
        std::fprintf(stderr, "motex: error: %s\n", window.error().message.c_str());
        return 1;
    }
    if (settings.window.has_position && !options.size_given)
        (*window)->set_position(settings.window.x, settings.window.y);
    ImGuiLayoutFile layout_file(imgui_layout_path(settings_path));
    layout_file.load();
    Result<render::SceneRenderer> renderer = render::SceneRenderer::create();
    if (!renderer) {
        std::fprintf(stderr, "motex: error: %s\n", renderer.error().to_string().c_str());
        return 1;
    }
    App app(std::move(*renderer));
    app.allow_live_preview(true);
    app.set_skeleton_copies(options.skeletons);
    app.viewport().set_samples(options.msaa_samples);
    app.viewport().set_fixed_scale(options.render_scale);
    app.viewport().set_dynamic_resolution(true);
    // A measurement leaves the user's session alone: no recovery question, nothing saved.
    const bool measuring = options.play_for.has_value();
    app.use_settings(std::move(settings), measuring ? std::string() : settings_path);
    app.show_panels_as_remembered();
    // A bad settings file is reported and otherwise ignored: the defaults replace it at exit.
    if (!loaded_settings) app.report_error("Could not read the settings", loaded_settings.error());
    // A missing or broken file is shown in the window, not fatal: the user can open another.
    // The default clip is not a file the user chose, so it does not go into the recent list.
    const Status opened = options.file.empty() ? app.open(motion_path(options), true) : app.open_from_ui(options.file);
    if (opened) app.editor().start_clean();
    Autosave autosave(default_autosave_path(), options.autosave_interval);
    if (!measuring) check_for_recovery(app, autosave, options.recover);
    std::optional<PlaybackMeasurement> measurement;
    if (measuring) measurement.emplace(app, *options.play_for, (*window)->time_seconds());

    const glm::vec3 clear(0.12f, 0.125f, 0.133f);
    double last = (*window)->time_seconds();
    std::string reported_gl_errors, title;
    while (!(*window)->should_close() && !app.quit_requested()) {
        (*window)->poll_events();
        if (std::vector<std::string> dropped = (*window)->take_dropped_paths(); !dropped.empty())
            (void)app.open_dropped(dropped);
        const double now = (*window)->time_seconds();
        if (measurement && !measurement->frame(last, now)) break;
        const Layout layout = (*window)->begin_gui_frame();
        app.update(now - last);
        last = now;
        render::begin_window_frame(layout.viewport.width, layout.viewport.y + layout.viewport.height, clear);
        app.display(layout);
        app.gui(layout);
        (*window)->render_gui();
        (*window)->swap_buffers();
        if (!measuring) layout_file.save_if_changed();
        if (const std::string wanted = app.window_title(); wanted != title) (*window)->set_title(title = wanted);
        // Not while the recovery question is open: writing now would overwrite what it offers.
        if (!app.recovery_pending() && !measuring) {
            const Editor& editor = app.editor();
            if (Status saved =
                    autosave.update(editor.state(), editor.revision(), editor.is_clean(), editor.project_path(), now);
                !saved)
                std::fprintf(stderr, "motex: warning: autosave failed: %s\n", saved.error().to_string().c_str());
        }
        // Report each distinct GL error once instead of flooding the terminal every frame.
        const std::string& gl_errors = app.gl_errors().empty() ? app.viewport().target_error() : app.gl_errors();
        if (!gl_errors.empty() && gl_errors != reported_gl_errors) {
            reported_gl_errors = gl_errors;
            std::fprintf(stderr, "motex: warning: %s\n", reported_gl_errors.c_str());
        }
    }
    if (measurement) {
        measurement->report(**window, options);
        return 0;
    }
    // A clean exit. The popup's Discard already removed an offered autosave; one the user never
    // answered (window closed) stays for the next start.
    autosave.remove_own();
    layout_file.save();
    if (Status saved = app.save_settings_now(placement_of(**window)); !saved)
        std::fprintf(stderr, "motex: warning: could not save the settings: %s\n", saved.error().to_string().c_str());
    return 0;
}

}  // namespace motex::app
