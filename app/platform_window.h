#pragma once
// The window system: GLFW window with an OpenGL 3.3 core context (single-sampled: the 3D view
// has its own multisampled framebuffer, render/scene_target.h; high-DPI aware, resizable) and
// Dear ImGui bound to it. One per process; the only file that knows GLFW.
#include <memory>
#include <string>
#include <vector>

#include "app/layout.h"
#include "core/error.h"

struct GLFWwindow;

namespace motex::app {

struct WindowOptions {
    int width = 1280;  // logical units (screen coordinates)
    int height = 720;
    bool visible = true;  // false: a hidden window only hosts the context (headless modes)
    std::string title = "motex";
};

class PlatformWindow {
public:
    // Initialises GLFW, opens the window, makes its context current and sets up ImGui.
    // Fails with GLFW's message (e.g. no display, no OpenGL 3.3).
    static Result<std::unique_ptr<PlatformWindow>> create(const WindowOptions& options);
    ~PlatformWindow();
    PlatformWindow(const PlatformWindow&) = delete;
    PlatformWindow& operator=(const PlatformWindow&) = delete;

    bool should_close() const;
    void poll_events();
    void swap_buffers();
    double time_seconds() const;
    void set_title(const std::string& title);
    // Where the window is, in screen coordinates (what the app remembers between runs).
    void get_placement(int& x, int& y, int& width, int& height) const;
    void set_position(int x, int y);
    // The paths dropped on the window since the last call (drag and drop), in drop order.
    std::vector<std::string> take_dropped_paths();

    // Starts an ImGui frame sized to the window (or to width x height logical units at
    // scale 1 when given, for offscreen rendering) and returns where the panels go.
    Layout begin_gui_frame(int forced_width = 0, int forced_height = 0);
    // Renders the ImGui frame into the bound framebuffer.
    void render_gui();

    float ui_scale() const { return m_ui_scale; }

private:
    PlatformWindow() = default;
    void setup_imgui(bool headless);

    GLFWwindow* m_window = nullptr;
    bool m_imgui_ready = false;
    float m_ui_scale = 1.0f;
};

}  // namespace motex::app
