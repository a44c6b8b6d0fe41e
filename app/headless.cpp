#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "app/frame_stats.h"
#include "app/headless_stage.h"
#include "app/runners.h"
#include "core/io/png.h"
#include "render/gl_check.h"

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
    std::fprintf(stderr, "motex: %s\n",
                 error.file.empty() ? ("error: " + error.message).c_str() : error.to_string().c_str());
    return 1;
}

// Steps one frame per render (not wall time) so every run draws the same poses, and the view
// moves every frame, as in playback: its scale is the dynamic one unless --render-scale fixed
// it. Each frame is finished before its wall time is taken.
int run_benchmark(HeadlessStage& stage, int frames, int samples, int skeletons) {
    App& app = *stage.app;
    for (int i = 0; i < kSettleFrames; ++i) render_frame(stage, 0.0);
    render::wait_for_gpu();
    const std::map<render::RenderQuality, int> settle_counts = app.viewport().render_counts();
    FrameLog log;
    const std::clock_t cpu_start = std::clock();
    for (int i = 0; i < frames; ++i) {
        const auto frame_start = std::chrono::steady_clock::now();
        app.playback().seek((app.playback().frame() + 1) % std::max(app.playback().frame_count(), 1));
        render_frame(stage, 0.0);
        stage.target->resolve();
        render::wait_for_gpu();
        log.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count(),
                app.viewport().picture_quality());
    }
    // CPU time over all threads (llvmpipe rasterizes on its own): with the wall time it shows
    // how much of a frame ran in parallel, and a busy machine inflates it less.
    const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!app.gl_errors().empty()) return fail(app.gl_errors());
    if (!app.viewport().target_error().empty()) return fail(app.viewport().target_error());
    std::printf(
        "%d frames at %dx%d (3D view %dx MSAA, ImGui, %d skeleton%s) on %s: %s; %.2f ms CPU per frame; "
        "3D view render scale %s; %ld skeleton triangles in the last frame\n",
        frames, stage.target->width(), stage.target->height(), samples, skeletons, skeletons == 1 ? "" : "s",
        render::gl_context_summary().c_str(), log.summary().c_str(), 1000.0 * cpu_seconds / frames,
        render_counts_text(counts_since(settle_counts, app.viewport().render_counts())).c_str(),
        app.skeleton_triangles());
    return 0;
}

// Where the panel's plot sits in the screenshot, so tests can find its cells.
void report_panel(const App& app, PanelId panel) {
    if (const std::string geometry = app.plot_geometry(panel); !geometry.empty())
        std::printf("%s %s\n", panel_name(panel), geometry.c_str());
}

int export_plot(const App& app, PanelId panel, const std::string& path) {
    const Result<PlotSize> written = app.export_plot(panel, path);
    if (!written) return fail(written.error());
    std::printf("exported %s (%dx%d)\n", path.c_str(), written->width, written->height);
    return 0;
}

}  // namespace

Result<HeadlessStage> create_headless_stage(int width, int height, int msaa_samples, Editor editor) {
    HeadlessStage stage;
    Result<std::unique_ptr<PlatformWindow>> window = PlatformWindow::create({64, 64, false, "motex"});
    if (!window) return make_error("", window.error().message);
    stage.window = std::move(*window);
    Result<render::SceneRenderer> renderer = render::SceneRenderer::create();
    if (!renderer) return renderer.error();
    // Single-sampled: only the 3D view is multisampled, in its own target (ImGui anti-aliases itself).
    Result<render::OffscreenTarget> target = render::OffscreenTarget::create(width, height, 1);
    if (!target) return make_error("", target.error().message);
    stage.target.emplace(std::move(*target));
    stage.app = std::make_unique<App>(std::move(*renderer), std::move(editor));
    stage.app->viewport().set_samples(msaa_samples);
    stage.app->sync_document(false);
    return stage;
}

void render_frame(HeadlessStage& stage, double seconds) {
    const Layout layout = stage.window->begin_gui_frame(stage.target->width(), stage.target->height());
    stage.app->update(seconds);
    stage.target->begin_frame(glm::vec3(0.12f, 0.125f, 0.133f));
    stage.app->display(layout);
    stage.app->gui(layout);
    stage.window->render_gui();
}

Status write_screenshot(HeadlessStage& stage, const std::string& path) {
    for (int i = 0; i < kSettleFrames; ++i) render_frame(stage, 0.0);
    const std::vector<std::uint8_t> pixels = stage.target->read_rgba8();
    if (!stage.app->gl_errors().empty()) return make_error("", stage.app->gl_errors());
    if (!stage.app->viewport().target_error().empty()) return make_error("", stage.app->viewport().target_error());
    return write_png(path, pixels, stage.target->width(), stage.target->height());
}

int run_headless(const AppOptions& options) {
    // Load first: a bad file fails fast with its message and never needs a display.
    const std::string path = motion_path(options);
    Editor editor;
    if (Status opened = is_project_path(path) ? editor.open_project(path) : editor.open_clip(path); !opened)
        return fail(opened.error());
    if (editor.current_frame_count() == 0) return fail(make_error(path, "expected a project with at least one clip"));
    if (options.frame >= editor.current_frame_count())
        return fail("expected --frame between 0 and " + std::to_string(editor.current_frame_count() - 1) + ", got " +
                    std::to_string(options.frame));

    Result<HeadlessStage> stage =
        create_headless_stage(options.width, options.height, options.msaa_samples, std::move(editor));
    if (!stage) return fail(stage.error());
    stage->app->playback().seek(options.frame);
    stage->app->show_only(options.panel);
    stage->app->show_plots(options.plots);
    stage->app->set_skeleton_copies(options.skeletons);
    stage->app->viewport().set_fixed_scale(options.render_scale);
    stage->app->viewport().set_dynamic_resolution(!options.screenshot);  // a screenshot is full scale
    if (options.screenshot) {
        if (Status written = write_screenshot(*stage, *options.screenshot); !written) return fail(written.error());
        std::printf("wrote %s (%dx%d, frame %d)\n", options.screenshot->c_str(), stage->target->width(),
                    stage->target->height(), stage->app->playback().frame());
        if (options.panel) report_panel(*stage->app, *options.panel);
        return options.export_plot ? export_plot(*stage->app, *options.panel, *options.export_plot) : 0;
    }
    return run_benchmark(*stage, options.benchmark_frames, options.msaa_samples, options.skeletons);
}

}  // namespace motex::app
