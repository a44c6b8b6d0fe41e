// How finely bones and joints are tessellated for their size on screen (render/mesh_detail.h):
// the coarsest level whose outline stays within a third of a pixel of the true circle.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "render/mesh_detail.h"

using namespace motex::render;

TEST_CASE("the outline error of a polygon against its circle", "[render][mesh-detail]") {
    // A hexagon in a circle of 5 px misses it by 5 (1 - cos 30 deg) = 0.67 px mid-side.
    CHECK(silhouette_error_px(5.0f, 6) == Approx(0.6699f).epsilon(1e-3));
    CHECK(silhouette_error_px(10.0f, 6) == Approx(2.0f * silhouette_error_px(5.0f, 6)));
    CHECK(silhouette_error_px(5.0f, 24) < silhouette_error_px(5.0f, 12));
}

TEST_CASE("each size gets the coarsest level that looks round", "[render][mesh-detail]") {
    CHECK(detail_level(0.5f) == 0);
    CHECK(detail_level(2.0f) == 0);  // 2 (1 - cos 30) = 0.27 px
    CHECK(detail_level(3.0f) == 1);  // a hexagon misses by 0.40 px, an octagon by 0.23
    CHECK(detail_level(1e6f) == int(kMeshDetails.size()) - 1);
    int previous = 0;
    for (float r = 0.25f; r < 200.0f; r *= 1.1f) {
        const int level = detail_level(r);
        INFO("radius " << r << " px, level " << level);
        CHECK(level >= previous);  // never coarser for a larger circle
        previous = level;
        if (level + 1 < int(kMeshDetails.size()))
            CHECK(silhouette_error_px(r, kMeshDetails[size_t(level)].segments) <= kMaxSilhouetteErrorPx);
        if (level > 0) CHECK(silhouette_error_px(r, kMeshDetails[size_t(level - 1)].segments) > kMaxSilhouetteErrorPx);
    }
    for (size_t i = 1; i < kMeshDetails.size(); ++i) {
        CHECK(kMeshDetails[i].segments > kMeshDetails[i - 1].segments);
        CHECK(kMeshDetails[i].sphere_rings >= kMeshDetails[i - 1].sphere_rings);
    }
}

TEST_CASE("the projected radius of a sphere matches projecting its edge", "[render][mesh-detail]") {
    const float fov = glm::radians(35.0f), height = 720.0f;
    const glm::mat4 projection = glm::perspective(fov, 16.0f / 9.0f, 0.05f, 200.0f);
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0.0f, 1.0f, 5.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 view_projection = projection * view;
    const glm::vec3 center(0.3f, 1.2f, 0.0f);
    const float radius = 0.1f;
    const float r_px = projected_radius_px(view_projection, projection[1][1], center, radius, height);

    // Where the centre and a point a radius above it land on screen, in pixels.
    const auto screen_y = [&](const glm::vec3& p) {
        const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
        return (clip.y / clip.w * 0.5f + 0.5f) * height;
    };
    const float edge_px = screen_y(center + glm::vec3(0.0f, radius, 0.0f)) - screen_y(center);
    CHECK(edge_px == Approx(0.1f / 5.0f / std::tan(fov * 0.5f) * 360.0f).epsilon(0.01));  // about 22.8 px
    CHECK(r_px >= edge_px);                                                               // taken at the near side
    CHECK(r_px < edge_px * 1.05f);

    // Twice as far, half the size; at or behind the eye, the finest level.
    const glm::vec3 farther = center - glm::vec3(0.0f, 0.0f, 5.0f);
    CHECK(projected_radius_px(view_projection, projection[1][1], farther, radius, height) ==
          Approx(r_px * 0.5f).epsilon(0.03));
    const glm::vec3 behind(0.0f, 1.0f, 6.0f);
    CHECK(detail_level(projected_radius_px(view_projection, projection[1][1], behind, radius, height)) ==
          int(kMeshDetails.size()) - 1);
}
