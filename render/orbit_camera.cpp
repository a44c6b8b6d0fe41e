#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace motex::render {

glm::vec3 OrbitCamera::eye() const {
    const float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
    const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + distance * offset;
}

void OrbitCamera::orbit(float delta_yaw_degrees, float delta_pitch_degrees) {
    yaw_degrees = std::fmod(yaw_degrees + delta_yaw_degrees, 360.0f);
    pitch_degrees = std::clamp(pitch_degrees + delta_pitch_degrees, -5.0f, 89.0f);
}

void OrbitCamera::zoom(float steps) { distance = std::clamp(distance * std::pow(0.88f, steps), 0.3f, 200.0f); }

void OrbitCamera::frame(const glm::vec3& center, float height, const glm::vec3& travel) {
    target = center;
    const float extent = std::max(height, 0.2f);
    // Fill about 60% of the view height with the figure.
    distance = std::clamp(extent / 0.6f / (2.0f * std::tan(glm::radians(fov_y_degrees) * 0.5f)), 0.3f, 200.0f);
    pitch_degrees = 10.0f;
    const glm::vec2 forward(travel.x, travel.z);
    if (glm::length(forward) > 1e-3f) {
        const glm::vec2 f = glm::normalize(forward);
        const glm::vec2 side(-f.y, f.x);  // the walker's right-hand side, seen from above
        const glm::vec2 view = glm::normalize(side + 0.45f * f);
        yaw_degrees = glm::degrees(std::atan2(view.x, view.y));
    }
}

CameraMatrices OrbitCamera::matrices(float aspect) const {
    CameraMatrices m;
    m.eye = eye();
    m.view = glm::lookAt(m.eye, target, glm::vec3(0.0f, 1.0f, 0.0f));
    const float near_plane = std::max(0.02f, distance * 0.01f);
    m.projection =
        glm::perspective(glm::radians(fov_y_degrees), std::max(aspect, 1e-3f), near_plane, distance * 40.0f + 50.0f);
    m.view_projection = m.projection * m.view;
    return m;
}

}  // namespace motex::render
