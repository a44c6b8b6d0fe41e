#version 330 core
// One blob's darkening of the ground, drawn into the shadow texture with a blend that keeps
// (1 - alpha) of what is there: overlapping blobs multiply, so the shadow deepens where many
// joints are close together (the feet) without ever going fully black.
in vec2 v_offset;
flat in float v_strength;
out vec4 frag_color;
uniform float u_darkness;
void main() {
    float occlusion = v_strength * exp(-dot(v_offset, v_offset));
    frag_color = vec4(0.0, 0.0, 0.0, u_darkness * (1.0 - exp(-occlusion)));
}
