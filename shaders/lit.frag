#version 330 core
// Studio lighting: a warm key light, a cool fill from the other side, sky/ground
// hemisphere ambient, a rim to separate the figure from the dark backdrop, soft specular.
in vec3 v_world;
in vec3 v_normal;
flat in vec3 v_albedo;  // linear
out vec4 frag_color;
uniform vec3 u_eye;
uniform vec3 u_key_direction;   // towards the light, normalized
uniform vec3 u_fill_direction;  // towards the light, normalized

vec3 to_srgb(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }

void main() {
    vec3 n = normalize(v_normal);
    vec3 v = normalize(u_eye - v_world);
    vec3 albedo = v_albedo;

    float hemisphere = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.05, 0.045, 0.04), vec3(0.20, 0.22, 0.26), hemisphere);
    float key = max(dot(n, u_key_direction), 0.0);
    float fill = max(dot(n, u_fill_direction), 0.0);
    vec3 light = ambient + key * vec3(1.25, 1.15, 1.0) + fill * vec3(0.22, 0.26, 0.34);

    vec3 h = normalize(u_key_direction + v);
    float specular = key > 0.0 ? pow(max(dot(n, h), 0.0), 40.0) * 0.25 : 0.0;
    float facing = 1.0 - max(dot(n, v), 0.0);
    float rim = facing * facing * facing * 0.25;

    vec3 color = albedo * light + vec3(specular) + rim * vec3(0.55, 0.6, 0.7);
    color = color / (1.0 + 0.25 * color);  // gentle roll-off of highlights
    frag_color = vec4(to_srgb(color), 1.0);
}
