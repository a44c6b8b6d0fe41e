#pragma once
// How finely a round solid (a bone, a joint sphere) is tessellated for the size it has on
// screen. Under a CPU rasterizer every vertex costs (llvmpipe shades and sets up vertices on
// one thread), so a skeleton seen small is drawn with few sides and one seen close with many:
// a regular polygon of s sides inside a circle of r pixels misses it by r (1 - cos(pi / s))
// at the middle of each side, and the level is the coarsest that keeps that under a pixel's
// fraction. No GL here, so it is tested without a context.
#include <array>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>

namespace motex::render {

struct MeshDetail {
    int segments;        // sides around the axis
    int sphere_rings;    // a joint sphere's rings from pole to pole
    int shoulder_rings;  // a bone's bands over its swell near the parent
};

// Coarsest first. 24 sides keep a bone filling a quarter of a 1080-line view round.
inline constexpr std::array<MeshDetail, 5> kMeshDetails{{
    {6, 3, 1},
    {8, 4, 2},
    {12, 6, 3},
    {16, 8, 3},
    {24, 12, 4},
}};

// Half a pixel would show as facets on the outline of a lit solid against the ground; a
// third of one does not (the 3D view is multisampled).
inline constexpr float kMaxSilhouetteErrorPx = 0.35f;

inline float silhouette_error_px(float radius_px, int segments) {
    return radius_px * (1.0f - std::cos(std::numbers::pi_v<float> / float(segments)));
}

// The index into kMeshDetails of the coarsest level whose outline error stays under
// kMaxSilhouetteErrorPx for a circle of `radius_px`; the finest when none does.
inline int detail_level(float radius_px) {
    for (int level = 0; level < int(kMeshDetails.size()); ++level)
        if (silhouette_error_px(radius_px, kMeshDetails[size_t(level)].segments) <= kMaxSilhouetteErrorPx) return level;
    return int(kMeshDetails.size()) - 1;
}

// The radius in pixels, seen by a perspective camera, of a sphere of `radius` metres at
// `center` in a view `viewport_height_px` tall, taken at its nearest point so it is never
// under. `projection_y_scale` is the projection matrix's [1][1] (cot of half the vertical
// field of view). A solid reaching the eye may fill the view: the answer is then huge, so it
// gets the finest level.
inline float projected_radius_px(const glm::mat4& view_projection, float projection_y_scale, const glm::vec3& center,
                                 float radius, float viewport_height_px) {
    const float w = view_projection[0][3] * center.x + view_projection[1][3] * center.y +
                    view_projection[2][3] * center.z + view_projection[3][3];
    if (!(w > radius)) return 1e9f;
    return radius * projection_y_scale * 0.5f * viewport_height_px / (w - radius);
}

}  // namespace motex::render
