#version 330 core
// The casters' welded vertices for shaders/extrude.geom, unchanged: they are
// in world space already, and the geometry shader works there.
layout(location = 0) in vec3 a_position;
void main() { gl_Position = vec4(a_position, 1.0); }
