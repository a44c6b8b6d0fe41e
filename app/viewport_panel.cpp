#include "app/viewport_panel.h"

#include <imgui.h>

#include <algorithm>

namespace motex::app {

void ViewportPanel::reset_camera(const Document& doc) {
    const glm::vec3 root = doc.root_position(0);
    // Aim at the middle of the clip's path so a walk stays in view the longest.
    const glm::vec3 center(root.x + 0.5f * doc.travel.x, doc.figure_height * 0.5f, root.z + 0.5f * doc.travel.z);
    m_camera.frame(center, doc.figure_height, doc.travel);
}

void ViewportPanel::handle_input(const ImGuiIO& io, const Document* doc, int frame) {
    if (!io.WantCaptureMouse) {
        if (io.MouseDown[0]) m_camera.orbit(-io.MouseDelta.x * 0.3f, io.MouseDelta.y * 0.3f);
        if (io.MouseWheel != 0.0f) m_camera.zoom(io.MouseWheel);
    }
    if (!io.WantCaptureKeyboard && doc != nullptr && ImGui::IsKeyPressed('F', false)) {
        reset_camera(*doc);
        follow(*doc, frame);
    }
}

void ViewportPanel::follow(const Document& doc, int frame) {
    const glm::vec3 root = doc.root_position(frame);
    m_camera.target = glm::vec3(root.x, doc.figure_height * 0.5f, root.z);
}

namespace {

void pose_at(const Document& doc, int frame, render::SkeletonPose& out) {
    const int t = std::clamp(frame, 0, doc.frame_count() - 1);
    render::pose_from_transforms(doc.motion.skeleton, doc.poses.frame(t), doc.frame, out);
}

// A metre to the walker's left of the clip's direction of travel (x when it stands still).
glm::vec3 side_offset(const Document& doc) {
    const glm::vec3 travel(doc.travel.x, 0.0f, doc.travel.z);
    const float length = glm::length(travel);
    if (length < 1e-3f) return {1.0f, 0.0f, 0.0f};
    return glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), travel / length);
}

}  // namespace

void ViewportPanel::display(render::SceneRenderer& renderer, const Layout& layout, const Document* doc,
                            const Document* preview, int frame) {
    if (doc == nullptr) {
        renderer.draw(layout.viewport, m_camera, {});
        return;
    }
    pose_at(*doc, frame, m_pose);
    render::SceneCharacter characters[2] = {{&m_pose, m_style}, {&m_preview_pose, m_preview_style}};
    int count = 1;
    if (preview != nullptr && preview->frame_count() > 0) {
        pose_at(*preview, frame, m_preview_pose);
        const glm::vec3 offset = side_offset(*doc);
        for (glm::vec3& joint : m_preview_pose.joints) joint += offset;
        count = 2;
    }
    renderer.draw(layout.viewport, m_camera, {characters, static_cast<size_t>(count)});
}

void ViewportPanel::gui(const Layout& layout) {
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoInputs;
    const float margin = ImGui::GetFontSize() * 0.7f;
    // Below the main menu bar (one frame height).
    ImGui::SetNextWindowPos(ImVec2(layout.width - margin, margin + ImGui::GetFrameHeight()), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.35f);
    if (ImGui::Begin("##viewport-help", nullptr, flags)) {
        ImGui::TextDisabled("drag: orbit   wheel: zoom   F: frame");
        ImGui::TextDisabled("space: play/pause   arrows: step");
    }
    ImGui::End();
}

}  // namespace motex::app
