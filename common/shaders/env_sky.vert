#version 330 core
// The sky box's full-screen triangle on the far plane (window depth 1), so
// that a GL_LEQUAL depth test keeps it behind everything drawn before.
out vec2 v_ndc;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    v_ndc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
