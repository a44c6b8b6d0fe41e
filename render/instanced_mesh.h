#pragma once
// A lit triangle mesh drawn many times in one call, once per instance (model matrix +
// colour): the bones and joint spheres of every skeleton on screen.
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/gl_handle.h"

namespace motex::render {

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

struct MeshGeometry {
    std::vector<MeshVertex> vertices;
    std::vector<unsigned int> indices;  // triangles, counter-clockwise seen from outside
};

// A sphere of radius 1 at the origin, `rings` (>= 2) from pole to pole, `segments` (>= 3) around.
MeshGeometry make_sphere(int rings, int segments);
// A bone along +Y from y = 0 to y = 1, radius 1 at its thickest (near the parent end),
// tapering towards the child: `shoulder_rings` (>= 1) bands over the swell near the parent,
// one band over the straight taper (which needs no more), `segments` (>= 3) around. Normals
// are exact for any non-uniform scale of it.
MeshGeometry make_bone(int shoulder_rings, int segments);

// `model`'s upper 3x3 must have orthogonal columns (a rotation times a scale along each
// axis, as bones and spheres have): shaders/lit.vert transforms normals with that shortcut.
struct MeshInstance {
    glm::mat4 model{1.0f};
    glm::vec3 color{1.0f};  // linear (not sRGB)
};

class InstancedMesh {
public:
    InstancedMesh() = default;                             // move-only (it owns its GL objects)
    explicit InstancedMesh(const MeshGeometry& geometry);  // needs a current GL context

    // Draws every instance with the program in use (shaders/lit.vert's attribute layout), in
    // one draw call. The instance buffer only grows, so steady frames allocate nothing.
    void draw(std::span<const MeshInstance> instances);
    int triangle_count() const { return m_index_count / 3; }

private:
    GlVertexArray m_vertex_array;
    GlBuffer m_vertex_buffer;
    GlBuffer m_index_buffer;
    GlBuffer m_instance_buffer;
    size_t m_instance_capacity = 0;  // bytes of the instance buffer
    int m_index_count = 0;
};

}  // namespace motex::render
