#version 330 core
// A square on the y = 0 plane, centred under the camera target; the grid itself is procedural.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2
uniform mat4 u_view_projection;
uniform vec2 u_center;     // metres, world x/z
uniform float u_half_size; // metres
out vec3 v_world;
void main() {
    vec2 xz = u_center + a_corner * u_half_size;
    v_world = vec3(xz.x, 0.0, xz.y);
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
