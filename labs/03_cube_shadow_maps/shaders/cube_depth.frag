#version 330 core
// Lab 03: the depth pass into one cube face; the stored value is yours.
#include "cube_shadow.glsl"
in vec3 v_world_pos;
in vec3 v_normal;
void main() { gl_FragDepth = stored_distance(v_world_pos); }
