#version 330 core
// One flat shape per instance just above the ground (footprints, stride lines): a quad on
// y = 0 along the instance's axis, a little larger than the shape so its edge can be smoothed.
layout(location = 0) in vec2 a_corner;   // in [-1, 1]^2
layout(location = 1) in vec4 i_place;    // centre x, z; unit axis x, z
layout(location = 2) in vec4 i_size;     // half length, half width, outline width (m), shape
layout(location = 3) in vec4 i_color;    // sRGB, straight alpha
uniform mat4 u_view_projection;
out vec2 v_local;  // metres from the centre, along and across the axis
flat out vec4 v_size;
flat out vec4 v_color;
const float kPad = 0.02;  // metres beyond the shape for its smoothed edge
void main() {
    vec2 axis = i_place.zw;
    vec2 across = vec2(-axis.y, axis.x);
    v_local = a_corner * (i_size.xy + kPad);
    v_size = i_size;
    v_color = i_color;
    vec2 xz = i_place.xy + axis * v_local.x + across * v_local.y;
    gl_Position = u_view_projection * vec4(xz.x, 0.004, xz.y, 1.0);
}
