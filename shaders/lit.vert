#version 330 core
// Instanced solids (bones, joint spheres): one model matrix and colour per instance.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_model_x;
layout(location = 3) in vec4 i_model_y;
layout(location = 4) in vec4 i_model_z;
layout(location = 5) in vec4 i_model_w;
layout(location = 6) in vec3 i_color;  // linear
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
flat out vec3 v_albedo;  // linear
void main() {
    mat4 model = mat4(i_model_x, i_model_y, i_model_z, i_model_w);
    vec4 world = model * vec4(a_position, 1.0);
    // Bones scale length and radius differently, so normals need the inverse transpose. The
    // columns are orthogonal (a rotation times a scale per axis, render/instanced_mesh.h), so
    // that is each column divided by its squared length: no inverse() per vertex.
    mat3 linear = mat3(model);
    vec3 inverse_square_scale = 1.0 / vec3(dot(linear[0], linear[0]), dot(linear[1], linear[1]), dot(linear[2], linear[2]));
    v_normal = linear * (a_normal * inverse_square_scale);
    v_world = world.xyz;
    v_albedo = i_color;
    gl_Position = u_view_projection * world;
}
