#version 330 core
// A background gradient (light at the horizon, blue above) for lab scenes.
in vec2 v_uv;
out vec4 frag_color;
void main() {
    vec3 top = vec3(0.32, 0.45, 0.62), bottom = vec3(0.78, 0.80, 0.82);
    frag_color = vec4(mix(bottom, top, v_uv.y), 1.0);
}
