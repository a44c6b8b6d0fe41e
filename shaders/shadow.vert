#version 330 core
// One soft shadow blob on the ground per instance: a square just above y = 0 covering the
// blob's Gaussian out to where it no longer shows.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2
layout(location = 1) in vec4 i_blob;    // x, z, radius (m), strength
uniform mat4 u_view_projection;
out vec2 v_offset;  // from the blob's centre, in radii
flat out float v_strength;
const float kReach = 2.2;  // exp(-2.2^2) < 1%: the square ends where the blob has faded
void main() {
    v_offset = a_corner * kReach;
    v_strength = i_blob.w;
    vec2 xz = i_blob.xy + v_offset * i_blob.z;
    gl_Position = u_view_projection * vec4(xz.x, 0.002, xz.y, 1.0);
}
