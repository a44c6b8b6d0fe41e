#version 330 core
// Instanced solids (bones, joint spheres): one model matrix and colour per instance.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_model_x;
layout(location = 3) in vec4 i_model_y;
layout(location = 4) in vec4 i_model_z;
layout(location = 5) in vec4 i_model_w;
layout(location = 6) in vec3 i_color;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
void main() {
    mat4 model = mat4(i_model_x, i_model_y, i_model_z, i_model_w);
    vec4 world = model * vec4(a_position, 1.0);
    // Bones scale length and radius differently, so normals need the inverse transpose.
    v_normal = transpose(inverse(mat3(model))) * a_normal;
    v_world = world.xyz;
    v_color = i_color;
    gl_Position = u_view_projection * world;
}
