#version 330 core
// Ellipse (shape 0) or rectangle (shape 1), filled or as a rim, with an edge smoothed over
// about one pixel.
in vec2 v_local;
flat in vec4 v_size;
flat in vec4 v_color;
out vec4 frag_color;

// Signed distance to the shape's edge in metres (negative inside; approximate for ellipses).
float edge_distance(vec2 p, vec2 extent, float shape) {
    if (shape > 0.5) {
        vec2 d = abs(p) - extent;
        return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
    }
    float k = length(p / extent);
    vec2 gradient = p / (extent * extent) / max(k, 1e-4);
    return (k - 1.0) / max(length(gradient), 1e-4);
}

void main() {
    float d = edge_distance(v_local, v_size.xy, v_size.w);
    float aa = max(fwidth(d), 1e-5);
    float coverage = 1.0 - smoothstep(-0.5 * aa, 0.5 * aa, d);
    if (v_size.z > 0.0) coverage *= smoothstep(-v_size.z - 0.5 * aa, -v_size.z + 0.5 * aa, d);
    float alpha = v_color.a * coverage;
    if (alpha < 0.003) discard;
    frag_color = vec4(v_color.rgb, alpha);
}
