#include <cstdio>

#include "app/app.h"
#include "app/model/autosave.h"
#include "app/platform_window.h"
#include "app/runners.h"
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

}  // namespace

int run_interactive(const AppOptions& options) {
    Result<std::unique_ptr<PlatformWindow>> window = PlatformWindow::create({options.width, options.height, true, "motex"});
    if (!window) {
        std::fprintf(stderr, "motex: error: %s\n", window.error().message.c_str());
        return 1;
    }
    Result<render::SceneRenderer> renderer = render::SceneRenderer::create();
    if (!renderer) {
        std::fprintf(stderr, "motex: error: %s\n", renderer.error().to_string().c_str());
        return 1;
    }
    App app(std::move(*renderer));
    app.allow_live_preview(true);
    // A missing or broken file is shown in the window, not fatal: the user can open another.
    if (app.open(motion_path(options), true)) app.editor().start_clean();
    Autosave autosave(default_autosave_path(), options.autosave_interval);
    check_for_recovery(app, autosave, options.recover);

    const glm::vec3 clear(0.12f, 0.125f, 0.133f);
    double last = (*window)->time_seconds();
    std::string reported_gl_errors, title;
    while (!(*window)->should_close()) {
        (*window)->poll_events();
        const double now = (*window)->time_seconds();
        const Layout layout = (*window)->begin_gui_frame();
        app.update(now - last);
        last = now;
        render::begin_window_frame(layout.viewport.width, layout.viewport.y + layout.viewport.height, clear);
        app.display(layout);
        app.gui(layout);
        (*window)->render_gui();
        (*window)->swap_buffers();
        if (const std::string wanted = app.window_title(); wanted != title) (*window)->set_title(title = wanted);
        // Not while the recovery question is open: writing now would overwrite what it offers.
        if (!app.recovery_pending()) {
            const Editor& editor = app.editor();
            if (Status saved = autosave.update(editor.state(), editor.revision(), editor.is_clean(), editor.project_path(), now);
                !saved)
                std::fprintf(stderr, "motex: warning: autosave failed: %s\n", saved.error().to_string().c_str());
        }
        // Report each distinct GL error once instead of flooding the terminal every frame.
        if (!app.gl_errors().empty() && app.gl_errors() != reported_gl_errors) {
            reported_gl_errors = app.gl_errors();
            std::fprintf(stderr, "motex: warning: %s\n", reported_gl_errors.c_str());
        }
    }
    // A clean exit. The popup's Discard already removed an offered autosave; one the user never
    // answered (window closed) stays for the next start.
    autosave.remove_own();
    return 0;
}

}  // namespace motex::app
