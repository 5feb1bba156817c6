#version 330 core
// Lab 03: the light itself, a small bright sphere.
out vec4 frag_color;
void main() { frag_color = vec4(1.0, 0.95, 0.8, 1.0); }
