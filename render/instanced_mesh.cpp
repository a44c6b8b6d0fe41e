#include "render/instanced_mesh.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace motex::render {

namespace {

constexpr float kTau = 6.28318530718f;

// Stitches a (rings + 1) x (segments + 1) grid of vertices into quads, rings going down -Y.
void add_grid_indices(MeshGeometry& g, int rings, int segments, unsigned int first) {
    const unsigned int stride = unsigned(segments + 1);
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const unsigned int a = first + unsigned(r) * stride + unsigned(s), b = a + stride;
            g.indices.insert(g.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
}

// Bone radius along its length t in [0, 1]: a quick swell from the parent's joint sphere to
// the thickest point, then a long straight taper to the child.
constexpr float kShoulder = 0.14f;  // where the swell ends and the straight taper starts

float bone_profile(float t) {
    if (t < kShoulder) return 0.55f + 0.45f * std::sin(t / kShoulder * kTau * 0.25f);
    return 1.0f - 0.62f * (t - kShoulder) / (1.0f - kShoulder);
}

// Closes one end of the bone with a flat disc (hidden inside the joint sphere).
void add_cap(MeshGeometry& g, float y, float radius, int segments, bool facing_up) {
    const unsigned int center = unsigned(g.vertices.size());
    const glm::vec3 normal(0.0f, facing_up ? 1.0f : -1.0f, 0.0f);
    g.vertices.push_back({{0.0f, y, 0.0f}, normal});
    for (int s = 0; s <= segments; ++s) {
        const float phi = kTau * float(s) / float(segments);
        g.vertices.push_back({{radius * std::cos(phi), y, radius * std::sin(phi)}, normal});
    }
    for (int s = 0; s < segments; ++s) {
        const unsigned int a = center + 1 + unsigned(s);
        if (facing_up)
            g.indices.insert(g.indices.end(), {center, a + 1, a});
        else
            g.indices.insert(g.indices.end(), {center, a, a + 1});
    }
}

}  // namespace

MeshGeometry make_sphere(int rings, int segments) {
    MeshGeometry g;
    for (int r = 0; r <= rings; ++r) {
        const float theta = kTau * 0.5f * float(r) / float(rings);  // from +Y down to -Y
        for (int s = 0; s <= segments; ++s) {
            const float phi = kTau * float(s) / float(segments);
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            g.vertices.push_back({p, p});
        }
    }
    add_grid_indices(g, rings, segments, 0);
    return g;
}

MeshGeometry make_bone(int shoulder_rings, int segments) {
    // Rings evenly over the swell, then one at the child's end: the taper is straight.
    std::vector<float> ring_t;
    for (int r = 0; r <= shoulder_rings; ++r) ring_t.push_back(kShoulder * float(r) / float(shoulder_rings));
    ring_t.push_back(1.0f);
    MeshGeometry g;
    for (const float t : ring_t) {
        const float dt = 1e-3f, t0 = std::max(t - dt, 0.0f), t1 = std::min(t + dt, 1.0f);
        const float slope = (bone_profile(t1) - bone_profile(t0)) / (t1 - t0);
        const float radius = bone_profile(t);
        for (int s = 0; s <= segments; ++s) {
            const float phi = kTau * float(s) / float(segments);
            const glm::vec3 radial(std::cos(phi), 0.0f, std::sin(phi));
            // Surface of revolution (r(t) cos, t, r(t) sin): normal is (radial, -r'(t)).
            g.vertices.push_back(
                {radius * radial + glm::vec3(0.0f, t, 0.0f), glm::normalize(radial + glm::vec3(0.0f, -slope, 0.0f))});
        }
    }
    // Counter-clockwise seen from outside: here rings go up (+Y) where the sphere's go down.
    const int rings = int(ring_t.size()) - 1;
    const unsigned int stride = unsigned(segments + 1);
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const unsigned int a = unsigned(r) * stride + unsigned(s), b = a + stride;
            g.indices.insert(g.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    add_cap(g, 0.0f, bone_profile(0.0f), segments, false);
    add_cap(g, 1.0f, bone_profile(1.0f), segments, true);
    return g;
}

InstancedMesh::InstancedMesh(const MeshGeometry& geometry)
    : m_vertex_array(make_vertex_array()),
      m_vertex_buffer(make_buffer()),
      m_index_buffer(make_buffer()),
      m_instance_buffer(make_buffer()),
      m_index_count(int(geometry.indices.size())) {
    glBindVertexArray(m_vertex_array.get());
    glBindBuffer(GL_ARRAY_BUFFER, m_vertex_buffer.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(geometry.vertices.size() * sizeof(MeshVertex)), geometry.vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, normal)));

    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_index_buffer.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(geometry.indices.size() * sizeof(unsigned int)),
                 geometry.indices.data(), GL_STATIC_DRAW);

    // Per-instance attributes: the model matrix as four columns (locations 2-5), colour at 6.
    glBindBuffer(GL_ARRAY_BUFFER, m_instance_buffer.get());
    for (int column = 0; column < 4; ++column) {
        const GLuint location = GLuint(2 + column);
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(
            location, 4, GL_FLOAT, GL_FALSE, sizeof(MeshInstance),
            reinterpret_cast<void*>(offsetof(MeshInstance, model) + sizeof(glm::vec4) * size_t(column)));
        glVertexAttribDivisor(location, 1);
    }
    glEnableVertexAttribArray(6);
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(MeshInstance),
                          reinterpret_cast<void*>(offsetof(MeshInstance, color)));
    glVertexAttribDivisor(6, 1);
    glBindVertexArray(0);
}

void InstancedMesh::draw(std::span<const MeshInstance> instances) {
    if (instances.empty() || !m_vertex_array) return;
    glBindVertexArray(m_vertex_array.get());
    upload_array_buffer(m_instance_buffer, m_instance_capacity, instances.data(), instances.size_bytes());
    glDrawElementsInstanced(GL_TRIANGLES, m_index_count, GL_UNSIGNED_INT, nullptr, GLsizei(instances.size()));
    glBindVertexArray(0);
}

}  // namespace motex::render
