#version 330 core
// Lab 10: the glass's back faces (the front ones culled): their outward
// normal and a 1 that says the glass is there, for back_surface().
in vec3 v_world_pos;
in vec3 v_normal;
out vec4 frag_color;
void main() { frag_color = vec4(normalize(v_normal), 1.0); }
