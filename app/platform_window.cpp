#include "app/platform_window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cfloat>
#include <filesystem>
#include <utility>

namespace motex::app {

namespace {

std::string g_glfw_error;  // GLFW reports through a C callback; only one window exists

void remember_glfw_error(int code, const char* description) {
    g_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

std::vector<std::string> g_dropped_paths;  // filled by GLFW's drop callback, taken each frame

void remember_dropped_paths(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i)
        if (paths[i] != nullptr) g_dropped_paths.emplace_back(paths[i]);
}

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontSize = 15.0f;

void apply_style(float scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 4.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.FramePadding = ImVec2(8.0f, 4.0f);
    style.ItemSpacing = ImVec2(8.0f, 6.0f);
    ImVec4* c = style.Colors;
    // Neutral greys with a muted steel-blue accent: orange stays the skeleton's alone.
    c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.110f, 0.118f, 0.96f);
    c[ImGuiCol_PopupBg] = ImVec4(0.125f, 0.130f, 0.140f, 0.98f);
    c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.21f, 0.23f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.26f, 0.28f, 0.31f, 1.0f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.30f, 0.33f, 0.37f, 1.0f);
    c[ImGuiCol_Button] = ImVec4(0.24f, 0.26f, 0.29f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.32f, 0.36f, 0.42f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(0.36f, 0.44f, 0.54f, 1.0f);
    c[ImGuiCol_SliderGrab] = ImVec4(0.45f, 0.58f, 0.72f, 1.0f);
    c[ImGuiCol_SliderGrabActive] = ImVec4(0.55f, 0.68f, 0.82f, 1.0f);
    c[ImGuiCol_TitleBgActive] = ImVec4(0.18f, 0.20f, 0.24f, 1.0f);
    c[ImGuiCol_Separator] = ImVec4(0.22f, 0.23f, 0.25f, 1.0f);
    c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.45f);
    style.ScaleAllSizes(scale);
}

}  // namespace

Result<std::unique_ptr<PlatformWindow>> PlatformWindow::create(const WindowOptions& options) {
    glfwSetErrorCallback(remember_glfw_error);
    if (!glfwInit()) return make_error("", "expected a display to open a window on; " + g_glfw_error);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS needs it for a core context
    // ImGui anti-aliases its own shapes; only the 3D view is multisampled, in its own target.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // Windows/X11: size in logical units
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);

    std::unique_ptr<PlatformWindow> window(new PlatformWindow());
    window->m_window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (window->m_window == nullptr) {
        glfwTerminate();
        window->m_window = nullptr;
        return make_error("", "expected an OpenGL 3.3 core context; " + g_glfw_error);
    }
    glfwMakeContextCurrent(window->m_window);
    glfwSwapInterval(options.visible ? 1 : 0);
    glfwSetDropCallback(window->m_window, remember_dropped_paths);
    window->setup_imgui(!options.visible);
    return window;
}

void PlatformWindow::setup_imgui(bool headless) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // layout is computed every frame; nothing to remember yet
    float content_scale = 1.0f;
    if (!headless) {
        float sx = 1.0f, sy = 1.0f;
        glfwGetWindowContentScale(m_window, &sx, &sy);
        content_scale = std::max(sx, 1.0f);
    }
    // On macOS the window is in points and the framebuffer in pixels; elsewhere they agree and
    // the content scale says how much bigger things must be. Fonts are rasterized for pixels.
    int window_width = 1, framebuffer_width = 1, h = 0;
    glfwGetWindowSize(m_window, &window_width, &h);
    glfwGetFramebufferSize(m_window, &framebuffer_width, &h);
    const float pixel_ratio =
        headless ? 1.0f : std::max(float(framebuffer_width) / float(std::max(window_width, 1)), 1.0f);
    m_ui_scale = content_scale / pixel_ratio;
    if (std::filesystem::exists(kFontPath)) io.Fonts->AddFontFromFileTTF(kFontPath, kFontSize * content_scale);
    io.FontGlobalScale = 1.0f / pixel_ratio;
    apply_style(m_ui_scale);
    ImGui_ImplGlfw_InitForOpenGL(m_window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    m_imgui_ready = true;
}

PlatformWindow::~PlatformWindow() {
    if (m_imgui_ready) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    if (m_window != nullptr) {
        glfwDestroyWindow(m_window);
        glfwTerminate();
    }
}

bool PlatformWindow::should_close() const { return glfwWindowShouldClose(m_window); }
void PlatformWindow::poll_events() { glfwPollEvents(); }
void PlatformWindow::swap_buffers() { glfwSwapBuffers(m_window); }
double PlatformWindow::time_seconds() const { return glfwGetTime(); }
void PlatformWindow::set_title(const std::string& title) { glfwSetWindowTitle(m_window, title.c_str()); }

void PlatformWindow::get_placement(int& x, int& y, int& width, int& height) const {
    glfwGetWindowPos(m_window, &x, &y);
    glfwGetWindowSize(m_window, &width, &height);
}

void PlatformWindow::set_position(int x, int y) { glfwSetWindowPos(m_window, x, y); }

std::vector<std::string> PlatformWindow::take_dropped_paths() { return std::exchange(g_dropped_paths, {}); }

Layout PlatformWindow::begin_gui_frame(int forced_width, int forced_height) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (forced_width > 0 && forced_height > 0) {
        io.DisplaySize = ImVec2(float(forced_width), float(forced_height));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);  // the hidden window's cursor must not hover widgets
        for (bool& down : io.MouseDown) down = false;
    }
    ImGui::NewFrame();
    const ImGuiStyle& style = ImGui::GetStyle();
    const StripMetrics metrics{ImGui::GetFontSize(), style.FramePadding.y, style.ItemSpacing.y, style.WindowPadding.y};
    return compute_layout(io.DisplaySize.x, io.DisplaySize.y, io.DisplayFramebufferScale.y,
                          timeline_strip_height(metrics));
}

void PlatformWindow::render_gui() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace motex::app
