#include "app/viewport_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace motex::app {

namespace {

// The copies of --skeletons K stand in rows of this many across the walk, this far apart.
constexpr int kCopiesPerRow = 4;
constexpr float kCopySpacing = 0.9f;  // metres across the walk
constexpr float kRowSpacing = 1.2f;   // metres along it
// Each copy is this many frames ahead of the previous one, so they do not move in lockstep.
constexpr int kCopyFrameStep = 13;
// A view unchanged this long is still: a picture drawn at reduced scale is then drawn again at
// full scale. Longer than a frame of a playing clip (so playback never counts as still) and
// than the gaps between the mouse events of a drag.
constexpr double kStillSeconds = 0.25;
constexpr float kMinScale = 0.25f;

void pose_at(const Document& doc, int frame, render::SkeletonPose& out) {
    const int t = std::clamp(frame, 0, doc.frame_count() - 1);
    render::pose_from_transforms(doc.motion.skeleton, doc.poses.frame(t), doc.frame, out);
}

glm::vec3 travel_direction(const Document& doc) {
    const glm::vec3 travel(doc.travel.x, 0.0f, doc.travel.z);
    const float length = glm::length(travel);
    return length < 1e-3f ? glm::vec3(0.0f, 0.0f, 1.0f) : travel / length;
}

// A metre to the walker's left of the clip's direction of travel (x when it stands still).
glm::vec3 side_offset(const Document& doc) {
    const glm::vec3 travel(doc.travel.x, 0.0f, doc.travel.z);
    if (glm::length(travel) < 1e-3f) return {1.0f, 0.0f, 0.0f};
    return glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), travel_direction(doc));
}

}  // namespace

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

void ViewportPanel::set_documents(const Document* doc, const Document* preview) {
    ++m_documents_generation;
    // A new preview alone (every live-preview run) leaves the clip's overlays as they are. A
    // rebuilt document is allocated before the old one is freed, so it never has the old address.
    if (doc != m_overlays.clip()) m_overlays.set_clip(doc);
    const bool has_preview = doc != nullptr && preview != nullptr && preview->frame_count() > 0;
    m_overlays.set_preview(has_preview ? preview : nullptr, has_preview ? side_offset(*doc) : glm::vec3(0.0f));
}

void ViewportPanel::set_copies(int copies) { m_copies = std::clamp(copies, 1, kMaxCopies); }

void ViewportPanel::set_fixed_scale(std::optional<float> scale) {
    m_fixed_scale = scale ? std::optional<float>(std::clamp(*scale, kMinScale, 1.0f)) : std::nullopt;
}

void ViewportPanel::add_copies(const Document& doc, int frame) {
    m_copy_poses.resize(size_t(m_copies - 1));
    const glm::vec3 across = -side_offset(doc), along = travel_direction(doc);  // away from the preview
    for (int i = 1; i < m_copies; ++i) {
        render::SkeletonPose& pose = m_copy_poses[size_t(i - 1)];
        pose_at(doc, (frame + i * kCopyFrameStep) % doc.frame_count(), pose);
        const int column = i % kCopiesPerRow, row = i / kCopiesPerRow;
        const glm::vec3 offset = across * (kCopySpacing * float(column)) + along * (kRowSpacing * float(row));
        for (glm::vec3& joint : pose.joints) joint += offset;
        m_characters.push_back({&pose, m_style});
    }
}

ViewportPanel::SceneKey ViewportPanel::scene_key(const Layout& layout, const Document* doc, const Document* preview,
                                                 int frame, std::span<const int> marks) const {
    SceneKey key;
    key.camera_target = m_camera.target;
    key.yaw = m_camera.yaw_degrees;
    key.pitch = m_camera.pitch_degrees;
    key.distance = m_camera.distance;
    key.fov = m_camera.fov_y_degrees;
    key.frame = frame;
    key.doc = doc;
    key.preview = preview;
    key.documents_generation = m_documents_generation;
    key.trails = m_options.trails;
    key.contacts = m_options.contacts;
    key.stride_marks = m_options.stride_marks;
    key.trail_joints = m_overlays.trail_joints();
    key.marks.assign(marks.begin(), marks.end());
    key.copies = m_copies;
    key.width = layout.viewport.width;
    key.height = layout.viewport.height;
    return key;
}

void ViewportPanel::build_characters(const Document* doc, const Document* preview, int frame,
                                     std::span<const int> marks) {
    m_characters.clear();
    if (doc == nullptr) return;
    pose_at(*doc, frame, m_pose);
    m_characters.push_back({&m_pose, m_style});
    if (preview != nullptr && preview->frame_count() > 0) {
        pose_at(*preview, frame, m_preview_pose);
        const glm::vec3 offset = side_offset(*doc);
        for (glm::vec3& joint : m_preview_pose.joints) joint += offset;
        m_characters.push_back({&m_preview_pose, m_preview_style});
    }
    if (m_copies > 1) add_copies(*doc, frame);
    m_overlays.set_marks(marks);
    m_overlays.build_frame(frame, m_options, m_scene);
}

std::optional<render::RenderQuality> ViewportPanel::choose_quality(bool changed, Clock::time_point now) {
    const bool fresh = changed || !m_has_picture;
    const auto unless_drawn = [&](render::RenderQuality wanted) {
        return fresh || m_picture_quality != wanted ? std::optional(wanted) : std::nullopt;
    };
    if (m_fixed_scale) return unless_drawn({*m_fixed_scale, true});
    if (!m_dynamic) return unless_drawn({});
    if (fresh) return m_resolution.quality();
    const bool still = std::chrono::duration<double>(now - m_last_change).count() >= kStillSeconds;
    if (still && !m_picture_quality.full()) return render::RenderQuality{};
    return std::nullopt;
}

void ViewportPanel::render_scene(render::SceneRenderer& renderer, const render::ViewRect& rect,
                                 render::RenderQuality quality, bool with_overlays) {
    const int width = std::max(1, int(std::lround(float(rect.width) * quality.scale)));
    const int height = std::max(1, int(std::lround(float(rect.height) * quality.scale)));
    const render::OverlayScene* overlays = with_overlays ? &m_scene : nullptr;
    if (Status prepared = m_target.prepare(width, height, quality.multisampled ? m_samples : 1); !prepared) {
        // No framebuffer of our own: draw straight into the frame, as before the scene target.
        m_target_error = prepared.error().message;
        m_has_picture = false;
        renderer.draw(rect, m_camera, m_characters, overlays);
        return;
    }
    m_target_error.clear();
    m_target.begin();
    renderer.draw({0, 0, width, height}, m_camera, m_characters, overlays);
    m_target.resolve();
    m_has_picture = true;
    m_picture_quality = quality;
    ++m_render_counts[quality];
}

void ViewportPanel::display(render::SceneRenderer& renderer, const Layout& layout, const Document* doc,
                            const Document* preview, int frame, std::span<const int> marks) {
    const Clock::time_point now = Clock::now();
    // The time since the last display is the whole previous frame (ImGui and the swap included).
    if (m_last_was_dynamic)
        m_resolution.add_frame(std::chrono::duration<double, std::milli>(now - m_last_display).count());
    m_last_display = now;
    m_last_was_dynamic = false;
    const render::ViewRect& rect = layout.viewport;
    if (rect.width <= 0 || rect.height <= 0) return;

    SceneKey key = scene_key(layout, doc, preview, frame, marks);
    const bool changed = !(key == m_last_key);
    if (changed) {
        m_last_change = now;
        m_last_key = std::move(key);
    }
    const std::optional<render::RenderQuality> quality = choose_quality(changed, now);
    if (quality) {
        build_characters(doc, preview, frame, marks);
        render_scene(renderer, rect, *quality, doc != nullptr);
        m_last_was_dynamic = m_dynamic && !m_fixed_scale && changed;
        if (!m_has_picture) return;  // drawn straight into the frame
    }
    m_target.composite(rect);
}

void ViewportPanel::gui(const Layout& layout) {
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoInputs;
    const float margin = ImGui::GetFontSize() * 0.7f;
    // Below the main menu bar (one frame height).
    ImGui::SetNextWindowPos(ImVec2(layout.width - margin, margin + ImGui::GetFrameHeight()), ImGuiCond_Always,
                            ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.35f);
    if (ImGui::Begin("##viewport-help", nullptr, flags)) {
        ImGui::TextDisabled("drag: orbit   wheel: zoom   F: frame");
        ImGui::TextDisabled("space: play/pause   arrows: step");
    }
    ImGui::End();
    options_gui(layout);
}

void ViewportPanel::options_gui(const Layout& layout) {
    const float margin = ImGui::GetFontSize() * 0.7f;
    // Bottom right of the 3D view, just above the timeline; collapsed until asked for.
    ImGui::SetNextWindowPos(ImVec2(layout.width - margin, layout.height - layout.timeline_height - margin),
                            ImGuiCond_Always, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("Overlays", nullptr, flags)) {
        ImGui::Checkbox("Bone trails", &m_options.trails);
        ImGui::Checkbox("Foot contacts", &m_options.contacts);
        ImGui::SameLine();
        ImGui::TextColored(
            ImVec4(overlay_colors::kLeftFoot.r, overlay_colors::kLeftFoot.g, overlay_colors::kLeftFoot.b, 1.0f),
            "left");
        ImGui::SameLine();
        ImGui::TextColored(
            ImVec4(overlay_colors::kRightFoot.r, overlay_colors::kRightFoot.g, overlay_colors::kRightFoot.b, 1.0f),
            "right");
        ImGui::Checkbox("Stride marks", &m_options.stride_marks);
        const std::vector<std::string>& names = m_overlays.joint_names();
        if (!names.empty() && ImGui::TreeNode("Trail joints")) {
            const float rows = std::min(float(names.size()), 10.0f);
            if (ImGui::BeginChild("##trail-joints",
                                  ImVec2(ImGui::GetFontSize() * 14.0f, rows * ImGui::GetFrameHeightWithSpacing()))) {
                for (size_t j = 0; j < names.size(); ++j) {
                    bool on = m_overlays.has_trail(int(j));
                    if (ImGui::Checkbox((names[j] + "##trail" + std::to_string(j)).c_str(), &on))
                        m_overlays.set_trail(int(j), on);
                }
            }
            ImGui::EndChild();
            ImGui::TreePop();
        }
    }
    ImGui::End();
}

}  // namespace motex::app
