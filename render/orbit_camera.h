#pragma once
// An orbit camera around a target point (no GL; pure math, in the render world: metres, Y up).
#include <glm/glm.hpp>

namespace motex::render {

struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_projection{1.0f};
    glm::vec3 eye{0.0f};
};

struct OrbitCamera {
    glm::vec3 target{0.0f, 0.9f, 0.0f};
    float yaw_degrees = 35.0f;    // about +Y; 0 looks from +Z towards -Z
    float pitch_degrees = 12.0f;  // elevation above the target's horizontal plane
    float distance = 5.0f;        // metres from the target
    float fov_y_degrees = 35.0f;

    glm::vec3 eye() const;
    // Drags in degrees; pitch stays within (-5, 89) so the view never flips or goes far underground.
    void orbit(float delta_yaw_degrees, float delta_pitch_degrees);
    // Positive steps move closer, each by a constant factor; distance stays within [0.3, 200] m.
    void zoom(float steps);
    // Places the camera to see a figure of the given bounds, seen from the side of `travel`
    // (its horizontal walking direction; any direction when zero), slightly from the front.
    void frame(const glm::vec3& center, float height, const glm::vec3& travel);

    CameraMatrices matrices(float aspect) const;
};

}  // namespace motex::render
