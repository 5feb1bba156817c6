#version 330 core
// The shadow volumes. In the stencil passes the colour is
// masked off; the volumes view shows front faces (entering: +1) and back
// faces (leaving: -1) in two translucent colours.
out vec4 frag_color;
uniform vec4 u_front_color;
uniform vec4 u_back_color;
void main() { frag_color = gl_FrontFacing ? u_front_color : u_back_color; }
