#version 330 core
// Vertical dark-grey gradient with a soft vignette; a little noise hides 8-bit banding.
in vec2 v_uv;
out vec4 frag_color;
uniform vec3 u_top_color;
uniform vec3 u_bottom_color;
float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
void main() {
    vec3 color = mix(u_bottom_color, u_top_color, smoothstep(0.0, 1.0, v_uv.y));
    vec2 centred = v_uv - 0.5;
    color *= 1.0 - 0.35 * dot(centred, centred);
    color += (hash(gl_FragCoord.xy) - 0.5) / 255.0;
    frag_color = vec4(color, 1.0);
}
