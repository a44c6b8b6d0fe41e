#include <chrono>
#include <cstdio>
#include <ctime>

#include "app/app.h"
#include "app/platform_window.h"
#include "app/png_file.h"
#include "app/runners.h"
#include "render/gl_check.h"
#include "render/render_target.h"

namespace motex::app {

namespace {

// ImGui sizes auto-fitting windows on their first frame and draws them from the second on.
constexpr int kSettleFrames = 3;

int fail(const std::string& message) {
    std::fprintf(stderr, "motex: error: %s\n", message.c_str());
    return 1;
}

// "motex: file:line:col: error: expected ..." (the error names its own file).
int fail(const Error& error) {
    std::fprintf(stderr, "motex: %s\n", error.to_string().c_str());
    return 1;
}

// One full frame of the window (3D view + ImGui) into `target`.
void render_frame(PlatformWindow& window, App& app, render::OffscreenTarget& target, double seconds) {
    const Layout layout = window.begin_gui_frame(target.width(), target.height());
    app.update(seconds);
    target.begin_frame(glm::vec3(0.12f, 0.125f, 0.133f));
    app.display(layout);
    app.gui(layout);
    window.render_gui();
}

int take_screenshot(PlatformWindow& window, App& app, render::OffscreenTarget& target, const std::string& path) {
    for (int i = 0; i < kSettleFrames; ++i) render_frame(window, app, target, 0.0);
    const std::vector<std::uint8_t> pixels = target.read_rgba8();
    if (!app.gl_errors().empty()) return fail(app.gl_errors());
    if (Status written = write_png(path, pixels, target.width(), target.height()); !written)
        return fail(written.error());
    std::printf("wrote %s (%dx%d, frame %d)\n", path.c_str(), target.width(), target.height(), app.playback().frame());
    return 0;
}

// Steps one frame per render (not wall time) so every run draws the same poses.
int run_benchmark(PlatformWindow& window, App& app, render::OffscreenTarget& target, int frames, int samples) {
    for (int i = 0; i < kSettleFrames; ++i) render_frame(window, app, target, 0.0);
    render::wait_for_gpu();
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (int i = 0; i < frames; ++i) {
        app.playback().seek((app.playback().frame() + 1) % std::max(app.playback().frame_count(), 1));
        render_frame(window, app, target, 0.0);
        render::wait_for_gpu();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // CPU time over all threads (llvmpipe rasterizes on its own): a figure that a busy machine
    // does not inflate the way wall time is.
    const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!app.gl_errors().empty()) return fail(app.gl_errors());
    std::printf("%d frames at %dx%d (%dx MSAA, 3D view + ImGui) on %s: %.2f ms per frame (%.1f fps), %.2f ms CPU per frame\n",
                frames, target.width(), target.height(), samples, render::gl_context_summary().c_str(),
                1000.0 * seconds / frames, frames / seconds, 1000.0 * cpu_seconds / frames);
    return 0;
}

}  // namespace

int run_headless(const AppOptions& options) {
    // Load first: a bad file fails fast with its message and never needs a display.
    const std::string path = motion_path(options);
    Result<Document> doc = load_document(path);
    if (!doc) return fail(doc.error());
    if (options.frame >= doc->frame_count())
        return fail("expected --frame between 0 and " + std::to_string(doc->frame_count() - 1) + ", got " +
                    std::to_string(options.frame));

    Result<std::unique_ptr<PlatformWindow>> window = PlatformWindow::create({64, 64, false, "motex"});
    if (!window) return fail(window.error().message);
    Result<render::SceneRenderer> renderer = render::SceneRenderer::create();
    if (!renderer) return fail(renderer.error());
    Result<render::OffscreenTarget> target = render::OffscreenTarget::create(options.width, options.height, options.msaa_samples);
    if (!target) return fail(target.error().message);

    App app(std::move(*renderer));
    app.set_document(std::move(*doc), false);
    app.playback().seek(options.frame);
    if (options.screenshot) return take_screenshot(**window, app, *target, *options.screenshot);
    return run_benchmark(**window, app, *target, options.benchmark_frames, options.msaa_samples);
}

}  // namespace motex::app
