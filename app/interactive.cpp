#include <cstdio>

#include "app/app.h"
#include "app/platform_window.h"
#include "app/runners.h"
#include "render/render_target.h"

namespace motex::app {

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
    const std::string path = motion_path(options);
    // A missing or broken file is shown in the window, not fatal: the user can open another.
    if (app.open(path, true)) (*window)->set_title("motex - " + path);

    const glm::vec3 clear(0.12f, 0.125f, 0.133f);
    double last = (*window)->time_seconds();
    std::string reported_gl_errors;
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
        // Report each distinct GL error once instead of flooding the terminal every frame.
        if (!app.gl_errors().empty() && app.gl_errors() != reported_gl_errors) {
            reported_gl_errors = app.gl_errors();
            std::fprintf(stderr, "motex: warning: %s\n", reported_gl_errors.c_str());
        }
    }
    return 0;
}

}  // namespace motex::app
