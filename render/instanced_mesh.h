#pragma once
// A lit triangle mesh drawn many times in one call, once per instance (model matrix +
// colour): the bones and joint spheres of every skeleton on screen.
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace motex::render {

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

struct MeshGeometry {
    std::vector<MeshVertex> vertices;
    std::vector<unsigned int> indices;  // triangles, counter-clockwise seen from outside
};

// A sphere of radius 1 at the origin.
MeshGeometry make_sphere(int rings, int segments);
// A bone along +Y from y = 0 to y = 1, radius 1 at its thickest (near the parent end),
// tapering towards the child; normals are exact for any non-uniform scale of it.
MeshGeometry make_bone(int rings, int segments);

struct MeshInstance {
    glm::mat4 model{1.0f};
    glm::vec3 color{1.0f};
};

class InstancedMesh {
public:
    InstancedMesh() = default;
    explicit InstancedMesh(const MeshGeometry& geometry);  // needs a current GL context
    ~InstancedMesh();
    InstancedMesh(InstancedMesh&& other) noexcept;
    InstancedMesh& operator=(InstancedMesh&& other) noexcept;
    InstancedMesh(const InstancedMesh&) = delete;
    InstancedMesh& operator=(const InstancedMesh&) = delete;

    // Draws every instance with the program in use (shaders/lit.vert's attribute layout).
    void draw(std::span<const MeshInstance> instances) const;

private:
    void release();

    unsigned int m_vertex_array = 0;
    unsigned int m_vertex_buffer = 0;
    unsigned int m_index_buffer = 0;
    unsigned int m_instance_buffer = 0;
    int m_index_count = 0;
};

}  // namespace motex::render
