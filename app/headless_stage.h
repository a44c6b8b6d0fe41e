#pragma once
// What the headless modes (--screenshot, --benchmark, --script) render with: a hidden window
// that only hosts the GL context, the app, and a single-sampled offscreen framebuffer of the
// requested size (the 3D view draws into its own multisampled target, `msaa_samples`).
#include <memory>
#include <optional>
#include <string>

#include "app/app.h"
#include "app/platform_window.h"
#include "core/error.h"
#include "render/render_target.h"

namespace motex::app {

struct HeadlessStage {
    std::unique_ptr<PlatformWindow> window;
    std::unique_ptr<App> app;
    std::optional<render::OffscreenTarget> target;
};

// Opens the hidden window and the renderer; the app takes over `editor` (already loaded).
// Fails with GLFW's or the driver's message (no display, no OpenGL 3.3, a refused size).
Result<HeadlessStage> create_headless_stage(int width, int height, int msaa_samples, Editor editor);

// One full frame of the window (3D view + ImGui) into the stage's target.
void render_frame(HeadlessStage& stage, double seconds);
// Renders until ImGui's windows have settled and writes the picture to `path` as a PNG
// (atomically). Fails on a GL error or a failed write.
Status write_screenshot(HeadlessStage& stage, const std::string& path);

}  // namespace motex::app
