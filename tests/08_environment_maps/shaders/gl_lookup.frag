#version 330 core
// Lab 08's judge: GL's own cube-map selection, one direction per pixel
// (u_in), looked up in a nearest-filtered cube whose texels hold
// (face, x, y).
uniform sampler2D u_in;
uniform samplerCube u_cube;
out vec4 frag_color;
void main() { frag_color = textureLod(u_cube, texelFetch(u_in, ivec2(gl_FragCoord.x, 0), 0).xyz, 0.0); }
