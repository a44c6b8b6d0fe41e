#version 330 core
// Ground: a metre grid with 10 cm subdivisions that fade out before they alias, tinted
// world axes, soft shadows from a ground-aligned texture (render/ground_renderer.h, drawn by
// shadow.frag), and a radial fade into the backdrop.
in vec3 v_world;
out vec4 frag_color;

uniform vec3 u_ground_color;
uniform vec3 u_minor_color;
uniform vec3 u_major_color;
uniform vec2 u_fade_center;
uniform float u_fade_radius;
uniform sampler2D u_shadow;   // 1 = unshadowed
uniform vec4 u_shadow_rect;   // world x, z of the shadows' corner; their size x, z (0: none)
uniform vec2 u_shadow_extent; // of the texture the shadows fill, from its corner, in x and z

// 1 on a line of the lattice with the given spacing, 0 between lines; width in pixels.
float grid_lines(vec2 p, float spacing, float width_px, out float cells_per_pixel) {
    vec2 cell = p / spacing;
    vec2 per_pixel = fwidth(cell);
    cells_per_pixel = max(per_pixel.x, per_pixel.y);
    vec2 distance_px = abs(fract(cell - 0.5) - 0.5) / max(per_pixel, vec2(1e-6));
    float d = min(distance_px.x, distance_px.y);
    return 1.0 - smoothstep(width_px * 0.5, width_px * 0.5 + 1.0, d);
}

float axis_line(float coordinate, float width_px) {
    float per_pixel = max(fwidth(coordinate), 1e-6);
    return 1.0 - smoothstep(width_px * 0.5, width_px * 0.5 + 1.0, abs(coordinate) / per_pixel);
}

void main() {
    vec2 p = v_world.xz;
    float minor_density, major_density;
    float minor = grid_lines(p, 0.1, 1.0, minor_density);
    float major = grid_lines(p, 1.0, 1.4, major_density);
    minor *= 1.0 - smoothstep(0.06, 0.2, minor_density);
    major *= 1.0 - smoothstep(0.12, 0.4, major_density);

    vec3 color = u_ground_color;
    color = mix(color, u_minor_color, minor * 0.55);
    color = mix(color, u_major_color, major * 0.85);
    color = mix(color, vec3(0.62, 0.28, 0.27), axis_line(p.y, 1.6) * 0.6);  // the x axis (z = 0)
    color = mix(color, vec3(0.27, 0.38, 0.62), axis_line(p.x, 1.6) * 0.6);  // the z axis (x = 0)

    if (u_shadow_rect.z > 0.0) {
        vec2 uv = (p - u_shadow_rect.xy) / u_shadow_rect.zw;
        if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))) color *= texture(u_shadow, uv * u_shadow_extent).r;
    }

    float fade = 1.0 - smoothstep(0.35 * u_fade_radius, u_fade_radius, length(p - u_fade_center));
    frag_color = vec4(color, fade);
}
